"""The linear 3-dof (side slip, yaw, roll) vehicle handling model.

ME 513 slides, CH 6 "HIGHER ORDER HANDLING MODELS", "3 dof Vehicle Handling Model": the bicycle
model extended with the roll of the sprung mass about the roll axis. Written here in ISO 8855
axes (x forward, y left, z up; roll positive right side down) with positive axle cornering
stiffnesses ``C`` (``Fy = -C alpha``). With the states ``x = [v, r, p, phi]`` (lateral velocity,
yaw rate, roll rate, roll angle) at constant forward speed U::

    m (v' + U r) - m_s h* p'           = Fyf + Fyr
    I_zz r' - I_xz p'                  = a Fyf - b Fyr
    I_xx p' - I_xz r' - m_s h* (v' + U r) = (m_s g h* - k_phi) phi - c_phi p
    phi'                               = p

``h*`` is the height of the sprung CG above the roll axis, ``I_xx = I_xx,s + m_s h*^2`` the
sprung mass's roll inertia about the roll axis (``I_xx,s`` about its CG, ``Vehicle.roll_inertia``;
the kinetic energy of the rolling sprung mass gives this symmetric mass matrix), ``k_phi`` and
``c_phi`` the total roll stiffness and damping. The slides' SAE form has ``+ m_s h* p'`` in the
lateral equation and ``- m_s h* U`` in the roll row: SAE y and z point the other way, so a
positive roll moves the sprung CG to +y there and to -y here.

Tires: ``alpha_f = (v + a r)/U - delta - eps_f phi``, ``alpha_r = (v - b r)/U - eps_r phi`` and
``Fy_i = -C_i alpha_i + C_gamma,i gamma_i`` with the camber ``gamma_i = kappa_i phi``. The roll
steer coefficients ``eps_i = d(delta_i)/d(phi)`` [rad/rad] are in ISO sign (positive: the wheel
steers to the left when the body rolls right side down, as in a left turn): a negative front
and a positive rear roll steer add understeer. ``kappa_i = d(gamma_i)/d(phi)`` is the wheel
inclination per roll angle, with ``gamma`` positive leaning the wheel top to the left (+y), so
that ``C_gamma gamma`` with ``C_gamma >= 0`` is the camber thrust towards the lean. Independent
suspensions whose wheels lean with the body have ``kappa ~ -1``. All default to zero (the
slides' model).

Steady state (slides' Exercise 2: the roll dof does not change the steady handling when there
is no roll steer or camber): ``phi = G ay`` with ``G = m_s h* / (k_phi - m_s g h*)`` (the slides'
"Steady State Roll Angle" for beam axles) and ``r/delta = U / (L + K_eff U^2)`` with
``K_eff = (m/L)(b/C_f - a/C_r) - G (e_f/C_f - e_r/C_r)``, ``e_i = C_i eps_i + C_gamma,i kappa_i``.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from ..conventions import GRAVITY
from ..errors import ParameterError, SimulationError, check_finite, check_positive
from ._checks import as_vehicle
from .axis import sprung_cg_height_above_roll_axis

__all__ = ["Handling3Dof", "HANDLING3DOF_STATES", "HANDLING3DOF_OUTPUTS", "HANDLING3DOF_UNITS"]

#: States of :meth:`Handling3Dof.state_space`, in order.
HANDLING3DOF_STATES = ("v", "r", "p", "phi")

#: Outputs of :meth:`Handling3Dof.state_space`, in order.
HANDLING3DOF_OUTPUTS = (
    "lateral_velocity",
    "yaw_rate",
    "roll_rate",
    "roll_angle",
    "sideslip",
    "lateral_acceleration",
    "slip_angle_front",
    "slip_angle_rear",
)

#: Units of the columns of :meth:`Handling3Dof.simulate`.
HANDLING3DOF_UNITS = {
    "lateral_velocity": "m/s",
    "yaw_rate": "rad/s",
    "roll_rate": "rad/s",
    "roll_angle": "rad",
    "sideslip": "rad",
    "lateral_acceleration": "m/s^2",
    "slip_angle_front": "rad",
    "slip_angle_rear": "rad",
    "steer_front": "rad",
}

_POSITIVE = ("mass", "sprung_mass", "yaw_inertia", "roll_inertia", "a", "b", "cf", "cr")
_NONNEG = ("roll_damping", "camber_stiffness_front", "camber_stiffness_rear")
_FINITE = (
    "roll_arm",
    "roll_stiffness",
    "roll_steer_front",
    "roll_steer_rear",
    "roll_camber_front",
    "roll_camber_rear",
    "roll_yaw_product",
)


def _speed(U) -> float:
    if isinstance(U, str):
        from ..units import to_si

        U = to_si(U, "m/s", field="speed")
    v = check_positive("speed", U)
    if not 1e-3 <= v <= 1e6:  # the model divides by U (as vehdyn.handling.SPEED_RANGE)
        raise ParameterError("speed", U, "must be a finite speed in [0.001, 1e+06] m/s "
                             "(the model divides by U)")
    return v


@dataclass(frozen=True)
class Handling3Dof:
    """Linear 3-dof handling model: lateral velocity, yaw rate, roll rate and roll angle.

    Parameters
    ----------
    mass : float
        Total mass m [kg].
    sprung_mass : float
        Sprung mass m_s [kg], <= m.
    yaw_inertia : float
        Yaw inertia I_zz of the vehicle about its CG [kg m^2].
    roll_inertia : float
        Roll inertia of the sprung mass about its own CG [kg m^2]; the model uses
        ``roll_inertia + m_s h*^2`` about the roll axis.
    a, b : float
        CG to front / rear axle [m].
    cf, cr : float
        Axle cornering stiffnesses [N/rad], positive.
    roll_arm : float
        ``h*``, sprung CG height above the roll axis [m].
    roll_stiffness : float
        Total roll stiffness ``k_phi`` (springs and bars) [N m/rad]; must exceed
        ``m_s g h*`` (else the body is unstable in roll).
    roll_damping : float
        Total roll damping ``c_phi`` [N m s/rad], >= 0.
    roll_steer_front, roll_steer_rear : float
        Roll steer ``d(delta)/d(phi)`` [rad/rad], ISO sign (see the module notes). Default 0.
    roll_camber_front, roll_camber_rear : float
        Camber per roll ``d(gamma)/d(phi)`` [rad/rad]. Default 0.
    camber_stiffness_front, camber_stiffness_rear : float
        Axle camber-thrust stiffness ``C_gamma`` [N/rad], >= 0. Default 0.
    roll_yaw_product : float
        Product of inertia ``I_xz`` of the sprung mass in ISO axes [kg m^2]. Default 0 (the
        slides assume symmetry, I_xz = 0).
    speed : float, optional
        Default forward speed [m/s].
    name : str
        Label.

    Source: ME 513 slides, CH 6 "3 dof Vehicle Handling Model".
    """

    mass: float
    sprung_mass: float
    yaw_inertia: float
    roll_inertia: float
    a: float
    b: float
    cf: float
    cr: float
    roll_arm: float
    roll_stiffness: float
    roll_damping: float = 0.0
    roll_steer_front: float = 0.0
    roll_steer_rear: float = 0.0
    roll_camber_front: float = 0.0
    roll_camber_rear: float = 0.0
    camber_stiffness_front: float = 0.0
    camber_stiffness_rear: float = 0.0
    roll_yaw_product: float = 0.0
    speed: float | None = None
    name: str = "handling-3dof"

    def __post_init__(self) -> None:
        cls = type(self).__name__
        for f in _POSITIVE:
            object.__setattr__(self, f, check_positive(f"{cls}.{f}", getattr(self, f)))
        for f in _NONNEG:
            val = check_positive(f"{cls}.{f}", getattr(self, f), allow_zero=True)
            object.__setattr__(self, f, val)
        for f in _FINITE:
            object.__setattr__(self, f, check_finite(f"{cls}.{f}", getattr(self, f)))
        if self.sprung_mass > self.mass:
            raise ParameterError(
                f"{cls}.sprung_mass", self.sprung_mass, f"must be <= mass ({self.mass:g} kg)"
            )
        w_h = self.sprung_mass * GRAVITY * self.roll_arm
        if not self.roll_stiffness > w_h:
            raise ParameterError(
                f"{cls}.roll_stiffness",
                self.roll_stiffness,
                f"must exceed m_s g h* = {w_h:.6g} N m/rad, else the body is unstable in roll",
            )
        det = self.mass * self.roll_inertia_about_axis - (self.sprung_mass * self.roll_arm) ** 2
        if not det * self.yaw_inertia - self.mass * self.roll_yaw_product**2 > 0.0:
            raise ParameterError(
                f"{cls}.roll_yaw_product",
                self.roll_yaw_product,
                "is too large: the mass matrix must be positive definite",
            )
        if self.speed is not None:
            object.__setattr__(self, "speed", _speed(self.speed))

    # -- constructors -----------------------------------------------------------------------
    @classmethod
    def from_vehicle(
        cls,
        vehicle,
        *,
        roll_damping=None,
        speed=None,
        **coefficients,
    ) -> Handling3Dof:
        """From a :class:`vehdyn.Vehicle`.

        Axle cornering stiffness from the tire specs (``Axle.cornering_stiffness``), roll arm
        ``h*`` from the roll centres (:func:`vehdyn.roll.sprung_cg_height_above_roll_axis`),
        roll stiffness ``sum Axle.roll_stiffness``; roll damping by default from the dampers at
        the spring track, ``sum c s^2 / 2`` (the roll-stiffness formula of the slides'
        "CALCULATION of ROLL STIFFNESS" applied to the dampers). ``coefficients`` are the
        optional roll steer / camber keywords of the class.
        """
        v = as_vehicle(vehicle)
        if roll_damping is None:
            roll_damping = sum(
                0.5 * ax.damping * ax.effective_spring_track**2 for ax in (v.front, v.rear)
            )
        unknown = set(coefficients) - {f.name for f in fields(cls)}
        if unknown:
            raise ParameterError(
                "Handling3Dof.from_vehicle", sorted(unknown), "unknown keyword arguments"
            )
        return cls(
            mass=v.mass,
            sprung_mass=v.sprung_mass,
            yaw_inertia=v.yaw_inertia,
            roll_inertia=v.roll_inertia,
            a=v.a,
            b=v.b,
            cf=v.front.cornering_stiffness,
            cr=v.rear.cornering_stiffness,
            roll_arm=sprung_cg_height_above_roll_axis(v),
            roll_stiffness=v.front.roll_stiffness + v.rear.roll_stiffness,
            roll_damping=roll_damping,
            speed=speed,
            name=v.name,
            **coefficients,
        )

    def replace(self, **kw) -> Handling3Dof:
        """A copy with some parameters changed (validated again)."""
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(kw)
        return type(self)(**d)

    def _U(self, U) -> float:
        if U is None:
            if self.speed is None:
                raise ParameterError("speed", None, "give a speed U [m/s] (no default speed set)")
            return self.speed
        return _speed(U)

    # -- derived parameters -----------------------------------------------------------------
    @property
    def wheelbase(self) -> float:
        """L = a + b [m]."""
        return self.a + self.b

    @property
    def roll_inertia_about_axis(self) -> float:
        """``I_xx,s + m_s h*^2`` [kg m^2]: sprung-mass roll inertia about the roll axis."""
        return self.roll_inertia + self.sprung_mass * self.roll_arm**2

    @property
    def roll_force_coefficients(self) -> tuple[float, float]:
        """``(e_f, e_r) = C eps + C_gamma kappa`` [N/rad]: axle lateral force per roll angle."""
        e_f = self.cf * self.roll_steer_front + self.camber_stiffness_front * self.roll_camber_front
        e_r = self.cr * self.roll_steer_rear + self.camber_stiffness_rear * self.roll_camber_rear
        return e_f, e_r

    @property
    def roll_gradient(self) -> float:
        """Steady roll per lateral acceleration ``G = m_s h* / (k_phi - m_s g h*)`` [rad/(m/s^2)].

        Source: ME 513 slides, "Steady State Roll Angle" (beam axles).
        """
        w_h = self.sprung_mass * self.roll_arm
        return w_h / (self.roll_stiffness - GRAVITY * w_h)

    @property
    def understeer_gradient(self) -> float:
        """Effective understeer gradient ``K_eff`` [rad/(m/s^2)], roll steer and camber included.

        ``K_eff = (m/L)(b/C_f - a/C_r) - G (e_f/C_f - e_r/C_r)``; with no roll steer or camber
        it is the bicycle model's K.
        """
        e_f, e_r = self.roll_force_coefficients
        L = self.wheelbase
        k_bike = self.mass / L * (self.b / self.cf - self.a / self.cr)
        return k_bike - self.roll_gradient * (e_f / self.cf - e_r / self.cr)

    # -- matrices ---------------------------------------------------------------------------
    def mass_matrix(self) -> np.ndarray:
        """The mass matrix M of ``M x' = A_i x + B_i delta`` (states v, r, p, phi)."""
        msh = self.sprung_mass * self.roll_arm
        ixz = self.roll_yaw_product
        return np.array(
            [
                [self.mass, 0.0, -msh, 0.0],
                [0.0, self.yaw_inertia, -ixz, 0.0],
                [-msh, -ixz, self.roll_inertia_about_axis, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ]
        )

    def force_matrices(self, U=None) -> tuple[np.ndarray, np.ndarray]:
        """``(A_i, B_i)`` of ``M x' = A_i x + B_i delta`` at speed U [m/s] (slides' form)."""
        U = self._U(U)
        m, a, b, cf, cr = self.mass, self.a, self.b, self.cf, self.cr
        msh = self.sprung_mass * self.roll_arm
        e_f, e_r = self.roll_force_coefficients
        Ai = np.array(
            [
                [-(cf + cr) / U, -(a * cf - b * cr) / U - m * U, 0.0, e_f + e_r],
                [-(a * cf - b * cr) / U, -(a * a * cf + b * b * cr) / U, 0.0, a * e_f - b * e_r],
                [0.0, msh * U, -self.roll_damping, GRAVITY * msh - self.roll_stiffness],
                [0.0, 0.0, 1.0, 0.0],
            ]
        )
        Bi = np.array([[cf], [a * cf], [0.0], [0.0]])
        return Ai, Bi

    def system_matrices(self, U=None) -> tuple[np.ndarray, np.ndarray]:
        """``(A, B) = (M^-1 A_i, M^-1 B_i)`` of ``x' = A x + B delta`` at speed U."""
        Ai, Bi = self.force_matrices(U)
        M = self.mass_matrix()
        return np.linalg.solve(M, Ai), np.linalg.solve(M, Bi)

    def output_matrices(self, U=None) -> tuple[np.ndarray, np.ndarray]:
        """``(C, D)`` for :data:`HANDLING3DOF_OUTPUTS` (ay = v' + U r, slip angles)."""
        U = self._U(U)
        A, B = self.system_matrices(U)
        C = np.zeros((8, 4))
        D = np.zeros((8, 1))
        C[0:4, 0:4] = np.eye(4)
        C[4, 0] = 1.0 / U
        C[5] = A[0]
        C[5, 1] += U
        D[5, 0] = B[0, 0]
        C[6] = [1.0 / U, self.a / U, 0.0, -self.roll_steer_front]
        D[6, 0] = -1.0
        C[7] = [1.0 / U, -self.b / U, 0.0, -self.roll_steer_rear]
        return C, D

    def state_space(self, U=None):
        """python-control ``StateSpace`` at speed U [m/s].

        States ``v, r, p, phi``; input ``delta_f`` [rad] (front road-wheel angle); outputs
        :data:`HANDLING3DOF_OUTPUTS`.
        """
        import control

        U = self._U(U)
        A, B = self.system_matrices(U)
        C, D = self.output_matrices(U)
        return control.ss(
            A,
            B,
            C,
            D,
            states=list(HANDLING3DOF_STATES),
            inputs=["delta_f"],
            outputs=list(HANDLING3DOF_OUTPUTS),
            name=self.name,
        )

    # -- analyses ---------------------------------------------------------------------------
    def eigenvalues(self, U=None) -> np.ndarray:
        """Eigenvalues of A at speed U [1/s] (4, complex), sorted by real part."""
        A, _ = self.system_matrices(U)
        ev = np.linalg.eigvals(A)
        return ev[np.argsort(ev.real)]

    def is_stable(self, U=None) -> bool:
        """True when every eigenvalue has a negative real part at speed U."""
        return bool(np.all(self.eigenvalues(U).real < 0.0))

    def steady_state(self, U=None, steer=1.0) -> dict:
        """Steady-state response to a constant front steer ``steer`` [rad] at speed U.

        Solves ``A_i x = -B_i delta`` (the mass matrix drops out). Returns the states and the
        outputs (``lateral_acceleration = U r``) as floats.

        Raises
        ------
        ParameterError
            At the critical speed of an oversteering vehicle (singular steady state).
        """
        U = self._U(U)
        d = check_finite("steer", steer)
        Ai, Bi = self.force_matrices(U)
        L = self.wheelbase
        if abs(L + self.understeer_gradient * U * U) <= 1e-9 * L:
            raise ParameterError(
                "speed", U, "is the critical speed (L + K_eff U^2 = 0): no steady state exists"
            )
        x = np.linalg.solve(Ai, -Bi[:, 0] * d)
        C, D = self.output_matrices(U)
        y = C @ x + D[:, 0] * d
        y[5] = U * x[1]
        return dict(zip(HANDLING3DOF_OUTPUTS, (float(val) for val in y), strict=True))

    def yaw_rate_gain(self, U=None) -> float:
        """Steady yaw-rate gain r/delta [1/s]; equals ``U / (L + K_eff U^2)``."""
        return self.steady_state(U, 1.0)["yaw_rate"]

    def roll_angle_gain(self, U=None) -> float:
        """Steady roll angle per front steer [rad/rad]; equals ``G U r/delta``."""
        return self.steady_state(U, 1.0)["roll_angle"]

    def lateral_acceleration_gain(self, U=None) -> float:
        """Steady lateral acceleration per steer ``U r/delta`` [m/s^2/rad]."""
        return self.steady_state(U, 1.0)["lateral_acceleration"]

    # -- time response ----------------------------------------------------------------------
    def simulate(self, speed=None, steer=0.0, t_end: float = 3.0, dt: float = 0.005, *, x0=None):
        """Time response to a front steer input at constant speed (exact discretisation).

        Parameters
        ----------
        speed : float or str
            Forward speed U [m/s].
        steer : TimeInput, callable of t, or float
            Front road-wheel angle [rad].
        t_end, dt : float
            Duration and fixed step [s].
        x0 : array_like, optional
            Initial ``[v, r, p, phi]``.

        Returns
        -------
        vehdyn.SimResult
            Columns :data:`HANDLING3DOF_UNITS` against time.

        Raises
        ------
        SimulationError
            If the response diverges (unstable above the critical speed) or the roll angle
            leaves the linear range (|phi| > 0.5 rad).
        """
        from ..handling.lti import simulate_lti, time_grid
        from ..maneuvers.base import evaluate
        from ..sim import SimResult

        U = self._U(speed)
        t = time_grid(t_end, dt)
        u = evaluate(steer, t, "steer", "rad")
        A, B = self.system_matrices(U)
        x = simulate_lti(A, B, u[:, None], dt, x0)
        bad = ~np.isfinite(x).all(axis=1) | (np.abs(x[:, 3]) > 0.5) | (np.abs(x[:, 0]) > 1.5 * U)
        if np.any(bad):
            k = int(np.argmax(bad))
            raise SimulationError(
                "divergence",
                t[k],
                f"roll angle {x[k, 3]:.3g} rad or lateral velocity {x[k, 0]:.3g} m/s left the "
                "linear 3-dof model's range",
            )
        C, D = self.output_matrices(U)
        y = x @ C.T + u[:, None] @ D.T
        data = {name: y[:, i] for i, name in enumerate(HANDLING3DOF_OUTPUTS)}
        data["steer_front"] = u
        meta = {
            "model": "Handling3Dof",
            "speed": U,
            "dt": dt,
            "parameters": self.describe(),
            "steer": steer.describe() if hasattr(steer, "describe") else repr(steer),
        }
        return SimResult(t, data, HANDLING3DOF_UNITS, meta)

    def describe(self) -> dict:
        """Parameters as a dict (SI)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}
