"""Small compiled physics functions of the full vehicle (steering, crosswind, aero, wheels).

Each is a pure ``@njit`` function of scalars (or of a packed array), named as the literature
names it, so that the equations of motion in :mod:`vehdyn.full_vehicle.kernel` read like the
model's description and each piece can be tested alone.
"""

from __future__ import annotations

import math

from numba import njit

from .._polymath import fast_atan2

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


@njit(cache=True, error_model="numpy")
def transient_slip_rate(slip_velocity, vx, slip, sigma):
    """Rate of a transient (relaxation-length) slip: ``(V_s - |V_x| s) / sigma`` [1/s].

    First-order tire lag (Pacejka, *Tire and Vehicle Dynamics*, sec. 7.2, the single-contact-
    point transient model): ``sigma ds/dt + |V_x| s = V_s`` with ``V_s`` the slip velocity
    (``Omega R_e - V_x`` for the longitudinal slip, ``V_y`` for tan(alpha)). At speed the slip
    tends to ``V_s/|V_x|`` (the steady ISO-W slip) with time constant ``sigma/|V_x|``; at
    standstill it integrates the slip velocity (a tire deflection), so it stays finite.
    """
    return (slip_velocity - abs(vx) * slip) / sigma
