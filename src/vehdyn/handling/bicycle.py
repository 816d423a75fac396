"""The linear two-degree-of-freedom bicycle model (ME 513, Bicycle Model; CH IV 4WS model).

ISO 8855 axes and positive axle cornering stiffness: a positive (left) front steer angle gives
a positive yaw rate and lateral acceleration. The slides' SAE form with negative stiffness is
accepted through :meth:`Bicycle.from_sae`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import conventions
from .._validate import as_vehicle, finite_array
from ..conventions import GRAVITY
from ..errors import ParameterError, SimulationError, check_finite, check_positive
from . import formulas as fm
from .lti import planar_trajectory, simulate_lti, time_grid

__all__ = ["Bicycle", "BICYCLE_OUTPUTS", "BICYCLE_UNITS", "axle_cornering_stiffness"]

#: Outputs of :meth:`Bicycle.state_space`, in order.
BICYCLE_OUTPUTS = (
    "lateral_velocity",
    "yaw_rate",
    "sideslip",
    "lateral_acceleration",
    "slip_angle_front",
    "slip_angle_rear",
)

#: Units of the columns of :meth:`Bicycle.simulate`.
BICYCLE_UNITS = {
    "lateral_velocity": "m/s",
    "yaw_rate": "rad/s",
    "sideslip": "rad",
    "lateral_acceleration": "m/s^2",
    "slip_angle_front": "rad",
    "slip_angle_rear": "rad",
    "x": "m",
    "y": "m",
    "heading": "rad",
    "steer_front": "rad",
    "steer_rear": "rad",
    "curvature": "1/m",
}


#: SI unit and an example quantity of each Bicycle parameter (for strings with units).
_PARAMETER_UNITS = {"mass": ("kg", "1400 kg"), "yaw_inertia": ("kg*m^2", "1750 kg m^2"),
                    "a": ("m", "1.42 m"), "b": ("m", "1.03 m"), "cf": ("N/rad", "75 kN/rad"),
                    "cr": ("N/rad", "100 kN/rad")}

#: Accepted ranges of the bicycle model's parameters (far beyond any road vehicle: a 1 kg
#: toy to a 1000 t road train; outside them the closed forms overflow or cancel to 0).
BICYCLE_RANGES = {"mass": (1.0, 1e6, "kg"), "yaw_inertia": (0.1, 1e9, "kg m^2"),
                  "a": (1e-3, 100.0, "m"), "b": (1e-3, 100.0, "m"),
                  "cf": (1.0, 1e8, "N/rad"), "cr": (1.0, 1e8, "N/rad")}

#: Speeds [m/s] the linear models accept: they divide by U (below 1 mm/s the eigenvalues
#: exceed 1e8 1/s and U^2 underflows near 1e-154 m/s); the upper end (far above any vehicle)
#: leaves room for the closed forms' high-speed limits (K U^2 overflows near 1e154 m/s).
SPEED_RANGE = (1e-3, 1e6)
_SPEED_ALLOWED = (f"must be a finite speed in [{SPEED_RANGE[0]:g}, {SPEED_RANGE[1]:g}] m/s "
                  "(the model divides by U)")


def _speed_array(U, field="speed"):
    if isinstance(U, str):
        U = _scalar_speed(U, field)
    try:
        arr = np.asarray(U, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(field, U, "must be a speed [m/s] or an array of speeds") from None
    if not np.all(np.isfinite(arr)) or np.any(arr < SPEED_RANGE[0]) or np.any(
            arr > SPEED_RANGE[1]):
        raise ParameterError(field, U, _SPEED_ALLOWED)
    return arr


def _steer_angle(field, value):
    """A constant steer angle [rad] (number or string with units), finite, within +-pi/2."""
    if isinstance(value, str):
        from ..units import to_si

        value = to_si(value, "rad", field=field)
    v = check_finite(field, value)
    if abs(v) > 0.5 * np.pi:
        raise ParameterError(field, value, "must lie in [-pi/2, pi/2] rad")
    return v


def _scalar_speed(U, field="speed"):
    if isinstance(U, str):
        from ..units import to_si

        U = to_si(U, "m/s", field=field)
    v = check_positive(field, U)
    if not SPEED_RANGE[0] <= v <= SPEED_RANGE[1]:
        raise ParameterError(field, U, _SPEED_ALLOWED)
    return v


def axle_cornering_stiffness(axle, fz_tire: float) -> float:
    """Cornering stiffness of an axle [N/rad] at the per-tire load ``fz_tire`` [N].

    The slope at zero slip of ``vehdyn.tires.from_spec(axle.tire)`` at that load, times
    ``tires_per_axle`` (for a load-independent linear tire simply the spec's stiffness).
    """
    from ..params import Axle
    from ..tires import from_spec

    if not isinstance(axle, Axle):
        raise ParameterError("axle", type(axle).__name__, "must be a vehdyn.params.Axle")
    c = float(np.asarray(from_spec(axle.tire).cornering_stiffness(fz_tire)))
    return axle.tires_per_axle * c


@dataclass(frozen=True)
class Bicycle:
    """Linear bicycle (single-track) model with front and rear steer.

    Every parameter is a number in SI units or a string with units (``"1400 kg"``,
    ``"75 kN/rad"``, ``"1.42 m"``).

    Parameters
    ----------
    mass : float or str
        Total mass m [kg].
    yaw_inertia : float
        Yaw moment of inertia J about the CG [kg m^2].
    a, b : float
        CG to front and rear axle [m].
    cf, cr : float
        Front and rear *axle* cornering stiffness [N/rad], positive (``Fy = -C alpha``).
    speed : float, optional
        Default forward speed [m/s] for the methods that take ``U``.
    name : str
        A label for plots and results.

    Notes
    -----
    Parameters outside :data:`BICYCLE_RANGES`, and speeds outside :data:`SPEED_RANGE`, raise
    :class:`vehdyn.ParameterError`.

    ME 513, Bicycle Model: ``m (v' + U r) = Fyf + Fyr``, ``J r' = a Fyf - b Fyr`` with
    ``alpha_f = (v + a r)/U - delta_f`` and ``alpha_r = (v - b r)/U - delta_r``.
    """

    mass: float
    yaw_inertia: float
    a: float
    b: float
    cf: float
    cr: float
    speed: float | None = None
    name: str = "bicycle"

    def __post_init__(self) -> None:
        from ..units import to_si_checked

        for f in ("mass", "yaw_inertia", "a", "b", "cf", "cr"):
            v = getattr(self, f)
            unit, eg = _PARAMETER_UNITS[f]
            if isinstance(v, str):  # a quantity such as "1400 kg"
                fv = to_si_checked(v, unit, field=f"Bicycle.{f}", example=eg, positive=True)
            else:
                try:
                    fv = float(v)
                except (TypeError, ValueError):
                    raise ParameterError(f"Bicycle.{f}", v, f"must be a number in {unit} or a "
                                         f"quantity such as '{eg}'") from None
            if not np.isfinite(fv) or fv <= 0.0:
                allowed = f"must be > 0: a number in {unit} or a quantity such as '{eg}'"
                if f in ("cf", "cr"):
                    allowed += (" (vehdyn uses positive cornering stiffness; for the slides' "
                                "negative SAE values use Bicycle.from_sae)")
                raise ParameterError(f"Bicycle.{f}", v, allowed)
            lo, hi, unit = BICYCLE_RANGES[f]
            if not lo <= fv <= hi:  # beyond these the closed forms lose every digit
                raise ParameterError(f"Bicycle.{f}", v, f"must lie in [{lo:g}, {hi:g}] {unit}")
            object.__setattr__(self, f, fv)
        if self.speed is not None:
            object.__setattr__(self, "speed", _scalar_speed(self.speed, "Bicycle.speed"))

    # -- constructors -----------------------------------------------------------------------
    @classmethod
    def from_sae(cls, mass, yaw_inertia, a, b, cf_sae, cr_sae, **kw) -> Bicycle:
        """From the ME 513 slides' numbers: SAE axes, *negative* axle cornering stiffness.

        ``cf_sae`` and ``cr_sae`` [N/rad] must be negative (the slides' "Critical Mistakes":
        the stiffness is always negative in their vehicle models); they are mapped with
        :func:`vehdyn.conventions.sae_cornering_stiffness_to_iso`.
        """
        for f, v in (("cf_sae", cf_sae), ("cr_sae", cr_sae)):
            if check_finite(f"Bicycle.from_sae.{f}", v) >= 0.0:
                raise ParameterError(
                    f"Bicycle.from_sae.{f}", v, "must be < 0 (SAE convention of the slides)"
                )
        return cls(
            mass,
            yaw_inertia,
            a,
            b,
            conventions.sae_cornering_stiffness_to_iso(cf_sae),
            conventions.sae_cornering_stiffness_to_iso(cr_sae),
            **kw,
        )

    @classmethod
    def from_vehicle(cls, car, speed=None) -> Bicycle:
        """From a :class:`vehdyn.Vehicle`: axle stiffness of its tires at the static loads."""
        car = as_vehicle(car, "car")
        fzf, fzr = car.static_wheel_loads()
        cf = axle_cornering_stiffness(car.front, fzf)
        cr = axle_cornering_stiffness(car.rear, fzr)
        return cls(car.mass, car.yaw_inertia, car.a, car.b, cf, cr, speed=speed, name=car.name)

    def replace(self, **kw) -> Bicycle:
        """A copy with some parameters changed."""
        d = {f: getattr(self, f) for f in self.__dataclass_fields__}
        d.update(kw)
        return Bicycle(**d)

    def _U(self, U):
        if U is None:
            if self.speed is None:
                raise ParameterError("speed", None, "give a speed U [m/s] (no default speed set)")
            return self.speed
        if isinstance(U, str):
            return _scalar_speed(U)
        return U

    # -- parameters -------------------------------------------------------------------------
    @property
    def wheelbase(self) -> float:
        """L = a + b [m]."""
        return self.a + self.b

    @property
    def params(self) -> tuple[float, float, float, float, float, float]:
        """``(m, J, a, b, cf, cr)``."""
        return self.mass, self.yaw_inertia, self.a, self.b, self.cf, self.cr

    # -- steady state -----------------------------------------------------------------------
    @property
    def understeer_gradient(self) -> float:
        """Understeer gradient K [rad/(m/s^2)]: ``delta = L/R + K ay`` (Stability Analysis)."""
        return float(fm.understeer_gradient(self.mass, self.a, self.b, self.cf, self.cr))

    @property
    def understeer_gradient_deg_per_g(self) -> float:
        """Understeer gradient [deg/g] (the slides' Kus)."""
        return float(conventions.deg_per_g(self.understeer_gradient))

    def handling_class(self, rtol: float = 1e-9) -> str:
        """``"understeer"``, ``"neutral"`` or ``"oversteer"`` from the sign of ``a cf - b cr``.

        Neutral when ``|a cf - b cr| <= rtol (a cf + b cr)`` (Stability Analysis: three cases).
        """
        d = self.a * self.cf - self.b * self.cr
        if abs(d) <= rtol * (self.a * self.cf + self.b * self.cr):
            return "neutral"
        return "understeer" if d < 0 else "oversteer"

    def critical_speed(self) -> float:
        """Critical speed [m/s] of an oversteering vehicle, ``sqrt(-L/K)``.

        Raises ParameterError for an understeering or neutral vehicle (ME 513, Common Mistakes:
        critical speed is defined only for an oversteer vehicle).
        """
        cls_ = self.handling_class()
        if cls_ != "oversteer":
            raise ParameterError(
                "critical_speed",
                cls_,
                "is defined only for an oversteering vehicle (K < 0); this one is "
                f"{cls_} (K = {self.understeer_gradient:.4g} rad/(m/s^2)) - use "
                "characteristic_speed() for an understeering vehicle",
            )
        return float(np.sqrt(fm.critical_speed_sq(self.wheelbase, self.understeer_gradient)))

    def characteristic_speed(self) -> float:
        """Characteristic speed [m/s] of an understeering vehicle, ``sqrt(L/K)``.

        Raises ParameterError for an oversteering or neutral vehicle (ME 513, Common Mistakes).
        """
        cls_ = self.handling_class()
        if cls_ != "understeer":
            raise ParameterError(
                "characteristic_speed",
                cls_,
                "is defined only for an understeering vehicle (K > 0); this one is "
                f"{cls_} (K = {self.understeer_gradient:.4g} rad/(m/s^2)) - use "
                "critical_speed() for an oversteering vehicle",
            )
        return float(np.sqrt(fm.characteristic_speed_sq(self.wheelbase, self.understeer_gradient)))

    def _gain_speed(self, U):
        return _speed_array(self._U(U))

    def _finite_gain(self, g, U):
        g = np.asarray(g, dtype=float)
        L, K = self.wheelbase, self.understeer_gradient
        den = L + K * np.asarray(U, dtype=float) ** 2
        if np.any(den <= 0.0):
            raise ParameterError(
                "speed", U, f"must be below the critical speed ({np.sqrt(-L / K):.4g} m/s): no "
                "steady state exists there (the vehicle is unstable)"
            )
        return float(g) if g.ndim == 0 else g

    def yaw_rate_gain(self, U=None):
        """Steady-state yaw-rate gain r/delta_f [1/s] (Yaw Velocity and Lateral Acc. Gains)."""
        U = self._gain_speed(U)
        return self._finite_gain(fm.yaw_rate_gain(self.wheelbase, self.understeer_gradient, U), U)

    def lateral_acceleration_gain(self, U=None):
        """Steady-state lateral-acceleration gain ay/delta_f [(m/s^2)/rad]."""
        U = self._gain_speed(U)
        g = fm.lateral_acceleration_gain(self.wheelbase, self.understeer_gradient, U)
        return self._finite_gain(g, U)

    def curvature_gain(self, U=None):
        """Steady-state curvature gain (1/R)/delta_f [1/(m rad)]."""
        U = self._gain_speed(U)
        return self._finite_gain(fm.curvature_gain(self.wheelbase, self.understeer_gradient, U), U)

    def sideslip_gain(self, U=None):
        """Steady-state sideslip gain beta/delta_f [-] (beta = v/U)."""
        U = self._gain_speed(U)
        g = fm.sideslip_gain(
            self.mass, self.a, self.b, self.cr, self.wheelbase, self.understeer_gradient, U
        )
        return self._finite_gain(g, U)

    def slip_angles(self, lateral_acceleration):
        """Steady-state front and rear axle slip angles [rad] at a lateral acceleration [m/s^2].

        ISO signs: both negative in a left turn (``alpha_r - alpha_f = K ay``).
        """
        ay = finite_array("lateral_acceleration", lateral_acceleration, "m/s^2",
                          parse_units=True)
        return fm.slip_angles_from_lateral_acceleration(
            self.mass, self.a, self.b, self.cf, self.cr, ay
        )

    def steady_state(self, U=None, steer_front=0.0, steer_rear=0.0) -> dict:
        """Steady-state ``v, r, beta, ay, alpha_f, alpha_r`` [SI] for constant steer angles."""
        U = _scalar_speed(self._U(U))
        A = self.system_matrix(U)
        B = self.input_matrix()
        u = np.array([_steer_angle("steer_front", steer_front),
                      _steer_angle("steer_rear", steer_rear)])
        if abs(np.linalg.det(A)) < 1e-14 * np.abs(A).max() ** 2:
            raise ParameterError("speed", U, "is the critical speed: no steady state")
        x = -np.linalg.solve(A, B @ u)
        y = self.output_matrices(U)
        out = y[0] @ x + y[1] @ u
        return dict(zip(BICYCLE_OUTPUTS, (float(o) for o in out), strict=True))

    # -- linear system ----------------------------------------------------------------------
    def system_matrix(self, U=None, form: str = "vr") -> np.ndarray:
        """System matrix A (2x2) at speed U [m/s]; ``form="vr"`` (states v, r) or ``"beta"``."""
        U = _scalar_speed(self._U(U))
        A = fm.system_matrix(*self.params, U)
        if form == "vr":
            return A
        if form == "beta":
            T = np.diag([1.0 / U, 1.0])  # [beta, r] = T [v, r]
            return T @ A @ np.linalg.inv(T)
        raise ParameterError("form", form, "must be 'vr' or 'beta'")

    def input_matrix(self, U=None, form: str = "vr") -> np.ndarray:
        """Input matrix B (2x2), inputs front and rear steer [rad]."""
        B = fm.input_matrix(*self.params)
        if form == "vr":
            return B
        if form == "beta":
            U = _scalar_speed(self._U(U))
            return np.diag([1.0 / U, 1.0]) @ B
        raise ParameterError("form", form, "must be 'vr' or 'beta'")

    def output_matrices(self, U=None) -> tuple[np.ndarray, np.ndarray]:
        """``(C, D)`` of the outputs :data:`BICYCLE_OUTPUTS` from states ``[v, r]``."""
        U = _scalar_speed(self._U(U))
        A = self.system_matrix(U)
        B = self.input_matrix()
        C = np.array(
            [
                [1.0, 0.0],
                [0.0, 1.0],
                [1.0 / U, 0.0],
                [A[0, 0], A[0, 1] + U],
                [1.0 / U, self.a / U],
                [1.0 / U, -self.b / U],
            ]
        )
        D = np.array([[0, 0], [0, 0], [0, 0], [B[0, 0], B[0, 1]], [-1.0, 0.0], [0.0, -1.0]])
        return C, D.astype(float)

    def state_space(self, U=None, form: str = "vr"):
        """python-control ``StateSpace`` at speed U [m/s].

        States ``v`` [m/s] and ``r`` [rad/s] (``form="beta"``: ``beta`` [rad] and ``r``);
        inputs ``delta_f`` and ``delta_r`` [rad]; outputs :data:`BICYCLE_OUTPUTS` (v, r, beta,
        ay, alpha_f, alpha_r).
        """
        import control

        U = _scalar_speed(self._U(U))
        A = self.system_matrix(U, form)
        B = self.input_matrix(U, form)
        C, D = self.output_matrices(U)
        states = ["v", "r"]
        if form == "beta":
            C = C @ np.diag([U, 1.0])
            states = ["beta", "r"]
        return control.ss(
            A,
            B,
            C,
            D,
            states=states,
            inputs=["delta_f", "delta_r"],
            outputs=list(BICYCLE_OUTPUTS),
            name=self.name,
        )

    # -- stability --------------------------------------------------------------------------
    def characteristic_coefficients(self, U=None):
        """``(a2, a3)`` of ``s^2 + a2 s + a3`` (vectorised over U)."""
        return fm.characteristic_coefficients(*self.params, _speed_array(self._U(U)))

    def eigenvalues(self, U=None) -> np.ndarray:
        """Eigenvalues of A [1/s], complex, shape ``U.shape + (2,)`` (vectorised over U)."""
        return fm.eigenvalues(*self.params, _speed_array(self._U(U)))

    def natural_frequency(self, U=None):
        """Undamped natural frequency [rad/s] (NaN where a3 <= 0)."""
        return fm.natural_frequency_damping(*self.params, _speed_array(self._U(U)))[0]

    def damping_ratio(self, U=None):
        """Damping ratio [-] (NaN where a3 <= 0)."""
        return fm.natural_frequency_damping(*self.params, _speed_array(self._U(U)))[1]

    def is_stable(self, U=None):
        """Routh-Hurwitz: stable iff a2 > 0 and a3 > 0 (Stability Analysis; vectorised)."""
        a2, a3 = self.characteristic_coefficients(U)
        res = (np.asarray(a2) > 0) & (np.asarray(a3) > 0)
        return bool(res) if res.ndim == 0 else res

    def stability_margin(self, U=None):
        """``L^2 cf cr + m U^2 (b cr - a cf)`` [N^2 m^2/rad^2]: > 0 stable (the a3 numerator)."""
        U = _speed_array(self._U(U))
        L = self.wheelbase
        return L * L * self.cf * self.cr + self.mass * U * U * (self.b * self.cr - self.a * self.cf)

    # -- time response ----------------------------------------------------------------------
    def outputs_from_states(self, U, x, steer_front, steer_rear) -> dict:
        """All outputs (arrays) from states ``x`` (N, 2) and the steer histories [rad]."""
        C, D = self.output_matrices(U)
        v = np.ascontiguousarray(x[:, 0])
        r = np.ascontiguousarray(x[:, 1])
        df = np.asarray(steer_front, dtype=float)
        dr = np.asarray(steer_rear, dtype=float)
        return {
            name: C[i, 0] * v + C[i, 1] * r + D[i, 0] * df + D[i, 1] * dr
            for i, name in enumerate(BICYCLE_OUTPUTS)
        }

    def simulate(
        self,
        speed=None,
        steer=0.0,
        t_end: float = 3.0,
        dt: float = 0.01,
        *,
        steer_rear=0.0,
        hold: str = "zoh",
        x0=None,
    ):
        """Time response to front (and rear) steer inputs at constant speed.

        Parameters
        ----------
        speed : float or str
            Forward speed U [m/s] (or a string with units, "60 km/h").
        steer, steer_rear : TimeInput, callable of t, or float
            Front and rear road-wheel angles [rad].
        t_end, dt : float
            Duration and step [s].
        hold : {"zoh", "foh"}
            Input hold of the exact discretisation (zero-order: exact for steps at samples;
            first-order: exact for piecewise-linear inputs).
        x0 : array_like, optional
            Initial ``[v, r]``.

        Returns
        -------
        vehdyn.SimResult
            Columns :data:`BICYCLE_UNITS` against ``time``.
        """
        from ..maneuvers.base import evaluate

        U = _scalar_speed(self._U(speed))
        t = time_grid(t_end, dt)
        df = evaluate(steer, t, "steer", "rad")
        dr = evaluate(steer_rear, t, "steer_rear", "rad")
        A = self.system_matrix(U)
        B = self.input_matrix()
        return _bicycle_result(self, U, t, dt, A, B, df, dr, None, hold, x0, {"model": "Bicycle"},
                               steer, steer_rear)

    def describe(self) -> dict:
        """Parameters as a dict (SI)."""
        return {f: getattr(self, f) for f in self.__dataclass_fields__}


def _bicycle_result(bike, U, t, dt, A, B, df, dr_open, rear_law, hold, x0, meta, steer, steer_rear):
    """Simulate ``x' = A x + B [df, dr]`` and assemble a SimResult with every output.

    ``rear_law`` (H, kstar) closes the rear-steer loop ``dr = H x + kstar df + dr_open``; the
    system matrix A then already includes ``B_r H`` and this function rebuilds dr afterwards.
    """
    from ..sim import SimResult

    # heading is integrated exactly with the states: psi' = r
    n = A.shape[0]
    Aa = np.zeros((n + 1, n + 1))
    Aa[:n, :n] = A
    Aa[n, 1] = 1.0
    Ba = np.vstack([B, np.zeros((1, B.shape[1]))])
    x0a = np.zeros(n + 1)
    if x0 is not None:
        x0a[:n] = np.asarray(x0, dtype=float)
    xa = simulate_lti(Aa, Ba, np.column_stack([df, dr_open]), dt, x0a, hold)
    x, heading = xa[:, :n], xa[:, n]
    if rear_law is not None:
        H, kstar = rear_law
        dr = x @ np.asarray(H, dtype=float) + kstar * df + dr_open
    else:
        dr = dr_open
    if not np.all(np.isfinite(xa)) or np.any(np.abs(x[:, 0]) > 1.5 * U):
        k = int(np.argmax(~np.isfinite(xa).all(axis=1) | (np.abs(x[:, 0]) > 1.5 * U)))
        raise SimulationError(
            "divergence",
            t[k],
            f"lateral velocity {x[k, 0]:.3g} m/s exceeds 1.5 U: the linear model diverged "
            "(unstable above its critical speed?)",
        )
    out = bike.outputs_from_states(U, x, df, dr)
    X, Y = planar_trajectory(U, out["lateral_velocity"], heading, dt)
    out.update(x=X, y=Y, heading=heading, steer_front=df, steer_rear=dr)
    out["curvature"] = out["yaw_rate"] / U
    ay_max = float(np.max(np.abs(out["lateral_acceleration"])))
    alpha_max = float(max(np.max(np.abs(out["slip_angle_front"])),
                          np.max(np.abs(out["slip_angle_rear"]))))

    def _desc(u):
        return u.describe() if hasattr(u, "describe") else (u if np.isscalar(u) else repr(u))

    info = {
        "speed": U,
        "dt": dt,
        "hold": hold,
        "parameters": bike.describe(),
        "steer": _desc(steer),
        "steer_rear": _desc(steer_rear),
        "validity": {
            "max_lateral_acceleration_g": ay_max / GRAVITY,
            "max_slip_angle_deg": float(np.degrees(alpha_max)),
            "within_linear_range": bool(
                ay_max <= fm.LINEAR_LATERAL_ACCELERATION_LIMIT
                and alpha_max <= fm.LINEAR_SLIP_ANGLE_LIMIT
            ),
        },
    }
    info.update(meta)
    return SimResult(t, out, BICYCLE_UNITS, info)
