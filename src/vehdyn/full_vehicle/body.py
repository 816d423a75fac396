"""Body equations of the full vehicle: the coupled mass matrix and the accelerations.

The body's generalised velocities are ``(u, v, w, p, q, r)``: the longitudinal and lateral
velocity of the chassis frame at the total CG and its yaw rate (vehicle axes, ISO 8855), the
heave rate of the roll-axis point under the sprung CG, the sprung mass's roll rate about the
roll axis and its pitch rate about its own CG. With ``h`` the height of the sprung CG above
the roll axis and ``x_r`` its distance ahead of the total CG, the sprung CG moves with
``(u + r h sin(phi), v + r x_r - h cos(phi) p, w - h sin(phi) p)`` in the chassis frame; the
unsprung masses move horizontally with the chassis. The kinetic energy

``T = m_s |v_cg|^2 / 2 + (I_x p^2 + I_y q^2 + I_zs r^2 - 2 I_xz p r)/2 + T_unsprung``

(small-angle rotational energy of the sprung mass about its CG; ``T_unsprung`` of point
masses at the wheels) gives, by the Boltzmann-Hamel form of Lagrange's equations in the
rotating frame (``d/dt dT/du - r dT/dv = Q_u``, ``d/dt dT/dv + r dT/du = Q_v``,
``d/dt dT/dr + u dT/dv - v dT/du = Q_r``, ordinary ones for ``z, phi, theta``),
``M(phi) dnu/dt + c(nu, phi) = Q`` with the symmetric positive-definite mass matrix of
:func:`body_mass_matrix_entries` and the velocity terms of :func:`body_velocity_terms`. The
slides' 3 dof Vehicle Handling Model (lateral, yaw, roll) is its linearisation about straight
running. A test derives the mass matrix and the velocity terms again from Lagrange's equations
in earth-fixed coordinates with sympy.
"""

from __future__ import annotations

import numpy as np

from ._jit import fast_inline

__all__ = [
    "body_mass_matrix_entries",
    "body_velocity_terms",
    "body_accelerations",
    "mass_matrix",
    "aerodynamic_body_moments",
]


@fast_inline
def body_mass_matrix_entries(m, ms, h, xr, ixx_axis, iyy, iz, ixz, sphi, cphi):
    """The non-zero entries of the body mass matrix in the order ``(u, v, w, p, q, r)``.

    Returns ``(m_uu, m_ur, m_vv, m_vp, m_ww, m_wp, m_pp, m_pr, m_qq, m_rr)`` with
    ``m_uu = m_vv = m``, ``m_ur = m_s h sin(phi)``, ``m_vp = -m_s h cos(phi)``,
    ``m_ww = m_s``, ``m_wp = -m_s h sin(phi)``, ``m_pp = I_x + m_s h^2`` (``ixx_axis``, about the
    roll axis), ``m_pr = -(I_xz + m_s h x_r cos(phi))``, ``m_qq = I_y``,
    ``m_rr = I_z + m_s h^2 sin^2(phi)``; ``iz`` is the whole car's yaw inertia at rest.
    """
    msh = ms * h
    return (m, msh * sphi, m, -msh * cphi, ms, -msh * sphi, ixx_axis, -(ixz + msh * xr * cphi),
            iyy, iz + msh * h * sphi * sphi)


@fast_inline
def body_velocity_terms(m, ms, h, xr, u, v, p, r, sphi, cphi):
    """Velocity terms ``c(nu, phi)`` of ``M dnu/dt + c = Q``, order ``(u, v, w, p, q, r)`` [N, N m].

    ``c_u = r (2 m_s h cos(phi) p - m v)``, ``c_v = m u r + m_s h sin(phi) (p^2 + r^2)``,
    ``c_w = -m_s h cos(phi) p^2``, ``c_p = -m_s h r cos(phi) (u + h r sin(phi))``,
    ``c_q = 0``, ``c_r = m_s h sin(phi) (2 h cos(phi) p r + x_r p^2 - v r)``. The first two are the
    centripetal ``-m v r`` and ``m u r`` of the planar car; ``c_p`` is the sprung mass's
    centrifugal roll moment ``-m_s h u r``.
    """
    msh = ms * h
    c_u = r * (2.0 * msh * cphi * p - m * v)
    c_v = m * u * r + msh * sphi * (p * p + r * r)
    c_w = -msh * cphi * p * p
    c_p = -msh * r * cphi * (u + h * r * sphi)
    c_r = msh * sphi * (2.0 * h * cphi * p * r + xr * p * p - v * r)
    return c_u, c_v, c_w, c_p, 0.0, c_r


