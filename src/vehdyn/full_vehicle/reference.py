"""The 14-dof full vehicle written readably: named states, named parameters, one function per
subsystem.

This is the model's reference. It computes the same equations as the compiled right-hand side
(:func:`vehdyn.full_vehicle.kernel.rhs`) in plain Python over a :class:`State` with named
fields and the parameter record of :func:`~vehdyn.full_vehicle.packing.pack_parameters`, read
by name (``P["sprung_mass"]``). Every equation is one of the small functions of
:mod:`~vehdyn.full_vehicle.physics`, :mod:`~vehdyn.full_vehicle.corner` and
:mod:`~vehdyn.full_vehicle.body` (the single source both assemble); the tires are evaluated
with each model's own ``forces()`` (numpy, exact math) instead of the compiled four-wheel
kernel. A test holds the compiled right-hand side equal to :meth:`ReferenceModel.derivatives`
at random states and inputs on every shipped vehicle.

The model (ISO 8855 axes, SI):

1. **Aerodynamics** (:func:`aerodynamics`): drag, side force, lift and yaw moment from the air
   velocity relative to the car; the side force and the drag act at the centre of pressure
   height (roll moment about the roll axis, pitch moment about the sprung CG).
2. **Driveline** (:func:`driveline`): scripted torques or the speed driver, within the limits.
3. **Wheels** (:func:`wheel_kinematics`): each wheel's road height, tire deflection and load
   (a spring and damper that cannot pull), its contact-patch velocity in the wheel frame and
   the relaxation-length slip dynamics.
4. **Suspension** (:func:`suspension`): per axle, independent corners (springs through their
   motion ratio) or a rigid beam axle; anti-roll bars; each wheel's camber from body roll,
   jounce and camber gain (independent) or the axle's roll (beam).
5. **Tires** (:func:`tire_forces`): the models' forces at load, slips, camber, speed and road
   adhesion; low-speed damping; wheel spin (:func:`wheel_spin`).
6. **Body** (:func:`body_equations`): the generalised forces and the Lagrangian body equations
   ``M(phi) dnu/dt + c = Q`` of :mod:`~vehdyn.full_vehicle.body`; lateral tire forces reach
   the body at the roll centres (their links' vertical components at independent corners),
   longitudinal ones at ground level.
7. **Unsprung masses** (:func:`unsprung_equations`): tire load, suspension force, anti-roll
   bar couple, link forces and gravity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ..road.friction import uniform_friction
from ..tires import from_spec
from . import layout as L
from .body import (
    aerodynamic_body_moments,
    body_accelerations,
    body_mass_matrix_entries,
    body_velocity_terms,
    mass_matrix,
)
from .corner import (
    antiroll_bar_moment,
    axle_roll_angle,
    beam_axle_spring_forces,
    body_point_height,
    body_point_velocity,
    independent_suspension_force,
    link_vertical_forces,
    tire_normal_load,
    unsprung_acceleration,
    wheel_camber_beam,
    wheel_camber_independent,
)
from .packing import pack_parameters
from .physics import (
    ackermann_angles,
    aerodynamic_loads,
    limit_torques,
    low_speed_slip_damping,
    low_speed_weight,
    road_height,
    sliding_deflection_release,
    smooth_sign,
    speed_driver_torques,
    transient_slip_rate,
    wheel_centre_velocity,
    wheel_frame_velocity,
    wheel_spin_acceleration,
    wind_velocity_cs,
)

__all__ = ["State", "Inputs", "ReferenceModel", "body_mass_matrix", "aerodynamics",
           "driveline", "wheel_kinematics", "suspension", "tire_forces", "wheel_spin",
           "body_equations", "unsprung_equations"]

_QUAD = ("zu", "zud", "omega", "kappa", "tan_alpha")


@dataclass
class State:
    """The full vehicle's state with named fields (vectors: fl, fr, rl, rr)."""

    x: float = 0.0  # earth-fixed CG position [m]
    y: float = 0.0
    psi: float = 0.0  # yaw angle [rad]
    z: float = 0.0  # heave of the roll-axis point under the sprung CG [m]
    phi: float = 0.0  # roll about the roll axis [rad]
    theta: float = 0.0  # pitch about the sprung CG [rad]
    u: float = 0.0  # chassis velocities [m/s] and rates [rad/s]
    v: float = 0.0
    w: float = 0.0
    p: float = 0.0
    q: float = 0.0
    r: float = 0.0
    zu: np.ndarray = field(default_factory=lambda: np.zeros(4))  # unsprung heights [m]
    zud: np.ndarray = field(default_factory=lambda: np.zeros(4))  # their velocities [m/s]
    omega: np.ndarray = field(default_factory=lambda: np.zeros(4))  # wheel spins [rad/s]
    kappa: np.ndarray = field(default_factory=lambda: np.zeros(4))  # transient slip ratios
    tan_alpha: np.ndarray = field(default_factory=lambda: np.zeros(4))  # transient tan(alpha)
    speed_integral: float = 0.0  # speed driver's integral [m]

    @classmethod
    def from_vector(cls, s) -> State:
        """The named state of the flat state vector (layout :mod:`vehdyn.full_vehicle.layout`)."""
        s = np.asarray(s, dtype=float)
        return cls(*s[:12], s[L.S_ZU:L.S_ZU + 4].copy(), s[L.S_ZUD:L.S_ZUD + 4].copy(),
                   s[L.S_OMEGA:L.S_OMEGA + 4].copy(), s[L.S_KAPPA:L.S_KAPPA + 4].copy(),
                   s[L.S_TANA:L.S_TANA + 4].copy(), float(s[L.S_PI]))

    def to_vector(self) -> np.ndarray:
        """The flat state vector."""
        s = np.zeros(L.N_STATE)
        s[:12] = [getattr(self, f.name) for f in fields(self)[:12]]
        for name, at in zip(_QUAD, (L.S_ZU, L.S_ZUD, L.S_OMEGA, L.S_KAPPA, L.S_TANA)):
            s[at:at + 4] = getattr(self, name)
        s[L.S_PI] = self.speed_integral
        return s


