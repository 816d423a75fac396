"""Linear single-track model of a vehicle with any number of axles (tandems, dual tires).

Axle i at ``x_i`` ahead of the CG (negative behind) with axle cornering stiffness ``C_i``
(tires on the axle times the per-tire stiffness) and steer ratio ``s_i`` (its road-wheel angle
is ``s_i delta``; 1 for the steered front axle, 0 for fixed axles). With
``alpha_i = (v + x_i r)/U - s_i delta`` and ``Fy_i = -C_i alpha_i``::

    m (v' + U r) = sum Fy_i,     J r' = sum x_i Fy_i

In a steady turn ``delta = L_eq/R + K ay`` with (``S_k = sum C_i x_i^k``,
``P_k = sum C_i s_i x_i^k``)::

    L_eq = (S0 S2 - S1^2) / (P1 S0 - P0 S1),    K = -m S1 / (P1 S0 - P0 S1)

For two axles ``L_eq = L`` and K is the bicycle's understeer gradient (ME 513 Stability
Analysis). Non-steered tandem axles resist turning and lengthen the "effective wheelbase"
beyond the geometric one (T. D. Gillespie and C. B. Winkler, "On the directional response
characteristics of heavy trucks", VSD 1977/78); this is the "suitable model" of ME 513 Plane
Motions Exercises 6 (three-axle 22 t truck).
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ParameterError, check_finite
from .bicycle import BICYCLE_RANGES, Bicycle, _scalar_speed, _speed_array

__all__ = [
    "AxleGroup",
    "MultiAxle",
    "load_multi_axle",
    "list_multi_axle_presets",
    "MULTI_AXLE_PRESET_DIR",
]

#: Folder of the shipped multi-axle presets (their own TOML format, see :func:`load_multi_axle`).
MULTI_AXLE_PRESET_DIR = Path(__file__).resolve().parent / "presets"


@dataclass(frozen=True)
class AxleGroup:
    """One axle of a multi-axle vehicle.

    ``x`` [m] ahead of the CG (negative behind it), ``cornering_stiffness`` [N/rad] of the whole
    axle (positive), ``steer_ratio`` [-] its road-wheel angle per unit front steer.
    """

    x: float
    cornering_stiffness: float
    steer_ratio: float = 0.0
    name: str = "axle"

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise ParameterError("AxleGroup.name", self.name, "must be a string")
        from ..units import to_si_checked

        object.__setattr__(self, "x", to_si_checked(self.x, "m", field=f"AxleGroup[{self.name}].x",
                                                    example="-1.2 m"))
        object.__setattr__(self, "cornering_stiffness", to_si_checked(
            self.cornering_stiffness, "N/rad",
            field=f"AxleGroup[{self.name}].cornering_stiffness", example="150 kN/rad",
            positive=True))
        _in_range(f"AxleGroup[{self.name}].x", abs(self.x), 0.0, 100.0, "m (|x|)")
        _in_range(f"AxleGroup[{self.name}].cornering_stiffness", self.cornering_stiffness,
                  *BICYCLE_RANGES["cf"][:2], "N/rad")
        object.__setattr__(self, "steer_ratio", check_finite(
            f"AxleGroup[{self.name}].steer_ratio", self.steer_ratio))


def _in_range(field, v, lo, hi, unit):
    if not lo <= v <= hi:
        raise ParameterError(field, v, f"must lie in [{lo:g}, {hi:g}] {unit}")


@dataclass(frozen=True)
class MultiAxle:
    """A rigid vehicle with two or more axles in the linear single-track model.

    Parameters
    ----------
    mass, yaw_inertia : float
        Total mass [kg] and yaw inertia about the CG [kg m^2].
    axles : tuple of AxleGroup
        At least two axles; at least one steered.
    """

    mass: float
    yaw_inertia: float
    axles: tuple
    name: str = "multi-axle"
    description: str = ""
    source: str = ""

    def __post_init__(self) -> None:
        from ..units import to_si_checked

        object.__setattr__(self, "mass", to_si_checked(self.mass, "kg", field="MultiAxle.mass",
                                                       example="9000 kg", positive=True))
        object.__setattr__(self, "yaw_inertia", to_si_checked(
            self.yaw_inertia, "kg*m^2", field="MultiAxle.yaw_inertia", example="40000 kg m^2",
            positive=True))
        for f in ("mass", "yaw_inertia"):  # the bicycle model's ranges (closed forms' digits)
            lo, hi, unit = BICYCLE_RANGES[f]
            _in_range(f"MultiAxle.{f}", getattr(self, f), lo, hi, unit)
        if isinstance(self.axles, (str, bytes)) or not hasattr(self.axles, "__iter__"):
            raise ParameterError("MultiAxle.axles", self.axles,
                                 "must be a sequence of >= 2 AxleGroup items")
        axles = tuple(self.axles)
        if len(axles) < 2 or not all(isinstance(a, AxleGroup) for a in axles):
            raise ParameterError("MultiAxle.axles", len(axles), "must be >= 2 AxleGroup items")
        if all(a.steer_ratio == 0 for a in axles):
            raise ParameterError("MultiAxle.axles", "no steered axle",
                                 "at least one axle needs steer_ratio != 0")
        object.__setattr__(self, "axles", axles)
        if self._den() == 0.0:
            raise ParameterError("MultiAxle.axles", "geometry",
                                 "the steer input has no effect on the turn (P1 S0 = P0 S1)")

    # -- moments ------------------------------------------------------------------------
    @property
    def x(self) -> np.ndarray:
        """Axle positions ahead of the CG [m]."""
        return np.array([a.x for a in self.axles])

    @property
    def C(self) -> np.ndarray:
        """Axle cornering stiffnesses [N/rad]."""
        return np.array([a.cornering_stiffness for a in self.axles])

    @property
    def s(self) -> np.ndarray:
        """Axle steer ratios [-]."""
        return np.array([a.steer_ratio for a in self.axles])

    def _moments(self):
        x, C, s = self.x, self.C, self.s
        return (C.sum(), (C * x).sum(), (C * x * x).sum(), (C * s).sum(), (C * s * x).sum())

    def _den(self):
        S0, S1, _, P0, P1 = self._moments()
        return P1 * S0 - P0 * S1

    # -- steady state ---------------------------------------------------------------------
    @property
    def effective_wheelbase(self) -> float:
        """``L_eq = (S0 S2 - S1^2)/(P1 S0 - P0 S1)`` [m] (zero-speed steer = L_eq/R)."""
        S0, S1, S2, _, _ = self._moments()
        return float((S0 * S2 - S1 * S1) / self._den())

    @property
    def understeer_gradient(self) -> float:
        """``K = -m S1/(P1 S0 - P0 S1)`` [rad/(m/s^2)]."""
        _, S1, _, _, _ = self._moments()
        return float(-self.mass * S1 / self._den())

    @property
    def understeer_gradient_deg_per_g(self) -> float:
        """Understeer gradient [deg/g]."""
        from ..conventions import deg_per_g

        return float(deg_per_g(self.understeer_gradient))

    def handling_class(self, rtol: float = 1e-9) -> str:
        """``"understeer"``, ``"neutral"`` or ``"oversteer"`` (sign of K)."""
        S0, S1, S2, _, _ = self._moments()
        if abs(S1) <= rtol * np.sqrt(S0 * S2):
            return "neutral"
        return "understeer" if self.understeer_gradient > 0 else "oversteer"

    def characteristic_speed(self) -> float:
        """``sqrt(L_eq/K)`` [m/s]; ParameterError unless understeering."""
        c = self.handling_class()
        if c != "understeer":
            raise ParameterError("characteristic_speed", c,
                                 "is defined only for an understeering vehicle (K > 0)")
        return float(np.sqrt(self.effective_wheelbase / self.understeer_gradient))

    def critical_speed(self) -> float:
        """``sqrt(-L_eq/K)`` [m/s]; ParameterError unless oversteering."""
        c = self.handling_class()
        if c != "oversteer":
            raise ParameterError("critical_speed", c,
                                 "is defined only for an oversteering vehicle (K < 0)")
        return float(np.sqrt(-self.effective_wheelbase / self.understeer_gradient))

    def yaw_rate_gain(self, U):
        """Steady-state ``r/delta = U/(L_eq + K U^2)`` [1/s] (vectorised)."""
        U = _speed_array(U)
        g = U / (self.effective_wheelbase + self.understeer_gradient * U * U)
        return float(g) if g.ndim == 0 else g

    def lateral_acceleration_gain(self, U):
        """Steady-state ``ay/delta = U^2/(L_eq + K U^2)`` [(m/s^2)/rad]."""
        U = _speed_array(U)
        g = U * U / (self.effective_wheelbase + self.understeer_gradient * U * U)
        return float(g) if g.ndim == 0 else g

    # -- dynamics ---------------------------------------------------------------------------
    def system_matrix(self, U) -> np.ndarray:
        """A of states ``[v, r]`` at speed U [m/s]."""
        U = _scalar_speed(U)
        S0, S1, S2, _, _ = self._moments()
        m, J = self.mass, self.yaw_inertia
        return np.array([[-S0 / (m * U), -S1 / (m * U) - U], [-S1 / (J * U), -S2 / (J * U)]])

    def input_vector(self, U=None) -> np.ndarray:
        """B of the steer input ``delta`` [rad]."""
        _, _, _, P0, P1 = self._moments()
        return np.array([P0 / self.mass, P1 / self.yaw_inertia])

    def eigenvalues(self, U) -> np.ndarray:
        """Eigenvalues [1/s] (complex, ``U.shape + (2,)``), vectorised over U."""
        U = _speed_array(U)
        S0, S1, S2, _, _ = self._moments()
        m, J = self.mass, self.yaw_inertia
        a2 = S0 / (m * U) + S2 / (J * U)
        a3 = ((S0 * S2 - S1 * S1) - m * U * U * S1) / (m * J * U * U)
        disc = np.sqrt((a2 * a2 - 4 * a3).astype(complex))
        return np.stack([(-a2 - disc) / 2, (-a2 + disc) / 2], axis=-1)

    def state_space(self, U):
        """python-control StateSpace: states v, r; input delta; outputs v, r, beta, ay."""
        import control

        U = _scalar_speed(U)
        A = self.system_matrix(U)
        B = self.input_vector()[:, None]
        C = np.array([[1, 0], [0, 1], [1 / U, 0], [A[0, 0], A[0, 1] + U]], dtype=float)
        D = np.array([[0], [0], [0], [B[0, 0]]], dtype=float)
        return control.ss(A, B, C, D, states=["v", "r"], inputs=["delta"],
                          outputs=["lateral_velocity", "yaw_rate", "sideslip",
                                   "lateral_acceleration"], name=self.name)

    # -- equivalent bicycle ---------------------------------------------------------------
    def equivalent_bicycle(self, method: str = "steady_state") -> Bicycle:
        """A two-axle :class:`Bicycle` standing for this vehicle.

        ``method="steady_state"`` keeps the front (first steered) axle and places a fictitious
        rear axle so that ``L = L_eq`` and K are this vehicle's: the steady-state yaw-rate,
        curvature and lateral-acceleration gains are exact (the transient is approximate).
        ``method="lumped"`` lumps all non-steered axles into one at their stiffness-weighted
        centre with their summed stiffness (the elementary approach; its wheelbase ignores the
        tandem's resistance to turning, but K is the same).
        """
        steered = [a for a in self.axles if a.steer_ratio != 0]
        if len(steered) != 1 or steered[0].steer_ratio != 1.0 or steered[0].x <= 0:
            raise ParameterError("equivalent_bicycle", self.name,
                                 "needs exactly one steered axle (steer_ratio 1) ahead of the CG")
        f = steered[0]
        a, cf = f.x, f.cornering_stiffness
        rest = [ax for ax in self.axles if ax is not f]
        if method == "lumped":
            cr = sum(ax.cornering_stiffness for ax in rest)
            b = -sum(ax.cornering_stiffness * ax.x for ax in rest) / cr
        elif method == "steady_state":
            L = self.effective_wheelbase
            K = self.understeer_gradient
            b = L - a
            den = self.mass * b - K * cf * L
            if b <= 0 or den <= 0:
                raise ParameterError("equivalent_bicycle", self.name,
                                     "no positive rear stiffness reproduces L_eq and K")
            cr = self.mass * a * cf / den
        else:
            raise ParameterError("method", method, "must be 'steady_state' or 'lumped'")
        if b <= 0:
            raise ParameterError("equivalent_bicycle", b, "rear axles must lie behind the CG")
        return Bicycle(self.mass, self.yaw_inertia, a, b, cf, cr, name=f"{self.name}-equivalent")


def list_multi_axle_presets() -> list[str]:
    """Names of the shipped multi-axle presets."""
    return sorted(p.stem for p in MULTI_AXLE_PRESET_DIR.glob("*.toml"))


def load_multi_axle(name_or_path) -> MultiAxle:
    """Load a multi-axle vehicle from a preset name or a TOML file.

    Format (values may carry units)::

        name = "truck-6x4-22t"
        mass = "22000 kg"
        yaw_inertia = "130000 kg m^2"
        cg_from_front = "3.46 m"        # CG behind the first axle
        [[axle]]
        name = "front"
        from_front = "0 m"              # axle behind the first axle
        tires = 2
        tire_cornering_stiffness = "2.00 kN/deg"   # per tire
        steer_ratio = 1.0               # optional, default 0

    ``cg_from_front`` may be replaced by ``cg_from_loads = true`` with ``static_load`` per
    axle (the CG follows from the moment of the axle loads).
    """
    from ..units import to_si

    p = Path(name_or_path)
    if not p.suffix:
        p = MULTI_AXLE_PRESET_DIR / f"{name_or_path}.toml"
    if not p.is_file():
        raise ParameterError("multi-axle vehicle", str(name_or_path),
                             f"is not a file or a preset ({list_multi_axle_presets()})")
    src = str(p)
    try:
        data = tomllib.loads(p.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ParameterError("toml", str(exc), "must be valid TOML", source=src) from None

    def q(d, key, unit, where):
        if key not in d:
            raise ParameterError(f"{where}{key}", None, "is required", source=src)
        try:
            return to_si(d[key], unit, field=f"{where}{key}")
        except ParameterError as exc:
            raise ParameterError(exc.field, exc.value, exc.allowed, source=src) from None

    axles_raw = data.get("axle", [])
    if not isinstance(axles_raw, list) or len(axles_raw) < 2:
        raise ParameterError("axle", len(axles_raw) if isinstance(axles_raw, list) else axles_raw,
                             "needs at least two [[axle]] tables", source=src)
    pos = [q(ax, "from_front", "m", f"axle[{i}].") for i, ax in enumerate(axles_raw)]
    if data.get("cg_from_loads", False):
        loads = [q(ax, "static_load", "N", f"axle[{i}].") for i, ax in enumerate(axles_raw)]
        cg = float(np.dot(loads, pos) / np.sum(loads))
    else:
        cg = q(data, "cg_from_front", "m", "")
    axles = []
    for i, ax in enumerate(axles_raw):
        tires = ax.get("tires", 2)
        if not isinstance(tires, int) or tires < 1:
            raise ParameterError(f"axle[{i}].tires", tires, "must be an int >= 1", source=src)
        c_tire = q(ax, "tire_cornering_stiffness", "N/rad", f"axle[{i}].")
        try:
            axles.append(AxleGroup(cg - pos[i], tires * c_tire,
                                   float(ax.get("steer_ratio", 0.0)), ax.get("name", f"axle{i}")))
        except ParameterError as exc:
            raise ParameterError(exc.field, exc.value, exc.allowed, source=src) from None
    try:
        return MultiAxle(q(data, "mass", "kg", ""), q(data, "yaw_inertia", "kg*m^2", ""),
                         tuple(axles), data.get("name", p.stem), data.get("description", ""),
                         data.get("source", ""))
    except ParameterError as exc:
        if exc.source:
            raise
        raise ParameterError(exc.field, exc.value, exc.allowed, source=src) from None
