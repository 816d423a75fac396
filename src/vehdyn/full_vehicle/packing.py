"""Named parameters of the full vehicle: one record (numpy structured type) per run.

The compiled right-hand side reads ``P.mass``, ``P.spring_rate[i]``... from a record of the
structured type :data:`PARAM_DTYPE`, the reference model (:mod:`vehdyn.full_vehicle.reference`)
reads the same record by the same names, and :func:`pack_parameters` fills it from a
:class:`vehdyn.params.Vehicle` and its environment. The table :data:`PARAMETERS` declares each
field once (name, shape, unit, meaning); a batch of runs is an array of such records.

Corners are ordered front-left, front-right, rear-left, rear-right; per-corner fields hold four
values, per-axle fields two (front, rear). Geometry in vehicle axes (ISO 8855) from the total
CG of the car at rest.
"""

from __future__ import annotations

import math

import numpy as np

from ..conventions import GRAVITY
from ..errors import ParameterError
from ..params import Vehicle
from .layout import CORNERS

__all__ = ["PARAMETERS", "PARAM_DTYPE", "pack_parameters", "parameter_table"]

_C = (4,)  # per corner
_A = (2,)  # per axle

#: ``(name, shape, unit, meaning)`` of every parameter field of the full vehicle.
PARAMETERS: tuple[tuple[str, tuple, str, str], ...] = (
    # -- masses, inertias, geometry of the body
    ("mass", (), "kg", "total mass m"),
    ("sprung_mass", (), "kg", "sprung mass m_s"),
    ("yaw_inertia", (), "kg m^2", "total yaw inertia about the CG at rest"),
    ("roll_inertia_axis", (), "kg m^2", "sprung roll inertia about the roll axis I_x + m_s h'^2"),
    ("pitch_inertia", (), "kg m^2", "sprung pitch inertia about the sprung CG"),
    ("inv_pitch_inertia", (), "1/(kg m^2)", "its reciprocal"),
    ("product_xz", (), "kg m^2", "sprung roll-yaw product of inertia I_xz"),
    ("roll_arm", (), "m", "height h' of the sprung CG above the roll axis"),
    ("roll_axis_height", (), "m", "height of the roll axis under the sprung CG"),
    ("sprung_cg_height", (), "m", "sprung CG height above ground"),
    ("sprung_cg_x", (), "m", "x_r: sprung CG ahead of the total CG"),
    ("unsprung_cg_height", (), "m", "wheel-centre height"),
    ("unsprung_mass_total", (), "kg", "sum of the four corner unsprung masses"),
    ("wheelbase", (), "m", "L"),
    ("gravity_x", (), "m/s^2", "gravity along x in road axes (grade)"),
    ("gravity_y", (), "m/s^2", "gravity along y in road axes (bank)"),
    ("gravity_z", (), "m/s^2", "gravity along z in road axes (negative)"),
    # -- corners
    ("wheel_x", _C, "m", "wheel ahead of the total CG"),
    ("wheel_y", _C, "m", "wheel left of the centre line (+/- t/2)"),
    ("corner_x", _C, "m", "wheel ahead of the sprung CG"),
    ("side", _C, "-", "+1 left, -1 right"),
    ("spring_rate", _C, "N/m", "spring rate where the spring acts"),
    ("damper_rate", _C, "N s/m", "damper rate where the damper acts"),
    ("motion_ratio", _C, "-", "spring track over track s/t"),
    ("spring_y", _C, "m", "lateral position of the spring (+/- s/2)"),
    ("spring_preload", _C, "N", "static force of the spring"),
    ("tire_stiffness", _C, "N/m", "tire vertical stiffness"),
    ("tire_damping", _C, "N s/m", "tire vertical damping"),
    ("unsprung_mass", _C, "kg", "unsprung mass of the corner"),
    ("rolling_radius", _C, "m", "effective rolling radius R_e"),
    ("unloaded_radius", _C, "m", "unloaded radius R_0"),
    ("static_deflection", _C, "m", "static tire deflection"),
    ("static_load", _C, "N", "static wheel load"),
    ("wheel_inertia", _C, "kg m^2", "wheel spin inertia"),
    ("rolling_resistance", _C, "-", "rolling-resistance coefficient"),
    ("relaxation_lateral", _C, "m", "lateral relaxation length"),
    ("relaxation_longitudinal", _C, "m", "longitudinal relaxation length"),
    ("inv_relaxation_lateral", _C, "1/m", "its reciprocal"),
    ("inv_relaxation_longitudinal", _C, "1/m", "its reciprocal"),
    ("inv_wheel_inertia", _C, "1/(kg m^2)", "reciprocal of the wheel spin inertia"),
    ("inv_unsprung_mass", _C, "1/kg", "reciprocal of the corner's unsprung mass"),
    ("low_speed_damping_x", _C, "N s/m", "low-speed longitudinal slip damping"),
    ("sliding_compliance_x", _C, "1/N", "tire mu / C_kappa: the sliding slip per unit load"),
    ("sliding_compliance_y", _C, "1/N", "tire mu / C_alpha: the sliding slip per unit load"),
    ("low_speed_damping_y", _C, "N s/m", "low-speed lateral slip damping"),
    ("link_ratio", _C, "-", "2 h_rc / t: vertical link force per lateral force"),
    ("unsprung_ratio", _C, "-", "2 h_u / t: unsprung lateral inertia's load transfer factor"),
    ("camber_gain", _C, "rad/m", "camber change per jounce (independent)"),
    ("static_camber", _C, "rad", "static camber, top outward positive"),
    ("drive_share", _C, "-", "share of the total drive torque"),
    ("brake_share", _C, "-", "share of the total brake torque"),
    ("road_row", _C, "-", "road-profile track of the wheel (0 left, 1 right)"),
    # -- axles
    ("beam", _A, "-", "1 beam axle, 0 independent suspensions"),
    ("track", _A, "m", "track t"),
    ("inv_track", _A, "1/m", "its reciprocal"),
    ("roll_centre_height", _A, "m", "roll-centre height above ground"),
    ("antiroll_stiffness", _A, "N m/rad", "anti-roll bar roll stiffness"),
    # -- steering
    ("steering_ratio", (), "-", "steering-wheel to road-wheel ratio"),
    ("ackermann", (), "-", "0 parallel, 1 full Ackermann"),
    ("max_steer", (), "rad", "road-wheel angle limit"),
    ("rear_steer_ratio", (), "-", "rear road-wheel angle per front angle"),
    # -- driveline and the speed driver
    ("drive_split_front", (), "-", "fraction of the drive torque to the front axle"),
    ("max_drive_torque", (), "N m", "drive torque limit"),
    ("max_brake_torque", (), "N m", "brake torque limit"),
    ("max_power", (), "W", "drive power limit"),
    ("speed_mode", (), "-", "1 speed-holding PI driver, 0 scripted torques"),
    ("speed_kp", (), "1/s", "speed driver's proportional gain"),
    ("speed_ki", (), "1/s^2", "speed driver's integral gain"),
    ("mean_rolling_radius", (), "m", "mean of the four rolling radii"),
    ("mean_rolling_resistance", (), "-", "mean rolling-resistance coefficient"),
    # -- aerodynamics
    ("air_density", (), "kg/m^3", "rho"),
    ("frontal_area", (), "m^2", "A"),
    ("drag_coefficient", (), "-", "C_d"),
    ("lift_coefficient", (), "-", "C_l"),
    ("lift_front_fraction", (), "-", "share of the lift at the front axle"),
    ("side_force_slope", (), "1/rad", "C_Y per aerodynamic slip angle"),
    ("yaw_moment_slope", (), "1/rad", "C_N per aerodynamic slip angle"),
    ("aero_reference_length", (), "m", "reference length of C_N"),
    ("aero_reference_x", (), "m", "reference point of C_N ahead of the CG"),
    ("pressure_centre_height", (), "m", "height of the side force and drag above ground"),
    # -- wind
    ("wind_speed", (), "m/s", "wind speed outside the gust"),
    ("wind_gust", (), "m/s", "extra wind speed in the gust"),
    ("wind_cos", (), "-", "cos of the direction the air moves toward"),
    ("wind_sin", (), "-", "sin of that direction"),
    ("wind_x0", (), "m", "gust window along the road: start"),
    ("wind_x1", (), "m", "end"),
    ("wind_x_ramp", (), "m", "ramp length"),
    ("wind_t0", (), "s", "gust window in time: start"),
    ("wind_t1", (), "s", "end"),
    ("wind_t_ramp", (), "s", "ramp time"),
    ("wind_shape", (), "-", "0 cosine ramps, 1 linear ramps"),
    # -- numerical and low-speed options
    ("low_speed_blend", (), "m/s", "speed below which the low-speed slip damping fades in"),
    ("smoothing_speed", (), "m/s", "regularisation speed of the rolling-resistance sign"),
    ("brake_hold_time", (), "s", "time within which a brake stops its wheel"),
    ("inv_brake_hold_time", (), "1/s", "its reciprocal: the rate of the sliding release"),
    # -- road profile
    ("road_on", (), "-", "1 with a road profile"),
    ("road_x0", (), "m", "first sample of the profile rows"),
    ("road_dx", (), "m", "sample spacing"),
    ("road_n", (), "-", "samples per row"),
    ("road_x_lo", (), "m", "CG x below which a wheel leaves the sampled road (a stop)"),
    ("road_x_hi", (), "m", "CG x beyond which a wheel leaves the sampled road (a stop)"),
    # -- limits of validity
    ("max_roll", (), "rad", "rollover"),
    ("tan_max_sideslip", (), "-", "spin-out: tan of the sideslip limit (inf at 90 deg)"),
    ("max_sideslip", (), "rad", "spin-out: sideslip limit"),
    ("max_yaw_rate", (), "rad/s", "spin-out: yaw-rate limit"),
    ("max_lift_time", (), "s", "wheel lift: two wheels off longer than this"),
    ("max_lift_height", (), "m", "wheel lift: one tire higher than this"),
    ("sideslip_min_speed", (), "m/s", "below this speed the sideslip limit is not checked"),
    ("max_speed", (), "m/s", "divergence"),
)

