"""Small compiled physics functions of the full vehicle (steering, crosswind, aero, wheels).

Each is a pure ``@njit`` function of scalars (or of a packed array), named as the literature
names it, so that the equations of motion in :mod:`vehdyn.full_vehicle.kernel` read like the
model's description and each piece can be tested alone.
"""

from __future__ import annotations

import math

from numba import njit

from .._polymath import fast_atan2
from ._jit import fast_inline

__all__ = [
    "ackermann_angles",
    "gust_window",
    "wind_velocity",
    "wind_velocity_cs",
    "aerodynamic_loads",
    "low_speed_weight",
    "smooth_sign",
    "brake_friction_torque",
    "road_height",
    "transient_slip_rate",
    "wheel_centre_velocity",
    "wheel_frame_velocity",
    "speed_driver_torques",
    "limit_torques",
    "low_speed_slip_damping",
    "wheel_spin_acceleration",
]


@njit(cache=True, error_model="numpy")
def ackermann_angles(delta, ackermann, track, wheelbase):
    """Left and right road-wheel angles from the mean angle ``delta`` [rad].

    Full Ackermann geometry (Gillespie, *Fundamentals of Vehicle Dynamics*, sec. 6.1; slides,
    Low-Speed Turning) has ``tan(d_l) = L tan(d) / (L - t/2 tan(d))`` and
    ``tan(d_r) = L tan(d) / (L + t/2 tan(d))``: the inner wheel steers more. ``ackermann`` in
    [0, 1] blends parallel steer (0) and full Ackermann (1).
    """
    if ackermann == 0.0 or delta == 0.0:
        return delta, delta
    td = math.tan(delta)
    dl = math.atan(wheelbase * td / (wheelbase - 0.5 * track * td))
    dr = math.atan(wheelbase * td / (wheelbase + 0.5 * track * td))
    return delta + ackermann * (dl - delta), delta + ackermann * (dr - delta)


@njit(cache=True, error_model="numpy")
def gust_window(s, s0, s1, ramp, shape):
    """Window in [0, 1] over ``s0 <= s <= s1`` with ramps of length ``ramp`` inside each end.

    ``shape`` 0 gives the "1 - cosine" ramps of gust models (e.g. the discrete gust of
    EN 1991-1-4 / ISO 12021 crosswind test set-ups), 1 linear ramps. ``s`` is a distance along
    the road [m] or a time [s]; ``s0 > s1`` disables the window (weight 1 everywhere).
    """
    if s0 > s1:
        return 1.0
    if s < s0 or s > s1:
        return 0.0
    if ramp <= 0.0:
        return 1.0
    f = 1.0
    if s < s0 + ramp:
        f = (s - s0) / ramp
    d = (s1 - s) / ramp
    if d < f:
        f = d
    if f >= 1.0:
        return 1.0
    if shape == 0:
        return 0.5 * (1.0 - math.cos(math.pi * f))
    return f


@njit(cache=True, error_model="numpy")
def wind_velocity(base, gust, direction, t, x, x0, x1, xramp, t0, t1, tramp, shape):
    """Earth-fixed wind velocity ``(w_X, w_Y)`` [m/s] at time ``t`` and road position ``x``.

    The speed is ``base + gust * window_x(x) * window_t(t)`` and ``direction`` is the earth
    angle [rad] the air moves toward (-pi/2: a wind blowing from the left of a car driving
    along +X).
    """
    return wind_velocity_cs(base, gust, math.cos(direction), math.sin(direction), t, x, x0,
                            x1, xramp, t0, t1, tramp, shape)


@njit(cache=True, error_model="numpy")
def wind_velocity_cs(base, gust, cdir, sdir, t, x, x0, x1, xramp, t0, t1, tramp, shape):
    """:func:`wind_velocity` with the direction given by its cosine and sine."""
    if gust == 0.0:
        speed = base
    else:
        speed = base + gust * gust_window(x, x0, x1, xramp, shape) * gust_window(
            t, t0, t1, tramp, shape
        )
    return speed * cdir, speed * sdir


