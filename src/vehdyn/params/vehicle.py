"""The vehicle: masses, inertias, CG, axles, steering, aerodynamics and driveline."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..conventions import GRAVITY
from ..errors import ParameterError
from .base import ParamsBase, quantity
from .parts import Aero, Axle, Driveline, Steering
from .plausibility import check_vehicle as check_vehicle_plausibility
from .powertrain import Powertrain

__all__ = ["Vehicle"]


@dataclass(frozen=True)
class Vehicle(ParamsBase):
    """A two-axle road vehicle, in SI units and ISO 8855 axes.

    ``mass`` is the total mass and ``yaw_inertia`` the total yaw inertia about the CG (the
    bicycle model's m and J). ``a`` and ``b`` are the distances from the total CG to the front
    and rear axles, ``cg_height`` the total CG height above ground. ``roll_inertia`` and
    ``pitch_inertia`` are the sprung mass's, about axes through the sprung-mass CG;
    ``roll_pitch_product`` is I_xz of the sprung mass. Models that need the sprung-mass CG use
    :meth:`sprung_cg` (from the unsprung masses at the axles, at ``unsprung_cg_height``).
    """

    mass: float = quantity(unit="kg", gt=0.0)
    yaw_inertia: float = quantity(unit="kg*m^2", gt=0.0)
    a: float = quantity(unit="m", gt=0.0, lt=20.0)
    b: float = quantity(unit="m", gt=0.0, lt=20.0)
    name: str = "vehicle"
    cg_height: float = quantity(0.55, unit="m", gt=0.0, lt=5.0)
    roll_inertia: float = quantity(500.0, unit="kg*m^2", gt=0.0)
    pitch_inertia: float = quantity(2000.0, unit="kg*m^2", gt=0.0)
    roll_pitch_product: float = quantity(0.0, unit="kg*m^2")
    unsprung_cg_height: float | None = quantity(None, unit="m", gt=0.0, optional=True)
    front: Axle = field(default_factory=Axle)
    rear: Axle = field(default_factory=Axle)
    steering: Steering = field(default_factory=Steering)
    aero: Aero = field(default_factory=Aero)
    driveline: Driveline = field(default_factory=Driveline)
    powertrain: Powertrain | None = None  # engine/motor, gearbox, brakes (vehdyn.performance)
    description: str = ""
    source: str = ""

    def _check(self) -> None:
        mu = self.front.unsprung_mass + self.rear.unsprung_mass
        if mu >= self.mass:
            raise ParameterError(
                "Vehicle.front.unsprung_mass + Vehicle.rear.unsprung_mass",
                mu,
                f"must be less than the total mass ({self.mass:g} kg)",
            )
        if self.unsprung_cg_height is not None and self.unsprung_cg_height >= self.cg_height:
            raise ParameterError(
                "Vehicle.unsprung_cg_height",
                self.unsprung_cg_height,
                f"must be below cg_height ({self.cg_height:g} m)",
            )
        for name in ("name", "description", "source"):
            if not isinstance(getattr(self, name), str):
                raise ParameterError(f"Vehicle.{name}", getattr(self, name), "must be a string")
        check_vehicle_plausibility(self)

    # -- geometry and loads -------------------------------------------------------------
    @property
    def wheelbase(self) -> float:
        """Wheelbase L = a + b [m]."""
        return self.a + self.b

    @property
    def sprung_mass(self) -> float:
        """Sprung mass [kg]: total minus both axles' unsprung masses."""
        return self.mass - self.front.unsprung_mass - self.rear.unsprung_mass

    @property
    def weight(self) -> float:
        """Total weight m g [N]."""
        return self.mass * GRAVITY

    def static_axle_loads(self) -> tuple[float, float]:
        """Static front and rear axle loads ``(m g b/L, m g a/L)`` [N] on level ground."""
        w = self.weight
        return w * self.b / self.wheelbase, w * self.a / self.wheelbase

    def static_wheel_loads(self) -> tuple[float, float]:
        """Static load of one front and one rear tire [N] (axle load over tires per axle)."""
        wf, wr = self.static_axle_loads()
        return wf / self.front.tires_per_axle, wr / self.rear.tires_per_axle

    @property
    def wheel_centre_height(self) -> float:
        """Unsprung-mass CG height [m] (``unsprung_cg_height`` or the mean loaded radius)."""
        if self.unsprung_cg_height is not None:
            return self.unsprung_cg_height
        return 0.5 * (self.front.tire.rolling_radius + self.rear.tire.rolling_radius)

    def sprung_cg(self) -> tuple[float, float, float]:
        """Sprung-mass CG ``(a_s, b_s, h_s)`` [m]: distances to the axles and height.

        Slides, Roll Angle example: ``a* = L (Wr - Wur)/Ws``, ``b* = L (Wf - Wuf)/Ws`` and
        ``h_s = (h W - r (Wuf + Wur)) / Ws``.
        """
        m_s = self.sprung_mass
        L = self.wheelbase
        m_f = self.mass * self.b / L
        m_r = self.mass * self.a / L
        a_s = L * (m_r - self.rear.unsprung_mass) / m_s
        b_s = L * (m_f - self.front.unsprung_mass) / m_s
        m_u = self.front.unsprung_mass + self.rear.unsprung_mass
        h_s = (self.cg_height * self.mass - self.wheel_centre_height * m_u) / m_s
        return a_s, b_s, h_s

    @property
    def axle_cornering_stiffness(self) -> tuple[float, float]:
        """Front and rear axle cornering stiffness [N/rad] from the tire specs (positive)."""
        return self.front.cornering_stiffness, self.rear.cornering_stiffness

    def with_tires(self, front=None, rear=None) -> Vehicle:
        """A copy with other front and/or rear TireSpec."""
        f = self.front if front is None else self.front.replace(tire=front)
        r = self.rear if rear is None else self.rear.replace(tire=rear)
        return self.replace(front=f, rear=r)