PARAM_DTYPE = np.dtype([(n, np.float64, s) if s else (n, np.float64)
                        for n, s, _u, _d in PARAMETERS], align=True)


def parameter_table() -> list[dict]:
    """The parameter fields as rows ``{name, shape, unit, meaning}`` (for docs and reports)."""
    return [{"name": n, "shape": s, "unit": u, "meaning": d} for n, s, u, d in PARAMETERS]


def pack_parameters(vehicle: Vehicle, *, wind=None, options=None, limits=None,
                    speed_driver: bool = False, grade: float = 0.0,
                    bank: float = 0.0) -> np.ndarray:
    """The parameter record (shape ``()`` array of :data:`PARAM_DTYPE`) of one run.

    Geometry: the sprung CG from :meth:`Vehicle.sprung_cg`; the roll axis through the front and
    rear roll centres, its height under the sprung CG interpolated linearly; springs at the
    spring track, tires at the track. Static spring preloads make the car sit in equilibrium on
    a level road at zero heave, roll, pitch and unsprung displacement. ``wind``, ``options``,
    ``limits`` are the :class:`~vehdyn.full_vehicle.Wind`, :class:`ModelOptions` and
    :class:`Limits` of the scenario (None: defaults).
    """
    from .scenario import Limits, ModelOptions, Wind

    opt = options or ModelOptions()
    lim = limits or Limits()
    wd = wind or Wind()
    veh = vehicle
    g = GRAVITY
    P = np.zeros((), PARAM_DTYPE)
    m = veh.mass
    ms = veh.sprung_mass
    a_s, b_s, h_s = veh.sprung_cg()
    wb = veh.wheelbase
    h_rf = veh.front.roll_centre_height
    h_rr = veh.rear.roll_centre_height
    h_ra = h_rf + (h_rr - h_rf) * a_s / wb
    hp = h_s - h_ra
    if hp <= 0.0:
        raise ParameterError(
            "Vehicle.front/rear.roll_centre_height", (h_rf, h_rr),
            f"the roll axis must lie below the sprung CG ({h_s:.3f} m)",
        )
    h_u = veh.wheel_centre_height
    P["mass"] = m
    P["sprung_mass"] = ms
    P["yaw_inertia"] = veh.yaw_inertia
    P["roll_inertia_axis"] = veh.roll_inertia + ms * hp * hp
    P["pitch_inertia"] = veh.pitch_inertia
    P["inv_pitch_inertia"] = 1.0 / veh.pitch_inertia
    P["product_xz"] = veh.roll_pitch_product
    P["roll_arm"] = hp
    P["roll_axis_height"] = h_ra
    P["sprung_cg_height"] = h_s
    P["sprung_cg_x"] = veh.a - a_s
    P["unsprung_cg_height"] = h_u
    P["unsprung_mass_total"] = veh.front.unsprung_mass + veh.rear.unsprung_mass
    P["wheelbase"] = wb
    P["gravity_x"] = -g * math.sin(grade)
    P["gravity_y"] = -g * math.cos(grade) * math.sin(bank)
    P["gravity_z"] = -g * math.cos(grade) * math.cos(bank)
    zeta = opt.low_speed_damping_ratio
    dl = veh.driveline
    for i in range(4):
        front = i < 2
        ax = veh.front if front else veh.rear
        tire = ax.tire
        side = 1.0 if i % 2 == 0 else -1.0
        P["wheel_x"][i] = veh.a if front else -veh.b
        P["wheel_y"][i] = side * 0.5 * ax.track
        P["corner_x"][i] = a_s if front else -b_s
        P["side"][i] = side
        P["spring_rate"][i] = ax.spring_stiffness
        P["damper_rate"][i] = ax.damping
        P["motion_ratio"][i] = ax.motion_ratio
        P["spring_y"][i] = side * 0.5 * ax.effective_spring_track
        f_static = 0.5 * ms * g * (b_s if front else a_s) / wb  # sprung load of the corner
        # an independent spring carries its wheel's load over the motion ratio; a beam axle's
        # two springs carry the axle's sprung load (equal shares: the body sits level)
        P["spring_preload"][i] = f_static if ax.suspension == "beam" else (
            f_static / ax.motion_ratio)
        P["tire_stiffness"][i] = tire.vertical_stiffness
        P["tire_damping"][i] = tire.vertical_damping
        mu_c = ax.corner_unsprung_mass
        if mu_c <= 0.0:
            raise ParameterError(
                f"Vehicle.{'front' if front else 'rear'}.unsprung_mass", ax.unsprung_mass,
                "must be > 0 for the full vehicle (the wheels have vertical dofs)",
            )
        P["unsprung_mass"][i] = mu_c
        P["rolling_radius"][i] = tire.rolling_radius
        P["unloaded_radius"][i] = tire.unloaded_radius
        fz0 = f_static + mu_c * g
        P["static_load"][i] = fz0
        P["static_deflection"][i] = fz0 / tire.vertical_stiffness
        P["wheel_inertia"][i] = tire.wheel_inertia
        P["rolling_resistance"][i] = tire.rolling_resistance
        sig_a = tire.relaxation_length if tire.relaxation_length > 0 else (
            opt.lateral_relaxation_length)
        sig_k = opt.longitudinal_relaxation_length
        P["relaxation_lateral"][i] = sig_a
        P["relaxation_longitudinal"][i] = sig_k
        P["inv_relaxation_lateral"][i] = 1.0 / sig_a
        P["inv_relaxation_longitudinal"][i] = 1.0 / sig_k
        P["inv_wheel_inertia"][i] = 1.0 / tire.wheel_inertia
        P["inv_unsprung_mass"][i] = 1.0 / mu_c
        # low-speed damping: damping ratio zeta of the wheel-spin / tire-deflection modes
        re = tire.rolling_radius
        P["sliding_compliance_x"][i] = tire.mu / tire.longitudinal_stiffness
        P["sliding_compliance_y"][i] = tire.mu / tire.cornering_stiffness
        P["low_speed_damping_x"][i] = 2.0 * zeta * math.sqrt(
            tire.wheel_inertia * tire.longitudinal_stiffness / sig_k) / re
        P["low_speed_damping_y"][i] = 2.0 * zeta * math.sqrt(
            (fz0 / g) * tire.cornering_stiffness / sig_a)
        P["link_ratio"][i] = 2.0 * ax.roll_centre_height / ax.track
        P["unsprung_ratio"][i] = 2.0 * h_u / ax.track
        P["camber_gain"][i] = ax.camber_gain
        P["static_camber"][i] = ax.static_camber
        split_d = dl.drive_split_front if front else 1.0 - dl.drive_split_front
        split_b = dl.brake_split_front if front else 1.0 - dl.brake_split_front
        P["drive_share"][i] = 0.5 * split_d
        P["brake_share"][i] = 0.5 * split_b
        P["road_row"][i] = 0.0 if side > 0.0 else 1.0
    for j, ax in enumerate((veh.front, veh.rear)):
        P["beam"][j] = 1.0 if ax.suspension == "beam" else 0.0
        P["track"][j] = ax.track
        P["inv_track"][j] = 1.0 / ax.track
        P["roll_centre_height"][j] = ax.roll_centre_height
        P["antiroll_stiffness"][j] = ax.antiroll_stiffness
    st = veh.steering
    P["steering_ratio"] = st.ratio
    P["ackermann"] = st.ackermann
    P["max_steer"] = st.max_road_wheel_angle
    P["rear_steer_ratio"] = st.rear_steer_ratio
    P["drive_split_front"] = dl.drive_split_front
    P["max_drive_torque"] = dl.max_drive_torque
    P["max_brake_torque"] = dl.max_brake_torque
    P["max_power"] = dl.max_power
    P["speed_mode"] = 1.0 if speed_driver else 0.0
    P["speed_kp"] = opt.speed_kp
    P["speed_ki"] = opt.speed_ki
    P["mean_rolling_radius"] = float(np.mean(P["rolling_radius"]))
    P["mean_rolling_resistance"] = float(np.mean(P["rolling_resistance"]))
    ae = veh.aero
    P["air_density"] = ae.air_density
    P["frontal_area"] = ae.frontal_area
    P["drag_coefficient"] = ae.drag_coefficient
    P["lift_coefficient"] = ae.lift_coefficient
    P["lift_front_fraction"] = ae.lift_front_fraction
    P["side_force_slope"] = ae.side_force_coefficient
    P["yaw_moment_slope"] = ae.yaw_moment_coefficient
    P["aero_reference_length"] = ae.reference_length if ae.reference_length is not None else wb
    P["aero_reference_x"] = ae.reference_point_x
    P["pressure_centre_height"] = (ae.pressure_centre_height
                                   if ae.pressure_centre_height is not None else h_s)
    q = wd.pack()
    P["wind_speed"], P["wind_gust"] = q[0], q[1]
    P["wind_cos"], P["wind_sin"] = math.cos(q[2]), math.sin(q[2])
    P["wind_x0"], P["wind_x1"], P["wind_x_ramp"] = q[3], q[4], q[5]
    P["wind_t0"], P["wind_t1"], P["wind_t_ramp"] = q[6], q[7], q[8]
    P["wind_shape"] = q[9]
    P["low_speed_blend"] = opt.low_speed_blend
    P["smoothing_speed"] = opt.brake_smoothing_speed
    P["brake_hold_time"] = opt.brake_hold_time
    P["inv_brake_hold_time"] = 1.0 / opt.brake_hold_time
    P["road_on"], P["road_x0"], P["road_dx"], P["road_n"] = 0.0, 0.0, 1.0, 1.0
    P["road_x_lo"], P["road_x_hi"] = -math.inf, math.inf
    P["max_roll"] = lim.max_roll
    P["max_sideslip"] = lim.max_sideslip
    P["tan_max_sideslip"] = (math.tan(lim.max_sideslip) if lim.max_sideslip < 0.5 * math.pi
                             else math.inf)
    P["max_yaw_rate"] = lim.max_yaw_rate
    P["max_lift_time"] = lim.max_two_wheel_lift_time
    P["max_lift_height"] = lim.max_lift_height
    P["sideslip_min_speed"] = lim.sideslip_min_speed
    P["max_speed"] = lim.max_speed
    return P


def describe_corners(P: np.ndarray) -> dict:
    """The per-corner fields of a record as ``{field: {corner: value}}`` (for reports)."""
    return {n: dict(zip(CORNERS, np.asarray(P[n]).tolist(), strict=True))
            for n, s, _u, _d in PARAMETERS if s == _C}