@njit(cache=True, error_model="numpy")
def aerodynamic_loads(u, v, cpsi, spsi, wx, wy, rho, area, cd, cl, cy, cn, lref, xref):
    """Aerodynamic drag, side force, lift and yaw moment on the car (vehicle axes, SI).

    The air velocity relative to the car is the car's velocity minus the wind's; the
    aerodynamic slip angle is ``beta_w = atan2(v_r, |u_r|)`` with ``(u_r, v_r)`` the car's
    velocity relative to the air in vehicle axes, and the dynamic pressure ``q = rho V_r^2/2``
    (Hucho, *Aerodynamics of Road Vehicles*, ch. 4; thesis, side-wind model). Forces:

    - drag ``F_x = -q A C_d cos(beta_w)`` (along -u_r),
    - side force ``F_y = -q A C_Y beta_w`` (pushes the car downwind),
    - lift ``F_z = q A C_l`` (up),
    - yaw moment about the CG ``N = -q A L C_N beta_w + x_ref F_y``: the yaw moment about the
      reference point ``x_ref`` ahead of the CG turns the nose downwind for ``C_N > 0``.

    ``cpsi``, ``spsi`` are the cosine and sine of the yaw angle. Returns
    ``(fx, fy, fz, n, beta_w, v_air)``.
    """
    ur = u - (wx * cpsi + wy * spsi)
    vr = v - (-wx * spsi + wy * cpsi)
    v2 = ur * ur + vr * vr
    va = math.sqrt(v2)
    if va < 1e-9:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    beta_w = fast_atan2(vr, abs(ur))
    q = 0.5 * rho * v2
    fx = -0.5 * rho * area * cd * va * ur
    fy = -q * area * cy * beta_w
    fz = q * area * cl
    n = -q * area * lref * cn * beta_w + xref * fy
    return fx, fy, fz, n, beta_w, va


@njit(cache=True, error_model="numpy")
def low_speed_weight(speed, v_low):
    """Blend weight of the low-speed tire damping: 1 at standstill, 0 above ``v_low`` [m/s].

    ``(1 + cos(pi |V| / v_low)) / 2`` as in Pacejka, *Tire and Vehicle Dynamics* (3rd ed.,
    sec. 8.6.2, the low-speed damping of the transient slip model).
    """
    s = abs(speed)
    if s >= v_low:
        return 0.0
    return 0.5 * (1.0 + math.cos(math.pi * s / v_low))


@fast_inline
def sliding_deflection_release(slip, slip_velocity, slip_limit, weight, rate):
    """Extra rate [1/s] of a transient slip that releases, at low speed, the part of the
    tire's deflection beyond the sliding limit once the contact moves back.

    The transient slip ``s`` stands for a deflection ``sigma s`` of the carcass; a locked
    wheel that slid to a stop keeps ``s = -1`` (a 0.1 m deflection at a 0.1 m relaxation
    length), which no tire holds: its deflection is limited by sliding to about ``mu F_z / C``
    (the slip ``slip_limit`` at which the linear force reaches friction). Left alone, that
    memory has to be unwound by 0.1 m of travel when the car rocks back, with no force
    against the motion: a braked car crept backwards on ice for 20 s. Where the slip velocity
    ``V_s`` unloads the deflection (``s V_s < 0``) and ``|s| > slip_limit``, the excess
    relaxes at ``rate`` [1/s]; scaled by the low-speed blend ``weight`` (0 above the blend
    speed: no change at speed, where the relaxation ``|V_x| / sigma`` is fast anyway).

    Reconstructed for vehdyn (a sliding limit of the single-contact-point transient model,
    cf. Pacejka, *Tire and Vehicle Dynamics*, sec. 7.2 and 8.6), not taken from the seeds.
    """
    if slip * slip_velocity >= 0.0 or weight <= 0.0:
        return 0.0
    excess = abs(slip) - slip_limit
    if excess <= 0.0:
        return 0.0
    return -weight * rate * math.copysign(excess, slip)