@dataclass
class Inputs:
    """What drives the car during one step: the mean front road-wheel angle [rad] (split by
    the steering geometry), scripted drive and brake torques [N m], the speed driver's target
    speed [m/s] and its acceleration [m/s^2]."""

    delta: float = 0.0
    drive_torque: float = 0.0
    brake_torque: float = 0.0
    v_target: float = 0.0
    a_target: float = 0.0


def body_mass_matrix(vehicle, **kwargs) -> np.ndarray:
    """The body's coupled mass matrix at rest (``phi = 0``) [kg, kg m, kg m^2] in the order of
    the body velocities ``(u, v, w, p, q, r)`` (layout ``S_U .. S_R``): symmetric and positive
    definite (the Lagrangian model of :mod:`vehdyn.full_vehicle.body`). ``kwargs`` go to
    :func:`~vehdyn.full_vehicle.packing.pack_parameters`."""
    P = pack_parameters(vehicle, **kwargs)
    return mass_matrix(float(P["mass"]), float(P["sprung_mass"]), float(P["roll_arm"]),
                       float(P["sprung_cg_x"]), float(P["roll_inertia_axis"]),
                       float(P["pitch_inertia"]), float(P["yaw_inertia"]),
                       float(P["product_xz"]), 0.0)


# ---------------------------------------------------------------- subsystems -------------
def steering(P, delta: float) -> tuple[float, float, float]:
    """Road-wheel angles ``(left, right, rear)`` [rad] of the mean front angle ``delta``
    (clipped at the steering's limit; Ackermann split; rear steer ratio)."""
    d = min(max(delta, -float(P["max_steer"])), float(P["max_steer"]))
    d_l, d_r = ackermann_angles(d, float(P["ackermann"]), float(P["track"][0]),
                                float(P["wheelbase"]))
    return d_l, d_r, float(P["rear_steer_ratio"]) * d


def aerodynamics(P, t: float, st: State) -> dict:
    """Wind at the car, aerodynamic forces (vehicle axes) and moments (on the sprung mass)."""
    wx, wy = wind_velocity_cs(P["wind_speed"], P["wind_gust"], P["wind_cos"], P["wind_sin"], t,
                              st.x, P["wind_x0"], P["wind_x1"], P["wind_x_ramp"], P["wind_t0"],
                              P["wind_t1"], P["wind_t_ramp"], int(P["wind_shape"]))
    fx, fy, fz, n, beta, va = aerodynamic_loads(
        st.u, st.v, math.cos(st.psi), math.sin(st.psi), wx, wy, P["air_density"],
        P["frontal_area"], P["drag_coefficient"], P["lift_coefficient"], P["side_force_slope"],
        P["yaw_moment_slope"], P["aero_reference_length"], P["aero_reference_x"])
    mx, my = aerodynamic_body_moments(fx, fy, fz, P["pressure_centre_height"],
                                      P["roll_axis_height"], P["sprung_cg_height"],
                                      math.sin(st.phi), math.cos(st.phi))
    return {"fx": fx, "fy": fy, "fz": fz, "n": n, "mx": mx, "my": my, "beta": beta,
            "air_speed": va, "wind_speed": math.hypot(wx, wy)}


