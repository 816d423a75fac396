"""Corner physics of the full vehicle: suspension, anti-roll bars, links, camber, tire load.

Small pure compiled functions of scalars, each an equation of the model's description
(:mod:`vehdyn.full_vehicle`), called by the compiled right-hand side and by the readable
reference model alike. Signs: ISO 8855 (z up, roll positive with the right side down,
pitch positive nose down); a spring's compression and a wheel's jounce are positive when the
wheel moves up relative to the body; forces on the body are positive up.

Body points move with the heave ``z`` of the roll-axis point under the sprung CG, the roll
``phi`` about the roll axis and the pitch ``theta`` about the sprung CG:
``z_b(x, y) = z + y sin(phi) - x sin(theta)`` (x ahead of the sprung CG, y left).
"""

from __future__ import annotations

from ._jit import fast_inline

__all__ = [
    "body_point_height",
    "body_point_velocity",
    "independent_suspension_force",
    "beam_axle_spring_forces",
    "axle_roll_angle",
    "antiroll_bar_moment",
    "link_vertical_forces",
    "wheel_camber_independent",
    "wheel_camber_beam",
    "tire_normal_load",
    "unsprung_acceleration",
]


@fast_inline
def body_point_height(z, x, y, sphi, sth):
    """Vertical displacement [m] of the body point ``x`` ahead of the sprung CG and ``y`` left
    of the centre line: ``z + y sin(phi) - x sin(theta)`` (roll about the roll axis, pitch
    about the sprung CG, ISO signs)."""
    return z + y * sphi - x * sth


@fast_inline
def body_point_velocity(w, p, q, x, y, cphi, cth):
    """Vertical velocity [m/s] of that body point: ``w + y cos(phi) p - x cos(theta) q``."""
    return w + y * cphi * p - x * cth * q


@fast_inline
def independent_suspension_force(preload, k, c, motion_ratio, travel, travel_rate):
    """Vertical force [N] between body and wheel of an independent suspension.

    The spring and the damper sit at the spring track ``s``; through the linkage they move
    ``motion_ratio = s/t`` times the wheel's travel (compression) ``travel = z_u - z_b`` at the
    wheel, so by virtual work the force at the wheel is ``MR (F_0 + k MR travel + c MR
    travel_rate)``: a wheel rate ``k MR^2`` (Gillespie, *Fundamentals of Vehicle Dynamics*,
    ch. 7, "wheel rate"; slides, Roll Stiffness: ``K_phi = k s^2 / 2`` for the springs
    either way). Positive: pushes the body up and the wheel down. ``preload`` is the spring's
    static force.
    """
    return motion_ratio * (preload + motion_ratio * (k * travel + c * travel_rate))


@fast_inline
def beam_axle_spring_forces(preload_l, preload_r, k, c, spring_half, track, zb_l, zb_r,
                            vb_l, vb_r, zu_l, zu_r, vu_l, vu_r):
    """Forces of a beam axle's two springs and dampers and what reaches its wheels.

    The axle is rigid (heave and roll) with its ends at the wheels; the springs sit at
    ``y = +/- spring_half`` (half the spring track ``s/2``), where the axle's height is
    ``(z_ul + z_ur)/2 +/- (s/2)(z_ul - z_ur)/t``. ``zb_*``, ``vb_*`` are the body's heights and
    velocities above the springs, ``zu_*``, ``vu_*`` the wheels'. Returns
    ``(f_l, f_r, q_l, q_r)``: the left and right spring forces on the body [N] (up, acting at
    ``y = +/- s/2``) and the generalised forces on the left and right wheel coordinates
    [N] (down is negative), ``q = -(f_l w_own + f_r w_other)`` with the lever weights
    ``w_own = 1/2 + s/(2t)`` and ``w_other = 1/2 - s/(2t)`` (virtual work on the rigid axle).
    The springs' roll stiffness is the slides' ``k s^2 / 2`` (Roll Stiffness, beam axle), the
    heave rate ``k`` per side.
    """
    wo = 0.5 + spring_half / track
    wt = 0.5 - spring_half / track
    za_l = wo * zu_l + wt * zu_r  # axle height under the left spring
    za_r = wt * zu_l + wo * zu_r
    va_l = wo * vu_l + wt * vu_r
    va_r = wt * vu_l + wo * vu_r
    f_l = preload_l + k * (za_l - zb_l) + c * (va_l - vb_l)
    f_r = preload_r + k * (za_r - zb_r) + c * (va_r - vb_r)
    return f_l, f_r, -(f_l * wo + f_r * wt), -(f_l * wt + f_r * wo)


