"""Compiled right-hand side of the 14-dof full vehicle.

:func:`rhs` assembles the model's equations (:mod:`vehdyn.full_vehicle.physics`,
:mod:`~vehdyn.full_vehicle.corner`, :mod:`~vehdyn.full_vehicle.body` and the tires'
:func:`vehdyn.tires.kernels.tire_forces4`) over the flat state (layout in
:mod:`vehdyn.full_vehicle.layout`), the parameter record ``P`` (named fields,
:mod:`vehdyn.full_vehicle.packing`) and the working record ``W`` of the step loop, without
allocation. The readable reference of the same assembly, over named states and in plain Python,
is :mod:`vehdyn.full_vehicle.reference`; a test holds the two equal at random states. The
fixed-step loops are in :mod:`vehdyn.full_vehicle.loop`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .._polymath import fast_atan, fast_sincos
from ..road.friction import friction_at
from ._intrinsics import data_pointer, smooth_sign4
from ._jit import FAST
from .body import (
    aerodynamic_body_moments,
    body_accelerations,
    body_mass_matrix_entries,
    body_velocity_terms,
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
from .layout import (
    A_AERO_MX,
    A_AERO_MY,
    A_AX,
    A_AY,
    A_AZ,
    A_BETA,
    A_BRAKE,
    A_DELTA_L,
    A_DELTA_R,
    A_DELTA_REAR,
    A_DRIVE,
    A_SPEED,
    A_SUSP_ROLL,
    A_WIND_BETA,
    A_WIND_FX,
    A_WIND_FY,
    A_WIND_FZ,
    A_WIND_N,
    A_WIND_SPEED,
    AC_ALPHA,
    AC_FSUSP,
    AC_FX,
    AC_FY,
    AC_FZ,
    AC_GAMMA,
    AC_GAP,
    AC_KAPPA,
    AC_MU,
    AC_MZ,
    AC_ZROAD,
    I_A_TARGET,
    I_BRAKE,
    I_COS_L,
    I_DELTA,
    I_DELTA_L,
    I_DELTA_R,
    I_DELTA_REAR,
    I_DRIVE,
    I_SIN_L,
    I_V_TARGET,
    N_AUX,
    N_INPUT,
    N_STATE,
    S_KAPPA,
    S_OMEGA,
    S_P,
    S_PHI,
    S_PI,
    S_PSI,
    S_Q,
    S_R,
    S_TANA,
    S_THETA,
    S_U,
    S_V,
    S_W,
    S_X,
    S_Y,
    S_Z,
    S_ZU,
    S_ZUD,
)
from .physics import (
    ackermann_angles,
    aerodynamic_loads,
    limit_torques,
    low_speed_slip_damping,
    low_speed_weight,
    road_height,
    sliding_deflection_release,
    speed_driver_torques,
    transient_slip_rate,
    wheel_centre_velocity,
    wheel_frame_velocity,
    wheel_spin_acceleration,
    wind_velocity_cs,
)
from .tire_set import FAMILY_GENERIC, FAMILY_MF, FAMILY_PLAIN, tire_set_forces

__all__ = ["rhs", "steer_inputs", "kinematic_outputs", "WORK_DTYPE", "derivative"]

# the fast-math flags of the hot code: see _jit.py

_N_MEAS_MAX = 64  # room for the controller's measurement vector
_N_OUT_MAX = 8

#: The working memory of one run of the step loop, as one record (no reference counting in
#: the compiled loop): the state, the four RK4 stage derivatives, the stage state, two
#: auxiliary vectors, the held inputs, the controller's measurements and outputs, and the
#: per-wheel tire inputs and outputs of one right-hand-side call.
WORK_DTYPE = np.dtype([
    ("s", np.float64, (N_STATE,)), ("ks", np.float64, (4, N_STATE)),
    ("tmp", np.float64, (N_STATE,)), ("aux", np.float64, (N_AUX,)),
    ("aux2", np.float64, (N_AUX,)), ("inp", np.float64, (N_INPUT,)),
    ("meas", np.float64, (_N_MEAS_MAX,)), ("cout", np.float64, (_N_OUT_MAX,)),
    ("fz", np.float64, (4,)), ("tana", np.float64, (4,)), ("kappa", np.float64, (4,)),
    ("gamma", np.float64, (4,)), ("vxw", np.float64, (4,)), ("mu", np.float64, (4,)),
    ("fx", np.float64, (4,)), ("fy", np.float64, (4,)), ("mz", np.float64, (4,)),
    ("fyv", np.float64, (4,)), ("vsx", np.float64, (4,)), ("vyw", np.float64, (4,)),
    ("rl", np.float64, (4,)), ("travel", np.float64, (4,)), ("fsusp", np.float64, (4,)),
    ("qwheel", np.float64, (4,)), ("zroad", np.float64, (4,)), ("cpsi", np.float64),
    ("spsi", np.float64),
], align=True)


@njit(cache=True, error_model="numpy", nogil=True, fastmath=FAST, inline="always")
def rhs(t, s, inp, P, road, fric, tfam, tcode, tpar, ds, aux, W, full):
    """Time derivative ``ds`` of the state ``s`` at time ``t``; fills ``aux``.

    ``inp`` the held inputs (road-wheel angles with their cosines and sines, scripted
    torques, speed target), ``P`` the parameter record, ``road`` the two wheel-track height
    rows flattened (row-major), ``fric`` the packed friction map, ``(tcode, tpar)`` the
    four-wheel tire set of :func:`vehdyn.tires.kernels.pack_wheel_set`, ``W`` the working
    record (its per-wheel fields carry values between the passes; ``W.cpsi``, ``W.spsi`` return
    the cosine and sine of the yaw angle). ``full=False`` writes only the auxiliary outputs
    that the safety checks and the controller need (loads, gaps, friction, accelerations).
    Returns the air speed [m/s].
    """
    X = s[S_X]
    Y = s[S_Y]
    z = s[S_Z]
    phi = s[S_PHI]
    th = s[S_THETA]
    u = s[S_U]
    v = s[S_V]
    w = s[S_W]
    pr = s[S_P]
    qr = s[S_Q]
    r = s[S_R]
    spsi, cpsi = fast_sincos(s[S_PSI])
    W.cpsi = cpsi
    W.spsi = spsi
    sphi, cphi = fast_sincos(phi)
    sth, cth = fast_sincos(th)
    m = P.mass
    ms = P.sprung_mass

    # -- aerodynamics and crosswind (forces in vehicle axes; moments on the sprung mass)
    wxe, wye = wind_velocity_cs(
        P.wind_speed, P.wind_gust, P.wind_cos, P.wind_sin, t, X, P.wind_x0, P.wind_x1,
        P.wind_x_ramp, P.wind_t0, P.wind_t1, P.wind_t_ramp, int(P.wind_shape))
    fxa, fya, fza, na, beta_w, va = aerodynamic_loads(
        u, v, cpsi, spsi, wxe, wye, P.air_density, P.frontal_area, P.drag_coefficient,
        P.lift_coefficient, P.side_force_slope, P.yaw_moment_slope, P.aero_reference_length,
        P.aero_reference_x)
    mxa, mya = aerodynamic_body_moments(fxa, fya, fza, P.pressure_centre_height,
                                        P.roll_axis_height, P.sprung_cg_height, sphi, cphi)
    fza_f = P.lift_front_fraction * fza

    # -- driveline: scripted torques or the speed-holding driver, within the limits
    dpi = 0.0
    if P.speed_mode > 0.5:
        drag = 0.5 * P.air_density * P.frontal_area * P.drag_coefficient
        t_drive, t_brake, dpi = speed_driver_torques(
            inp[I_V_TARGET], inp[I_A_TARGET], u, s[S_PI], m, P.speed_kp, P.speed_ki, drag,
            P.mean_rolling_resistance, P.gravity_x, P.gravity_z, P.mean_rolling_radius,
            inp[I_BRAKE])
    else:
        t_drive = inp[I_DRIVE]
        t_brake = inp[I_BRAKE]
    split = P.drive_split_front
    om_drive = 0.5 * split * (s[S_OMEGA] + s[S_OMEGA + 1]) + 0.5 * (1.0 - split) * (
        s[S_OMEGA + 2] + s[S_OMEGA + 3])
    t_drive, t_brake, saturated = limit_torques(t_drive, t_brake, om_drive, P.max_drive_torque,
                                                P.max_power, P.max_brake_torque)
    if saturated and dpi * s[S_PI] > 0.0:
        dpi = 0.0  # anti-windup: hold the integral while the actuator saturates

    # -- corners, first pass: road, tire load, wheel-frame velocities, transient slips
    road_on = P.road_on > 0.5
    for i in range(4):
        xi = P.wheel_x[i]
        yi = P.wheel_y[i]
        vxi, vyi = wheel_centre_velocity(u, v, r, xi, yi)
        xw = X + xi * cpsi - yi * spsi  # earth position of the wheel
        yw = Y + xi * spsi + yi * cpsi
        zr = 0.0
        zrd = 0.0
        if road_on:
            zr, slope = road_height(road, int(P.road_row[i]), P.road_x0, P.road_dx,
                                    int(P.road_n), xw)
            zrd = slope * (vxi * cpsi - vyi * spsi)
        zu = s[S_ZU + i]
        pen = P.static_deflection[i] - (zu - zr)  # tire compression [m]
        fz = tire_normal_load(P.tire_stiffness[i], P.tire_damping[i], pen,
                              zrd - s[S_ZUD + i])
        j = i if i < 2 else 2
        vxw, vyw = wheel_frame_velocity(vxi, vyi, inp[I_COS_L + 2 * j], inp[I_SIN_L + 2 * j])
        vsx = s[S_OMEGA + i] * P.rolling_radius[i] - vxw
        ds[S_KAPPA + i] = transient_slip_rate(vsx, vxw, s[S_KAPPA + i],
                                              P.inv_relaxation_longitudinal[i])
        ds[S_TANA + i] = transient_slip_rate(vyw, vxw, s[S_TANA + i],
                                             P.inv_relaxation_lateral[i])
        mu = friction_at(fric, xw, yw)
        if abs(vxw) < P.low_speed_blend and fz > 0.0:  # a slid tire's deflection released
            wl = low_speed_weight(vxw, P.low_speed_blend)
            ds[S_KAPPA + i] += sliding_deflection_release(
                s[S_KAPPA + i], vsx, mu * fz * P.sliding_compliance_x[i], wl,
                P.inv_brake_hold_time)
            ds[S_TANA + i] += sliding_deflection_release(
                s[S_TANA + i], vyw, mu * fz * P.sliding_compliance_y[i], wl,
                P.inv_brake_hold_time)
        W.fz[i] = fz
        W.tana[i] = s[S_TANA + i]
        W.kappa[i] = s[S_KAPPA + i]
        W.vxw[i] = vxw
        W.vyw[i] = vyw
        W.vsx[i] = vsx
        W.mu[i] = mu
        W.rl[i] = P.unloaded_radius[i] - (pen if pen > 0.0 else 0.0)  # loaded radius
        W.zroad[i] = zr
        aux[AC_FZ + i] = fz
        aux[AC_MU + i] = W.mu[i]
        aux[AC_GAP + i] = -pen if pen < 0.0 else 0.0

    # -- suspension: springs, dampers and anti-roll bars of each axle; wheel cambers
    f_heave = 0.0
    m_roll = 0.0
    m_pitch = 0.0
    for ja in range(2):
        il = 2 * ja
        ir = il + 1
        xs = P.corner_x[il]
        inv_t = P.inv_track[ja]
        road_roll = (W.zroad[il] - W.zroad[ir]) * inv_t
        axle_roll = axle_roll_angle(s[S_ZU + il], s[S_ZU + ir], inv_t)
        if P.beam[ja] > 0.5:
            ys = P.spring_y[il]
            zb_l = body_point_height(z, xs, ys, sphi, sth)
            zb_r = body_point_height(z, xs, -ys, sphi, sth)
            vb_l = body_point_velocity(w, pr, qr, xs, ys, cphi, cth)
            vb_r = body_point_velocity(w, pr, qr, xs, -ys, cphi, cth)
            f_l, f_r, q_l, q_r = beam_axle_spring_forces(
                P.spring_preload[il], P.spring_preload[ir], P.spring_rate[il],
                P.damper_rate[il], ys, P.track[ja], zb_l, zb_r, vb_l, vb_r, s[S_ZU + il],
                s[S_ZU + ir], s[S_ZUD + il], s[S_ZUD + ir])
            f_heave += f_l + f_r
            m_roll += (f_l - f_r) * ys * cphi
            m_pitch -= (f_l + f_r) * xs * cth
            W.qwheel[il] = q_l
            W.qwheel[ir] = q_r
            W.fsusp[il] = -q_l
            W.fsusp[ir] = -q_r
            W.gamma[il] = wheel_camber_beam(axle_roll, 1.0, P.static_camber[il], road_roll)
            W.gamma[ir] = wheel_camber_beam(axle_roll, -1.0, P.static_camber[ir], road_roll)
        else:
            for i in range(il, ir + 1):
                yw = P.wheel_y[i]
                travel = s[S_ZU + i] - body_point_height(z, xs, yw, sphi, sth)
                rate = s[S_ZUD + i] - body_point_velocity(w, pr, qr, xs, yw, cphi, cth)
                f = independent_suspension_force(P.spring_preload[i], P.spring_rate[i],
                                                 P.damper_rate[i], P.motion_ratio[i], travel,
                                                 rate)
                f_heave += f
                m_roll += f * yw * cphi
                m_pitch -= f * xs * cth
                W.qwheel[i] = -f
                W.fsusp[i] = f
                W.gamma[i] = wheel_camber_independent(phi, P.side[i], P.static_camber[i],
                                                      P.camber_gain[i], travel, road_roll)
        m_arb = antiroll_bar_moment(P.antiroll_stiffness[ja], phi, axle_roll)
        m_roll += m_arb
        W.qwheel[il] -= m_arb * inv_t
        W.qwheel[ir] += m_arb * inv_t

    # -- tires: the four wheels' forces in their wheel frames
    tire_set_forces(tfam, tcode, tpar, W.fz, W.tana, W.kappa, W.gamma, W.vxw, W.mu, W.fx, W.fy,
                    W.mz)

    # -- corners, second pass: low-speed damping, wheel spin, forces in vehicle axes
    ss0, ss1, ss2, ss3 = smooth_sign4(s[S_OMEGA] * P.rolling_radius[0],
                                      s[S_OMEGA + 1] * P.rolling_radius[1],
                                      s[S_OMEGA + 2] * P.rolling_radius[2],
                                      s[S_OMEGA + 3] * P.rolling_radius[3], P.smoothing_speed)
    sum_fx = 0.0
    sum_fy = 0.0
    sum_n = 0.0
    v_low = P.low_speed_blend
    for i in range(4):
        fz = W.fz[i]
        fx = W.fx[i]
        fy = W.fy[i]
        vxw = W.vxw[i]
        if abs(vxw) < v_low and fz > 0.0:
            dfx, dfy = low_speed_slip_damping(fz, P.static_load[i], P.low_speed_damping_x[i],
                                              P.low_speed_damping_y[i], W.vsx[i], W.vyw[i],
                                              low_speed_weight(vxw, v_low))
            fx += dfx
            fy += dfy
        ssg = ss0 if i == 0 else (ss1 if i == 1 else (ss2 if i == 2 else ss3))
        ds[S_OMEGA + i] = wheel_spin_acceleration(
            P.drive_share[i] * t_drive, P.brake_share[i] * t_brake, fx, fz, W.rl[i],
            P.rolling_resistance[i], ssg, P.wheel_inertia[i], P.inv_wheel_inertia[i],
            s[S_OMEGA + i], P.brake_hold_time)
        j = i if i < 2 else 2
        cd = inp[I_COS_L + 2 * j]
        sd = inp[I_SIN_L + 2 * j]
        fxv = fx * cd - fy * sd
        fyv = fx * sd + fy * cd
        sum_fx += fxv
        sum_fy += fyv
        sum_n += P.wheel_x[i] * fyv - P.wheel_y[i] * fxv + W.mz[i]
        W.fyv[i] = fyv
        if full:
            aux[AC_FX + i] = fx
            aux[AC_FY + i] = fy
            aux[AC_MZ + i] = W.mz[i]
            aux[AC_KAPPA + i] = s[S_KAPPA + i]
            aux[AC_ZROAD + i] = W.zroad[i]
            aux[AC_GAMMA + i] = W.gamma[i]
            aux[AC_FSUSP + i] = W.fsusp[i]

    # -- body: generalised forces, velocity terms, the coupled accelerations
    h = P.roll_arm
    xr = P.sprung_cg_x
    gx = P.gravity_x
    gy = P.gravity_y
    gz = P.gravity_z
    # lateral tire forces reach the body at the roll centres: the links' vertical components
    # (independent suspensions) push it down there; the wheels get the rest after the solve
    for ja in range(2):
        il = 2 * ja
        if P.beam[ja] < 0.5:
            g_l = P.link_ratio[il] * W.fyv[il]
            g_r = -P.link_ratio[il + 1] * W.fyv[il + 1]
            f_heave -= g_l + g_r
            m_pitch += P.corner_x[il] * (g_l + g_r)
    f_heave += fza + ms * gz
    m_pitch -= P.corner_x[0] * fza_f + P.corner_x[2] * (fza - fza_f) - mya
    q_u = sum_fx + fxa + m * gx
    q_v = sum_fy + fya + m * gy
    q_r = sum_n + na
    q_p = m_roll + mxa - ms * h * (gy * cphi + gz * sphi)
    e = body_mass_matrix_entries(m, ms, h, xr, P.roll_inertia_axis, P.pitch_inertia,
                                 P.yaw_inertia, P.product_xz, sphi, cphi)
    c_u, c_v, c_w, c_p, c_q, c_r = body_velocity_terms(m, ms, h, xr, u, v, pr, r, sphi, cphi)
    # the pitch equation (about the sprung CG) is not coupled: solved with the longitudinal
    # acceleration below
    du, dv, dw, dp, dq0, dr = body_accelerations(
        e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], e[9],
        q_u - c_u, q_v - c_v, f_heave - c_w, q_p - c_p, 0.0, q_r - c_r)
    ax = du - v * r
    ay = dv + u * r
    # longitudinal tire forces act on the body at ground level (no anti-dive / anti-squat);
    # the unsprung masses' inertia reaches it through the links
    hs = P.sprung_cg_height
    m_pitch += -hs * sum_fx + P.unsprung_mass_total * ax * (hs - P.unsprung_cg_height)
    dq = m_pitch * P.inv_pitch_inertia

    # -- unsprung masses: tire load, suspension, anti-roll bar, link forces, gravity
    for ja in range(2):
        il = 2 * ja
        ir = il + 1
        g_l, g_r = link_vertical_forces(P.beam[ja], W.fyv[il], W.fyv[ir], P.unsprung_mass[il],
                                        P.unsprung_mass[ir], P.link_ratio[il],
                                        P.unsprung_ratio[il], ay)
        ds[S_ZUD + il] = unsprung_acceleration(W.fz[il], W.qwheel[il], g_l, P.unsprung_mass[il],
                                               P.inv_unsprung_mass[il], gz)
        ds[S_ZUD + ir] = unsprung_acceleration(W.fz[ir], W.qwheel[ir], g_r, P.unsprung_mass[ir],
                                               P.inv_unsprung_mass[ir], gz)

    # -- kinematics
    ds[S_X] = u * cpsi - v * spsi
    ds[S_Y] = u * spsi + v * cpsi
    ds[S_PSI] = r
    ds[S_Z] = w
    ds[S_PHI] = pr
    ds[S_THETA] = qr
    ds[S_U] = du
    ds[S_V] = dv
    ds[S_W] = dw
    ds[S_P] = dp
    ds[S_Q] = dq
    ds[S_R] = dr
    for i in range(4):
        ds[S_ZU + i] = s[S_ZUD + i]
    ds[S_PI] = dpi

    # -- auxiliary outputs (the accelerations every call: the controller measures them)
    aux[A_AX] = ax
    aux[A_AY] = ay
    if full:
        aux[A_AZ] = dw
        aux[A_WIND_SPEED] = math.sqrt(wxe * wxe + wye * wye)
        aux[A_WIND_BETA] = beta_w
        aux[A_WIND_FY] = fya
        aux[A_WIND_N] = na
        aux[A_WIND_FX] = fxa
        aux[A_WIND_FZ] = fza
        aux[A_AERO_MX] = mxa
        aux[A_AERO_MY] = mya
        aux[A_DRIVE] = t_drive
        aux[A_BRAKE] = t_brake
        aux[A_SUSP_ROLL] = phi - 0.5 * (axle_roll_angle(s[S_ZU], s[S_ZU + 1], P.inv_track[0])
                                        + axle_roll_angle(s[S_ZU + 2], s[S_ZU + 3],
                                                          P.inv_track[1]))
        aux[A_DELTA_L] = inp[I_DELTA_L]
        aux[A_DELTA_R] = inp[I_DELTA_R]
        aux[A_DELTA_REAR] = inp[I_DELTA_REAR]
    return va


@njit(cache=True, error_model="numpy")
def steer_inputs(P, delta, inp):
    """Clip the mean front angle, split it left/right (Ackermann), add the rear steer, and
    store the angles with their cos/sin in ``inp`` (held over the integration step)."""
    dmax = P.max_steer
    if delta > dmax:
        delta = dmax
    elif delta < -dmax:
        delta = -dmax
    d_l, d_r = ackermann_angles(delta, P.ackermann, P.track[0], P.wheelbase)
    d_rear = P.rear_steer_ratio * delta
    inp[I_DELTA] = delta
    inp[I_DELTA_L] = d_l
    inp[I_DELTA_R] = d_r
    inp[I_DELTA_REAR] = d_rear
    sl, cl = fast_sincos(d_l)
    sr, cr = fast_sincos(d_r)
    sre, cre = fast_sincos(d_rear)
    inp[I_COS_L] = cl
    inp[I_SIN_L] = sl
    inp[I_COS_L + 2] = cr
    inp[I_SIN_L + 2] = sr
    inp[I_COS_L + 4] = cre
    inp[I_SIN_L + 4] = sre
    return delta


@njit(cache=True, error_model="numpy")
def kinematic_outputs(s, aux):
    """The outputs that follow from the state alone: speed, sideslip and the slip angles
    ``alpha = atan(tan_alpha)`` of the transient lateral slips (evaluated at output only)."""
    for i in range(4):
        aux[AC_ALPHA + i] = fast_atan(s[S_TANA + i])
    u = s[S_U]
    v = s[S_V]
    speed = math.sqrt(u * u + v * v)
    aux[A_SPEED] = speed
    aux[A_BETA] = math.atan2(v, u) if speed > 1e-3 else 0.0


@njit(cache=True, error_model="numpy", inline="always")
def _derivative(P, tfam, tcode, tpar_a, road_a, fric_a, s, inp3, t, W):
    tpar = data_pointer(tpar_a)
    road = data_pointer(road_a)
    fric = data_pointer(fric_a)
    ds = np.zeros(N_STATE)
    aux = np.zeros(N_AUX)
    steer_inputs(P, inp3[0], W.inp)
    W.inp[I_DRIVE] = inp3[1]
    W.inp[I_BRAKE] = inp3[2]
    W.inp[I_V_TARGET] = inp3[3]
    W.inp[I_A_TARGET] = inp3[4]
    rhs(t, s, W.inp, P, road, fric, tfam, tcode, tpar, ds, aux, W, True)
    kinematic_outputs(s, aux)
    return ds, aux


@njit(cache=True, error_model="numpy")
def _derivative_plain(P, tcode, tpar, road, fric, s, inp, t, W):
    return _derivative(P, FAMILY_PLAIN, tcode, tpar, road, fric, s, inp, t, W)


@njit(cache=True, error_model="numpy")
def _derivative_mf(P, tcode, tpar, road, fric, s, inp, t, W):
    return _derivative(P, FAMILY_MF, tcode, tpar, road, fric, s, inp, t, W)


@njit(cache=True, error_model="numpy")
def _derivative_generic(P, tcode, tpar, road, fric, s, inp, t, W):
    return _derivative(P, FAMILY_GENERIC, tcode, tpar, road, fric, s, inp, t, W)


def derivative(P, tires, road, fric, s, delta=0.0, drive=0.0, brake=0.0, v_target=0.0,
               a_target=0.0, t=0.0):
    """``(ds/dt, aux)`` of the compiled right-hand side at state ``s`` (for checks and
    linearisation): ``tires`` the tire set ``(family, code, params)``, mean front road-wheel
    angle ``delta`` [rad], scripted torques [N m], the speed driver's target and its
    acceleration."""
    tfam, tcode, tpar = tires
    W = np.zeros(1, WORK_DTYPE)
    inp = np.array([delta, drive, brake, v_target, a_target], dtype=np.float64)
    fn = {FAMILY_PLAIN: _derivative_plain, FAMILY_MF: _derivative_mf}.get(int(tfam),
                                                                         _derivative_generic)
    return fn(P.reshape(1)[0] if np.ndim(P) == 0 else P, tcode,
                       np.ascontiguousarray(tpar, dtype=np.float64),
                       np.ascontiguousarray(road, dtype=np.float64).reshape(-1),
                       np.ascontiguousarray(fric, dtype=np.float64),
                       np.ascontiguousarray(s, dtype=np.float64), inp, float(t), W[0])