def driveline(P, st: State, inp: Inputs) -> tuple[float, float, float]:
    """Total drive and brake torques [N m] and the speed driver's integral rate [m/s]."""
    d_int = 0.0
    if P["speed_mode"] > 0.5:
        drag = 0.5 * P["air_density"] * P["frontal_area"] * P["drag_coefficient"]
        t_drive, t_brake, d_int = speed_driver_torques(
            inp.v_target, inp.a_target, st.u, st.speed_integral, P["mass"], P["speed_kp"],
            P["speed_ki"], drag, P["mean_rolling_resistance"], P["gravity_x"],
            P["gravity_z"], P["mean_rolling_radius"], inp.brake_torque)
    else:
        t_drive, t_brake = inp.drive_torque, inp.brake_torque
    split = float(P["drive_split_front"])
    omega_drive = 0.5 * split * (st.omega[0] + st.omega[1]) + 0.5 * (1 - split) * (
        st.omega[2] + st.omega[3])
    t_drive, t_brake, saturated = limit_torques(t_drive, t_brake, omega_drive,
                                                P["max_drive_torque"], P["max_power"],
                                                P["max_brake_torque"])
    if saturated and d_int * st.speed_integral > 0.0:
        d_int = 0.0
    return t_drive, t_brake, d_int


def wheel_kinematics(P, st: State, angles, road, friction) -> dict:
    """Per wheel: earth position, road height, tire deflection and load, wheel-frame
    velocity, slip velocity and the transient slips' rates, road adhesion, loaded radius."""
    out = {k: np.zeros(4) for k in ("zr", "fz", "pen", "vxw", "vyw", "vsx", "dkappa", "dtana",
                                    "mu", "rl")}
    cpsi, spsi = math.cos(st.psi), math.sin(st.psi)
    for i in range(4):
        xi, yi = float(P["wheel_x"][i]), float(P["wheel_y"][i])
        vxi, vyi = wheel_centre_velocity(st.u, st.v, st.r, xi, yi)
        xw = st.x + xi * cpsi - yi * spsi
        yw = st.y + xi * spsi + yi * cpsi
        zr, zrd = 0.0, 0.0
        if P["road_on"] > 0.5:
            zr, slope = road_height(road, int(P["road_row"][i]), P["road_x0"], P["road_dx"],
                                    int(P["road_n"]), xw)
            zrd = slope * (vxi * cpsi - vyi * spsi)
        pen = P["static_deflection"][i] - (st.zu[i] - zr)
        fz = tire_normal_load(P["tire_stiffness"][i], P["tire_damping"][i], pen,
                              zrd - st.zud[i])
        d = angles[min(i, 2)]
        vxw, vyw = wheel_frame_velocity(vxi, vyi, math.cos(d), math.sin(d))
        vsx = st.omega[i] * P["rolling_radius"][i] - vxw
        out["zr"][i], out["fz"][i], out["pen"][i] = zr, fz, pen
        out["vxw"][i], out["vyw"][i], out["vsx"][i] = vxw, vyw, vsx
        out["dkappa"][i] = transient_slip_rate(vsx, vxw, st.kappa[i],
                                               1.0 / P["relaxation_longitudinal"][i])
        out["dtana"][i] = transient_slip_rate(vyw, vxw, st.tan_alpha[i],
                                              1.0 / P["relaxation_lateral"][i])
        mu = out["mu"][i] = float(friction.mu(xw, yw))
        v_low = float(P["low_speed_blend"])
        if abs(vxw) < v_low and fz > 0.0:  # a slid tire's deflection released
            wl = low_speed_weight(vxw, v_low)
            rate = 1.0 / float(P["brake_hold_time"])
            out["dkappa"][i] += sliding_deflection_release(
                st.kappa[i], vsx, mu * fz * P["sliding_compliance_x"][i], wl, rate)
            out["dtana"][i] += sliding_deflection_release(
                st.tan_alpha[i], vyw, mu * fz * P["sliding_compliance_y"][i], wl, rate)
        out["rl"][i] = P["unloaded_radius"][i] - max(pen, 0.0)
    return out