@fast_inline
def body_accelerations(m_uu, m_ur, m_vv, m_vp, m_ww, m_wp, m_pp, m_pr, m_qq, m_rr,
                       b_u, b_v, b_w, b_p, b_q, b_r):
    """Solve ``M dnu/dt = b`` (``b = Q - c``) for ``(du, dv, dw, dp, dq, dr)``.

    ``M`` has the sparsity of :func:`body_mass_matrix_entries`; ``u``, ``v``, ``w`` are
    eliminated into the roll and yaw rows, which leaves a 2x2 system in ``(dp, dr)``
    (exact Gaussian elimination, no pivoting needed: ``M`` is positive definite).
    """
    iu = 1.0 / m_uu
    iv = 1.0 / m_vv
    iw = 1.0 / m_ww
    a11 = m_pp - m_vp * m_vp * iv - m_wp * m_wp * iw
    a12 = m_pr
    a22 = m_rr - m_ur * m_ur * iu
    r1 = b_p - m_vp * b_v * iv - m_wp * b_w * iw
    r2 = b_r - m_ur * b_u * iu
    det = a11 * a22 - a12 * a12
    dp = (r1 * a22 - a12 * r2) / det
    dr = (a11 * r2 - a12 * r1) / det
    du = (b_u - m_ur * dr) * iu
    dv = (b_v - m_vp * dp) * iv
    dw = (b_w - m_wp * dp) * iw
    return du, dv, dw, dp, b_q / m_qq, dr


def mass_matrix(m, ms, h, xr, ixx_axis, iyy, iz, ixz, phi=0.0) -> np.ndarray:
    """The 6x6 body mass matrix in the order ``(u, v, w, p, q, r)`` at roll angle ``phi``."""
    e = body_mass_matrix_entries(m, ms, h, xr, ixx_axis, iyy, iz, ixz, np.sin(phi), np.cos(phi))
    m_uu, m_ur, m_vv, m_vp, m_ww, m_wp, m_pp, m_pr, m_qq, m_rr = e
    M = np.zeros((6, 6))
    M[0, 0], M[1, 1], M[2, 2], M[3, 3], M[4, 4], M[5, 5] = m_uu, m_vv, m_ww, m_pp, m_qq, m_rr
    M[0, 5] = M[5, 0] = m_ur
    M[1, 3] = M[3, 1] = m_vp
    M[2, 3] = M[3, 2] = m_wp
    M[3, 5] = M[5, 3] = m_pr
    return M


@fast_inline
def aerodynamic_body_moments(fx, fy, fz, h_cp, h_roll_axis, h_sprung, sphi, cphi):
    """Roll moment about the roll axis and pitch moment about the sprung CG [N m] of the
    aerodynamic forces (vehicle axes) acting at the centre of pressure ``h_cp`` above ground.

    The roll moment is the virtual work of the side force and the lift on the roll angle,
    ``-(h_cp - h_ra)(F_y cos(phi) + F_z sin(phi))``: a side force toward -y above the roll axis
    rolls the body to the right (positive roll). The drag's pitch moment about the sprung CG is
    ``(h_cp - h_s) F_x`` (drag is negative: above the CG it lifts the nose, negative pitch);
    the lift's pitch moment follows from its split between the axles (applied there).
    """
    arm = h_cp - h_roll_axis
    return -arm * (fy * cphi + fz * sphi), (h_cp - h_sprung) * fx