@fast_inline
def axle_roll_angle(zu_l, zu_r, inv_track):
    """Roll angle [rad] of an axle from its wheels' heights: ``(z_ul - z_ur) / t`` (ISO roll:
    right side down positive; ``inv_track = 1/t``)."""
    return (zu_l - zu_r) * inv_track


@fast_inline
def antiroll_bar_moment(stiffness, phi, axle_roll):
    """Roll moment [N m] of an anti-roll bar on the body: ``-K (phi - phi_axle)``.

    The bar resists the body's roll relative to the axle's (:func:`axle_roll_angle`). The
    wheels get the opposite couple: ``-M/t`` on the left wheel, ``+M/t`` on the right (upward
    positive).
    """
    return -stiffness * (phi - axle_roll)


@fast_inline
def link_vertical_forces(beam, fy_l, fy_r, mu_l, mu_r, link_ratio, unsprung_ratio, ay):
    """Vertical link forces [N] on the two wheels of an axle (up positive) from the lateral
    tire forces and the unsprung masses' lateral inertia (slides, Dynamic Wheel Loads:
    contributions of the roll centre and of the unsprung mass).

    Independent suspensions: each wheel's lateral link force ``F_y - m_u a_y`` acts along the
    line from the contact patch through the roll centre, whose vertical component
    ``(2 h_rc / t)(F_y - m_u a_y)`` (``link_ratio``) lifts the wheel and pushes the body down
    at the roll centre (jacking); the unsprung inertia adds ``(2 h_u / t) m_u a_y``
    (``unsprung_ratio``). A beam axle's lateral link is horizontal at the roll centre, so the
    axle's roll-moment balance puts the whole couple ``h_rc (sum F_y - m_u a_y) + h_u m_u a_y``
    on its wheels as equal and opposite forces and none on the body. ``ay`` [m/s^2] is the
    lateral acceleration. Returns ``(g_l, g_r)``; the body gets ``-(g_l + g_r)``.
    """
    if beam > 0.5:
        c = 0.5 * link_ratio * (fy_l + fy_r - (mu_l + mu_r) * ay) + 0.5 * unsprung_ratio * (
            mu_l + mu_r) * ay
        return c, -c
    g_l = link_ratio * (fy_l - mu_l * ay) + unsprung_ratio * mu_l * ay
    g_r = link_ratio * (fy_r - mu_r * ay) + unsprung_ratio * mu_r * ay
    return g_l, -g_r


@fast_inline
def wheel_camber_independent(phi, side, static_camber, camber_gain, jounce, road_roll):
    """Inclination angle [rad] of a wheel on an independent suspension, ISO-W sense (positive
    when the wheel's top leans to the right, -y, so that the camber thrust of a tire at
    positive inclination points right).

    The wheel leans with the body (``phi``, ISO roll: right side down) plus its camber
    relative to the body ``static_camber + camber_gain * jounce`` (top outward positive:
    outward is ``-side``), minus the road's cross slope ``road_roll`` under the axle. A swing
    axle pivoted at the centre (gain ``-2/t``) keeps the wheel upright in roll; a trailing arm
    (gain 0) leans fully with the body (Gillespie, ch. 8, "camber change"; reconstructed, not
    validated against the slides, whose suspension figures were lost).
    """
    return phi - side * (static_camber + camber_gain * jounce) - road_roll


@fast_inline
def wheel_camber_beam(axle_roll, side, static_camber, road_roll):
    """Inclination angle [rad] of a wheel on a beam axle, ISO-W sense: the axle's roll
    ``(z_ul - z_ur)/t`` (its wheels stay square to it) plus the static camber (top outward
    positive), relative to the road's cross slope."""
    return axle_roll - side * static_camber - road_roll


@fast_inline
def unsprung_acceleration(tire_load, suspension_force, link_force, mass, inv_mass, gz):
    """Vertical acceleration [m/s^2] of an unsprung mass: tire load, the suspension's
    generalised force on it (springs, dampers, anti-roll bar; down negative), the link force
    (up positive) and gravity ``m g_z`` (``inv_mass = 1/m``)."""
    return (tire_load + suspension_force + link_force + mass * gz) * inv_mass


@fast_inline
def tire_normal_load(stiffness, damping, deflection, deflection_rate):
    """Tire load [N] from its vertical spring and damper, which cannot pull:
    ``max(0, k_t d + c_t dd/dt)`` for ``d > 0``, 0 when the tire is off the ground."""
    if deflection <= 0.0:
        return 0.0
    fz = stiffness * deflection + damping * deflection_rate
    return fz if fz > 0.0 else 0.0