def suspension(P, st: State, zroad) -> dict:
    """Suspension forces of both axles: the body's heave force, roll and pitch moments, the
    generalised forces on the four wheels (springs, dampers, anti-roll bars), the force of each
    corner's spring and damper at its wheel, and the wheels' camber (ISO-W inclination)."""
    sphi, cphi = math.sin(st.phi), math.cos(st.phi)
    sth, cth = math.sin(st.theta), math.cos(st.theta)
    heave = roll = pitch = 0.0
    q_wheel, f_corner, gamma = np.zeros(4), np.zeros(4), np.zeros(4)
    for ja in range(2):
        il, ir = 2 * ja, 2 * ja + 1
        xs, t = float(P["corner_x"][il]), float(P["track"][ja])
        road_roll = (zroad[il] - zroad[ir]) / t
        axle_roll = axle_roll_angle(st.zu[il], st.zu[ir], 1.0 / t)
        if P["beam"][ja] > 0.5:
            ys = float(P["spring_y"][il])
            f_l, f_r, q_l, q_r = beam_axle_spring_forces(
                P["spring_preload"][il], P["spring_preload"][ir], P["spring_rate"][il],
                P["damper_rate"][il], ys, t, body_point_height(st.z, xs, ys, sphi, sth),
                body_point_height(st.z, xs, -ys, sphi, sth),
                body_point_velocity(st.w, st.p, st.q, xs, ys, cphi, cth),
                body_point_velocity(st.w, st.p, st.q, xs, -ys, cphi, cth),
                st.zu[il], st.zu[ir], st.zud[il], st.zud[ir])
            heave += f_l + f_r
            roll += (f_l - f_r) * ys * cphi
            pitch -= (f_l + f_r) * xs * cth
            q_wheel[il], q_wheel[ir] = q_l, q_r
            f_corner[il], f_corner[ir] = -q_l, -q_r
            gamma[il] = wheel_camber_beam(axle_roll, 1.0, P["static_camber"][il], road_roll)
            gamma[ir] = wheel_camber_beam(axle_roll, -1.0, P["static_camber"][ir], road_roll)
        else:
            for i in (il, ir):
                yw = float(P["wheel_y"][i])
                travel = st.zu[i] - body_point_height(st.z, xs, yw, sphi, sth)
                rate = st.zud[i] - body_point_velocity(st.w, st.p, st.q, xs, yw, cphi, cth)
                f = independent_suspension_force(P["spring_preload"][i], P["spring_rate"][i],
                                                 P["damper_rate"][i], P["motion_ratio"][i],
                                                 travel, rate)
                heave += f
                roll += f * yw * cphi
                pitch -= f * xs * cth
                q_wheel[i], f_corner[i] = -f, f
                gamma[i] = wheel_camber_independent(st.phi, P["side"][i], P["static_camber"][i],
                                                    P["camber_gain"][i], travel, road_roll)
        m_arb = antiroll_bar_moment(P["antiroll_stiffness"][ja], st.phi, axle_roll)
        roll += m_arb
        q_wheel[il] -= m_arb / t
        q_wheel[ir] += m_arb / t
    return {"heave": heave, "roll": roll, "pitch": pitch, "q_wheel": q_wheel,
            "force": f_corner, "gamma": gamma}


def tire_forces(models, fz, tan_alpha, kappa, gamma, vx, mu) -> tuple:
    """Forces ``(fx, fy, mz)`` of the four tires in their wheel frames by each model's own
    ``forces()`` (the tire as mounted on its side), zero off the ground."""
    fx, fy, mz = np.zeros(4), np.zeros(4), np.zeros(4)
    for i, model in enumerate(models):
        if fz[i] > 0.0:
            f = model.forces(fz[i], math.atan(tan_alpha[i]), kappa[i], gamma[i], vx[i],
                             mu_scale=mu[i])
            fx[i], fy[i], mz[i] = float(f.fx), float(f.fy), float(f.mz)
    return fx, fy, mz