@njit(cache=True, error_model="numpy")
def smooth_sign(x, eps):
    """``x / sqrt(x^2 + eps^2)``: a sign function regularised over ``|x| < eps``.

    Used for the rolling-resistance torque so that a free wheel comes to rest smoothly (and
    the explicit integrators stay stable); odd, smooth, within 1 % of the sign beyond
    ``|x| > 7 eps``.
    """
    return x / math.sqrt(x * x + eps * eps)


@njit(cache=True, error_model="numpy")
def brake_friction_torque(t_brake, t_other, inertia, omega, hold_time):
    """Brake torque on a wheel [N m] (acting against ``omega``): Coulomb friction that holds.

    The brake supplies the torque that would bring the wheel to rest within ``hold_time``
    [s] given the other torques ``t_other`` on it (drive, rolling resistance, tire force),
    ``t_other + I omega / hold_time``, limited to the applied brake torque ``t_brake``. A
    spinning wheel so gets the full ``t_brake`` against its rotation; a wheel at rest stays
    at rest while the other torques are within ``t_brake`` (the brake holds the car on a
    slope or against drive torque; a braked wheel locks when the tire cannot spin it). The
    law is continuous in the state, so RK4 and the explicit schemes need no event handling;
    ``hold_time`` must exceed a few integration steps.
    """
    if t_brake <= 0.0:
        return 0.0
    need = t_other + inertia * omega / hold_time
    if need > t_brake:
        return t_brake
    if need < -t_brake:
        return -t_brake
    return need


@njit(cache=True, error_model="numpy")
def road_height(road, row, x0, dx, n, x):
    """Road height and slope at distance ``x`` from a uniform-grid profile row (linear interp).

    ``road`` holds the wheel-track rows of ``n`` heights each, flattened row-major (a 1-d
    array or a data pointer: the row ``row`` is ``road[row * n : (row + 1) * n]``), at
    ``x0 + k dx``; beyond the ends the end value holds (slope 0). Returns ``(z, dz/dx)``.
    """
    o = row * n
    s = (x - x0) / dx
    if s <= 0.0:
        return road[o], 0.0
    k = int(s)
    if k >= n - 1:
        return road[o + n - 1], 0.0
    f = s - k
    z0 = road[o + k]
    z1 = road[o + k + 1]
    return z0 + f * (z1 - z0), (z1 - z0) / dx


@fast_inline
def transient_slip_rate(slip_velocity, vx, slip, inv_sigma):
    """Rate of a transient (relaxation-length) slip: ``(V_s - |V_x| s) / sigma`` [1/s], with
    ``inv_sigma = 1 / sigma`` [1/m] the reciprocal of the relaxation length (precomputed: the
    step loop multiplies instead of dividing).

    First-order tire lag (Pacejka, *Tire and Vehicle Dynamics*, sec. 7.2, the single-contact-
    point transient model): ``sigma ds/dt + |V_x| s = V_s`` with ``V_s`` the slip velocity
    (``Omega R_e - V_x`` for the longitudinal slip, ``V_y`` for tan(alpha)). At speed the slip
    tends to ``V_s/|V_x|`` (the steady ISO-W slip) with time constant ``sigma/|V_x|``; at
    standstill it integrates the slip velocity (a tire deflection), so it stays finite.
    """
    return (slip_velocity - abs(vx) * slip) * inv_sigma


@fast_inline
def wheel_centre_velocity(u, v, r, x, y):
    """Horizontal velocity [m/s] of the wheel at ``(x, y)`` from the CG, vehicle axes:
    ``(u - r y, v + r x)`` (rigid chassis frame)."""
    return u - r * y, v + r * x