def wheel_spin(P, st: State, kin: dict, fx, t_drive: float, t_brake: float):
    """Low-speed damping of the tire forces and each wheel's spin acceleration; returns
    ``(fx, fy_extra, domega)`` with the damped longitudinal forces and the lateral additions."""
    fx = fx.copy()
    dfy = np.zeros(4)
    domega = np.zeros(4)
    v_low = float(P["low_speed_blend"])
    for i in range(4):
        if abs(kin["vxw"][i]) < v_low and kin["fz"][i] > 0.0:
            a, b = low_speed_slip_damping(kin["fz"][i], P["static_load"][i],
                                          P["low_speed_damping_x"][i],
                                          P["low_speed_damping_y"][i], kin["vsx"][i],
                                          kin["vyw"][i], low_speed_weight(kin["vxw"][i], v_low))
            fx[i] += a
            dfy[i] = b
        sign = smooth_sign(st.omega[i] * P["rolling_radius"][i], P["smoothing_speed"])
        domega[i] = wheel_spin_acceleration(P["drive_share"][i] * t_drive,
                                            P["brake_share"][i] * t_brake, fx[i], kin["fz"][i],
                                            kin["rl"][i], P["rolling_resistance"][i], sign,
                                            P["wheel_inertia"][i], 1.0 / P["wheel_inertia"][i],
                                            st.omega[i], P["brake_hold_time"])
    return fx, dfy, domega


def body_equations(P, st: State, fxv, fyv, mz, susp: dict, aero: dict) -> dict:
    """The body's accelerations ``du .. dr`` from its generalised forces (Lagrange)."""
    m, ms, h = float(P["mass"]), float(P["sprung_mass"]), float(P["roll_arm"])
    xr = float(P["sprung_cg_x"])
    gx, gy, gz = float(P["gravity_x"]), float(P["gravity_y"]), float(P["gravity_z"])
    sphi, cphi = math.sin(st.phi), math.cos(st.phi)
    heave, pitch = susp["heave"], susp["pitch"]
    for ja in range(2):  # link forces of independent corners push the body at the roll centre
        il = 2 * ja
        if P["beam"][ja] < 0.5:
            g = P["link_ratio"][il] * fyv[il] - P["link_ratio"][il + 1] * fyv[il + 1]
            heave -= g
            pitch += P["corner_x"][il] * g
    lift_f = P["lift_front_fraction"] * aero["fz"]
    heave += aero["fz"] + ms * gz
    pitch += -(P["corner_x"][0] * lift_f + P["corner_x"][2] * (aero["fz"] - lift_f)) + aero["my"]
    sum_n = float(np.sum(P["wheel_x"] * fyv - P["wheel_y"] * fxv + mz))
    q_u = float(np.sum(fxv)) + aero["fx"] + m * gx
    q_v = float(np.sum(fyv)) + aero["fy"] + m * gy
    q_r = sum_n + aero["n"]
    q_p = susp["roll"] + aero["mx"] - ms * h * (gy * cphi + gz * sphi)
    e = body_mass_matrix_entries(m, ms, h, xr, P["roll_inertia_axis"], P["pitch_inertia"],
                                 P["yaw_inertia"], P["product_xz"], sphi, cphi)
    c = body_velocity_terms(m, ms, h, xr, st.u, st.v, st.p, st.r, sphi, cphi)
    du, dv, dw, dp, _, dr = body_accelerations(*e, q_u - c[0], q_v - c[1], heave - c[2],
                                               q_p - c[3], 0.0, q_r - c[5])
    ax, ay = du - st.v * st.r, dv + st.u * st.r
    hs = float(P["sprung_cg_height"])
    pitch += -hs * float(np.sum(fxv)) + P["unsprung_mass_total"] * ax * (
        hs - P["unsprung_cg_height"])
    return {"du": du, "dv": dv, "dw": dw, "dp": dp, "dq": pitch / P["pitch_inertia"], "dr": dr,
            "ax": ax, "ay": ay}