@fast_inline
def wheel_frame_velocity(vx, vy, cos_d, sin_d):
    """The contact patch's velocity ``(V_x, V_y)`` [m/s] in the wheel frame of a wheel steered
    by ``delta`` (given by its cosine and sine): the vehicle-frame velocity rotated by
    ``-delta`` (ISO-W: ``alpha = atan(V_y / |V_x|)``)."""
    return vx * cos_d + vy * sin_d, -vx * sin_d + vy * cos_d


@fast_inline
def speed_driver_torques(v_target, a_target, u, integral, mass, kp, ki, drag_factor,
                         rolling_resistance, gx, gz, radius, brake_scripted):
    """Drive and brake torques [N m] of the speed-holding driver and its integral's rate.

    A PI controller on the speed error ``e = v_target - u`` as an acceleration demand, with
    feed-forward of the target's acceleration and of the resistances (drag
    ``drag_factor u |u|`` with ``drag_factor = rho A C_d / 2``, rolling resistance
    ``f_r m g`` and grade ``-m g_x``): ``F = m (k_p e + k_i int(e) + a_target) + F_resist``,
    as torque ``F R``: drive when positive, brake otherwise (added to ``brake_scripted``).
    Returns ``(t_drive, t_brake, de/dt of the integral = e)``.
    """
    err = v_target - u
    resist = drag_factor * u * abs(u) + rolling_resistance * mass * (-gz) - mass * gx
    t_cmd = (mass * (kp * err + ki * integral + a_target) + resist) * radius
    if t_cmd >= 0.0:
        return t_cmd, brake_scripted, err
    return 0.0, brake_scripted - t_cmd, err


@fast_inline
def limit_torques(t_drive, t_brake, omega_drive, max_drive, max_power, max_brake):
    """Drive and brake torques within the driveline's limits: drive torque at most
    ``max_drive`` and ``max_power / omega`` (above 1 rad/s), brake torque at most
    ``max_brake``, neither negative. Returns ``(t_drive, t_brake, saturated)``."""
    saturated = False
    if t_drive > max_drive:
        t_drive = max_drive
        saturated = True
    if omega_drive > 1.0 and t_drive * omega_drive > max_power:
        t_drive = max_power / omega_drive
        saturated = True
    if t_brake > max_brake:
        t_brake = max_brake
        saturated = True
    if t_drive < 0.0:
        t_drive = 0.0
    if t_brake < 0.0:
        t_brake = 0.0
    return t_drive, t_brake, saturated


@fast_inline
def low_speed_slip_damping(fz, static_load, damping_x, damping_y, slip_velocity_x, vy,
                           weight):
    """Extra tire forces ``(dF_x, dF_y)`` [N] of the low-speed damping of the transient slips
    (Pacejka, *Tire and Vehicle Dynamics*, sec. 8.6.2): ``weight (F_z / F_z0) c (V_sx, -V_y)``
    with the blend ``weight`` of :func:`low_speed_weight`; it damps the wheel-spin and lateral
    tire-deflection modes that the relaxation-length model leaves undamped at standstill."""
    sc = weight * fz / static_load
    return sc * damping_x * slip_velocity_x, -sc * damping_y * vy


@fast_inline
def wheel_spin_acceleration(t_drive, t_brake, fx, fz, loaded_radius, rolling_resistance,
                            spin_sign, inertia, inv_inertia, omega, hold_time):
    """Spin acceleration [rad/s^2] of a wheel: ``I dOmega/dt = T_d - T_b - f_r F_z R sgn - F_x R``
    (``inv_inertia = 1 / I``, precomputed).

    Drive torque ``t_drive``, brake torque ``t_brake`` (Coulomb friction that holds, see
    :func:`brake_friction_torque`), rolling-resistance torque with the regularised sign
    ``spin_sign`` (:func:`smooth_sign` of the circumferential speed), and the tire's
    longitudinal force at the loaded radius.
    """
    t_other = t_drive - rolling_resistance * fz * loaded_radius * spin_sign - fx * loaded_radius
    t_fric = brake_friction_torque(t_brake, t_other, inertia, omega, hold_time)
    return (t_other - t_fric) * inv_inertia