def unsprung_equations(P, fz, fyv, q_wheel, ay: float) -> np.ndarray:
    """Vertical accelerations of the four unsprung masses [m/s^2]."""
    dzud = np.zeros(4)
    for ja in range(2):
        il, ir = 2 * ja, 2 * ja + 1
        g_l, g_r = link_vertical_forces(P["beam"][ja], fyv[il], fyv[ir], P["unsprung_mass"][il],
                                        P["unsprung_mass"][ir], P["link_ratio"][il],
                                        P["unsprung_ratio"][il], ay)
        for i, g in ((il, g_l), (ir, g_r)):
            mu = float(P["unsprung_mass"][i])
            dzud[i] = unsprung_acceleration(fz[i], q_wheel[i], g, mu, 1.0 / mu, P["gravity_z"])
    return dzud


def _mounted(model, side):
    mount = getattr(model, "mounted", None)
    return mount(side) if mount is not None else model


# ---------------------------------------------------------------- the model --------------
class ReferenceModel:
    """The readable full vehicle of one car in one environment.

    ``ReferenceModel(vehicle, wind=..., options=..., limits=..., speed_driver=..., grade=...,
    bank=..., friction=None, road=None)``: ``friction`` a :class:`vehdyn.road.FrictionMap`
    (None: uniform 1), ``road`` the packed wheel-track rows and their grid
    ``(rows, x0, dx)`` as the compiled model samples them (None: flat).
    """

    def __init__(self, vehicle, *, friction=None, road=None, **kwargs) -> None:
        self.vehicle = vehicle
        self.P = pack_parameters(vehicle, **kwargs)
        self.friction = friction or uniform_friction(1.0)
        self.road = np.zeros(2)
        if road is not None:
            rows, x0, dx = road
            rows = np.ascontiguousarray(rows, dtype=float)
            self.road = rows.reshape(-1)
            self.P["road_on"], self.P["road_x0"], self.P["road_dx"] = 1.0, x0, dx
            self.P["road_n"] = rows.shape[-1]
        front, rear = from_spec(vehicle.front.tire), from_spec(vehicle.rear.tire)
        # each wheel's tire as mounted on its side (a Magic Formula file for the other side is
        # mirrored: Fy, Mz with slip angle and camber; symmetric models as they are)
        self.tires = [_mounted(m, side) for m, side in
                      ((front, "left"), (front, "right"), (rear, "left"), (rear, "right"))]

    def derivatives(self, t: float, state: State, inputs: Inputs) -> tuple[State, dict]:
        """``(d state/dt, outputs)``: the time derivative of every state and the auxiliary
        quantities (accelerations, wheel loads and forces, cambers, aerodynamics)."""
        P, st = self.P[()], state  # the record as a numpy.void: fields by name
        angles = steering(P, inputs.delta)
        aero = aerodynamics(P, t, st)
        t_drive, t_brake, d_int = driveline(P, st, inputs)
        kin = wheel_kinematics(P, st, angles, self.road, self.friction)
        susp = suspension(P, st, kin["zr"])
        fx, fy, mz = tire_forces(self.tires, kin["fz"], st.tan_alpha, st.kappa, susp["gamma"],
                                 kin["vxw"], kin["mu"])
        fx, dfy, domega = wheel_spin(P, st, kin, fx, t_drive, t_brake)
        fy = fy + dfy
        d = np.array([angles[0], angles[1], angles[2], angles[2]])
        fxv = fx * np.cos(d) - fy * np.sin(d)
        fyv = fx * np.sin(d) + fy * np.cos(d)
        body = body_equations(P, st, fxv, fyv, mz, susp, aero)
        dzud = unsprung_equations(P, kin["fz"], fyv, susp["q_wheel"], body["ay"])
        ds = State(
            x=st.u * math.cos(st.psi) - st.v * math.sin(st.psi),
            y=st.u * math.sin(st.psi) + st.v * math.cos(st.psi),
            psi=st.r, z=st.w, phi=st.p, theta=st.q,
            u=body["du"], v=body["dv"], w=body["dw"], p=body["dp"], q=body["dq"], r=body["dr"],
            zu=st.zud.copy(), zud=dzud, omega=domega, kappa=kin["dkappa"],
            tan_alpha=kin["dtana"], speed_integral=d_int)
        outputs = {"ax": body["ax"], "ay": body["ay"], "fz": kin["fz"], "fx": fx, "fy": fy,
                   "mz": mz, "camber": susp["gamma"], "suspension_force": susp["force"],
                   "drive_torque": t_drive, "brake_torque": t_brake, **{
                       f"aero_{k}": v for k, v in aero.items()}}
        return ds, outputs
