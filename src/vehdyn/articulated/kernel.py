"""Compiled right-hand side and RK4 loop of the nonlinear single-track train.

Kane's equations of a chain of n rigid units in the road plane, written in the axes of the first
unit (no small-angle assumption). Generalised speeds ``w = [u, v, r_1 .. r_n]`` (the first unit's
CG velocity in its own axes and every unit's yaw rate); the relative headings
``beta_i = theta_i - theta_1 = -(Gamma_1 + ... + Gamma_{i-1})`` follow from the articulation
angles ``Gamma_k = theta_k - theta_{k+1}``. With the chain lengths ``G`` of
:meth:`~vehdyn.articulated.Combination.unit_geometry` the CG velocity of unit i in frame 1 is
``V_i = [u, v] + sum_k G[i, k] r_k y_k`` (``x_k = (cos beta_k, sin beta_k)``,
``y_k = (-sin beta_k, cos beta_k)``), its acceleration ``a_i = J_i w' + c_i`` with
``c_i = (-v r_1, u r_1) - sum_k G[i, k] r_k^2 x_k``, and::

    M(beta) w' = sum_axles J_P^T F_P - sum_i m_i J_i^T c_i
    M = sum_i m_i J_i^T J_i + diag(0, 0, J_1 .. J_n)

which needs only ``S_k = sum_i m_i G[i, k]`` and ``P_kl = sum_i m_i G[i, k] G[i, l]``. Each axle:
velocity in its wheel frame (steer ``s delta``), slip angle ``alpha = atan2(v_y, |v_x|)``
(ISO-W), forces from :func:`vehdyn.tires.kernels.tire_forces_kernel` at the axle's load per tire
times the tires, a prescribed longitudinal slip (braking; ``-1`` a locked wheel) and, on driven
axles, the drive force. Aligning moments are left out (as in the slides' models).

Vertical loads: the static loads, then after every step the quasi-static pitch balance of
:func:`vehdyn.articulated.loads.pitch_loads` with the longitudinal accelerations of the units and
the longitudinal hitch forces of that step (used over the next step: a lag of one step).

Two compiled loops assemble the same right-hand side (:func:`_rhs`, one call site for the four
RK4 stages; every array it reads or writes a view of the call's arguments without a reference
count), chosen by the tire family of the axles (:func:`tire_family`):

- ``FAMILY_PLAIN``: every axle on a small model (linear, Dugoff, brush; registry flag
  ``inline4``), the model's kernel inlined and entered with ``tan(alpha) = v_y/|v_x|`` where it
  has that entry (the slip angle itself only for the recorded outputs), fast-math
  :data:`FAST` (no reassociation: the same bits on every run);
- ``FAMILY_GENERIC``: any registered model through
  :func:`vehdyn.tires.kernels.tire_forces_kernel` (exact kernels, strict IEEE arithmetic). It is
  the reference of the plain loop: ``tests/test_articulated_kernel.py`` holds the two equal to
  round-off on every shipped combination.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.core.errors import TypingError
from numba.extending import overload

from .._jitcache import invalidate_stale as _invalidate_stale
from .._polymath import fast_atan2, fast_sincos
from ..tires.kernels import _INLINE4, _resolve, _zero_or_nan, tire_forces_kernel
from ..tires.simd import contiguous_view
from .loads import pitch_loads

__all__ = ["run_train", "pack_parameters", "tire_family", "axle_forces", "slip_angle",
           "tan_slip_angle", "work_size", "OK", "STOPPED", "ARTICULATION", "NOT_FINITE",
           "N_AUX_AXLE", "FAMILY_GENERIC", "FAMILY_PLAIN", "FAST"]

# the loop embeds the tire kernels, the polynomial functions and the load balance
_invalidate_stale("articulated", ["tires/*.py", "_polymath.py", "articulated/kernel.py",
                                  "articulated/loads.py"], ["articulated/kernel.py"])

OK, STOPPED, ARTICULATION, NOT_FINITE = 0, 1, 2, 3

#: Tire family of the compiled loop: any registered models, through the registry's dispatch
#: (exact kernels, strict IEEE arithmetic; the reference of the fast loop).
FAMILY_GENERIC = 0
#: Small models (registry flag ``inline4``: linear, Dugoff, brush) on every axle, inlined.
FAMILY_PLAIN = 1
_PLAIN_CODES = frozenset(e.code for e in _INLINE4)
#: fast-math flags of the plain loop, as the full vehicle's: reciprocals and no signed zeros;
#: no reassociation and no FMA contraction (either makes the bits depend on where the loop is
#: compiled: in this process or loaded from numba's cache) and no "nnan"/"ninf" (a NaN or an
#: infinity stays detectable).
FAST = {"arcp", "nsz"}
_NAN = math.nan
#: Recorded quantities per axle: slip angle, Fx, Fy (wheel frame), vertical load.
N_AUX_AXLE = 4

# scalar parameters (head of the packed parameter vector)
_MTOT, _GRAV, _MU, _KP, _KI, _UMIN, _GMAX, _XF, _N, _NA = range(10)
_HEAD = 10
# unit columns (rows of ``ucol`` and of the per-unit block of ``par``)
_UM, _UJ, _UC, _UE, _UH, _UHF, _UHR, _UXR, _UNR = range(9)
_NUCOL = 9
# per-axle table columns
_AU, _AX, _AS, _ANT, _ACODE, _ADRIVE, _AGROUP = range(7)
_NACOL = 7


def pack_parameters(scalars, up, G, S, P, Pm):
    """The flat parameter vector of the kernel: the scalars, then per unit ``up`` (n x 9) and
    ``G``, ``S``, ``P``, ``Pm`` (row-major). Packed so that the right-hand side takes few arrays
    (every array argument of a compiled call costs reference-count updates)."""
    n = up.shape[0]
    head = np.zeros(_HEAD)
    head[:8] = scalars
    head[_N] = n
    return np.concatenate([head, up.ravel(), G.ravel(), S.ravel(), P.ravel(), Pm.ravel()])


@njit(error_model="numpy", inline="always")
def _solve_flat(wk, om, oq, n):
    """Solve ``M x = q`` in place for the SPD matrix ``M`` stored row-major at ``wk[om:]`` and
    ``q`` at ``wk[oq:]`` (no pivoting); q <- x."""
    for k in range(n):
        piv = wk[om + k * n + k]
        for i in range(k + 1, n):
            f = wk[om + i * n + k] / piv
            for j in range(k + 1, n):
                wk[om + i * n + j] -= f * wk[om + k * n + j]
            wk[oq + i] -= f * wk[oq + k]
    for i in range(n - 1, -1, -1):
        s = wk[oq + i]
        for j in range(i + 1, n):
            s -= wk[om + i * n + j] * wk[oq + j]
        wk[oq + i] = s / wk[om + i * n + i]


# -- the axle's slip angle and tire forces ----------------------------------------------------
@njit(error_model="numpy", inline="always")
def slip_angle(vyw, vxw):
    """The axle's slip angle ``alpha = atan2(v_y, |v_x|)`` [rad] (ISO-W) from its velocity in
    the wheel frame."""
    return fast_atan2(vyw, abs(vxw))


@njit(error_model="numpy", inline="always")
def tan_slip_angle(vyw, vxw):
    """``tan(alpha) = v_y / |v_x|`` of :func:`slip_angle` (the entry of the models that use
    only ``tan(alpha)``): ``+-inf`` at ``v_x = 0`` (the kernels clamp it to ``tan(pi/2)``, the
    value of ``tan(slip_angle)``), 0 for a wheel at rest."""
    b = abs(vxw)
    if b > 0.0:
        return vyw / b
    if vyw == 0.0:
        return 0.0
    return math.copysign(math.inf, vyw)


@njit(cache=True, error_model="numpy", forceinline=True)
def _tire(code, p, fz, alpha, kappa, vx, mu):
    """:func:`vehdyn.tires.kernels.tire_forces_kernel` with the model code as a constant in
    each branch, so that the compiler resolves the kernel's dispatch (the call with a run-time
    code is several times slower); unknown codes go through the run-time dispatch."""
    if code == 0:
        return tire_forces_kernel(0, p, fz, alpha, kappa, 0.0, vx, mu)
    if code == 1:
        return tire_forces_kernel(1, p, fz, alpha, kappa, 0.0, vx, mu)
    if code == 2:
        return tire_forces_kernel(2, p, fz, alpha, kappa, 0.0, vx, mu)
    if code == 3:
        return tire_forces_kernel(3, p, fz, alpha, kappa, 0.0, vx, mu)
    if code == 4:
        return tire_forces_kernel(4, p, fz, alpha, kappa, 0.0, vx, mu)
    if code == 5:
        return tire_forces_kernel(5, p, fz, alpha, kappa, 0.0, vx, mu)
    return tire_forces_kernel(code, p, fz, alpha, kappa, 0.0, vx, mu)


@njit(error_model="numpy", inline="always")
def _generic_axle(code, p, fz, vxw, vyw, kappa, mu, want_alpha):
    alpha = slip_angle(vyw, vxw)
    fx, fy, _ = _tire(code, p, fz, alpha, kappa, vxw, mu)
    return alpha, fx, fy


def _plain_link(code, kern, tan_entry, rest):
    if tan_entry:
        @njit(inline="always")
        def _link(c, p, fz, vxw, vyw, kappa, mu, want_alpha):
            if c == code:
                alpha = slip_angle(vyw, vxw) if want_alpha else 0.0
                if not fz > 0.0:
                    fx, fy, _ = _zero_or_nan(fz)
                else:
                    fx, fy, _ = kern(p, fz, tan_slip_angle(vyw, vxw), kappa, 0.0, vxw, mu)
                return alpha, fx, fy
            return rest(c, p, fz, vxw, vyw, kappa, mu, want_alpha)
        return _link

    @njit(inline="always")
    def _link_alpha(c, p, fz, vxw, vyw, kappa, mu, want_alpha):
        if c == code:
            alpha = slip_angle(vyw, vxw)
            if not fz > 0.0:
                fx, fy, _ = _zero_or_nan(fz)
            else:
                fx, fy, _ = kern(p, fz, alpha, kappa, 0.0, vxw, mu)
            return alpha, fx, fy
        return rest(c, p, fz, vxw, vyw, kappa, mu, want_alpha)
    return _link_alpha


def _plain_chain(entries):
    """The small models (registry flag ``inline4``) chosen by the axle's run-time code, each
    kernel inlined (a chain of closures); NaN forces for a code outside the family (never
    packed so: :func:`tire_family`)."""
    if not entries:
        @njit(inline="always")
        def _none(c, p, fz, vxw, vyw, kappa, mu, want_alpha):
            return _NAN, _NAN, _NAN
        return _none
    e, rest = entries[0], _plain_chain(entries[1:])
    tan = _resolve(e, "kernel_tan")
    if tan is not None:
        return _plain_link(e.code, tan, True, rest)
    return _plain_link(e.code, _resolve(e, "kernel"), False, rest)


_PLAIN_AXLE = _plain_chain(_INLINE4)


def tire_family(codes) -> int:
    """The compiled loop for the axles' tire-model codes: :data:`FAMILY_PLAIN` when every axle
    carries a small model (registry flag ``inline4``: linear, Dugoff, brush), else
    :data:`FAMILY_GENERIC`."""
    return FAMILY_PLAIN if all(int(c) in _PLAIN_CODES for c in codes) else FAMILY_GENERIC


def axle_forces(family, code, p, fz, vxw, vyw, kappa, mu, want_alpha):
    """``(alpha, fx, fy)`` of an axle's tire: the slip angle (:func:`slip_angle`; in the plain
    family only where ``want_alpha``, else 0) and the wheel-frame forces of model ``code`` with
    params ``p`` at load ``fz``, longitudinal slip ``kappa``, forward speed ``vxw`` and road
    friction factor ``mu``. Compiled code is chosen by the literal ``family``."""
    return _generic_axle(code, p, fz, vxw, vyw, kappa, mu, want_alpha)


@overload(axle_forces, inline="always")
def _axle_forces_overload(family, code, p, fz, vxw, vyw, kappa, mu, want_alpha):
    if not isinstance(family, types.IntegerLiteral):
        raise TypingError("axle_forces: the tire family must be a compile-time literal")
    if family.literal_value == FAMILY_PLAIN:
        def impl(family, code, p, fz, vxw, vyw, kappa, mu, want_alpha):
            return _PLAIN_AXLE(code, p, fz, vxw, vyw, kappa, mu, want_alpha)
        return impl

    def impl(family, code, p, fz, vxw, vyw, kappa, mu, want_alpha):
        return _generic_axle(code, p, fz, vxw, vyw, kappa, mu, want_alpha)
    return impl


# -- right-hand side -------------------------------------------------------------------------
@njit(error_model="numpy", inline="always")
def _rhs(fam, n, y, delta, kap, kcol, ncol, fd_ol, uref, loads, fzt, par, axt, tp, tpw, na,
         wk, dy, rec, aux, acc):
    """Derivatives ``dy`` of the state ``y`` (every array a flat view: ``axt`` row-major with
    :data:`_NACOL` columns, ``kap`` the slips row-major with ``ncol`` columns, ``tp`` the tire
    params with ``tpw`` per axle, ``loads`` the axle loads and ``fzt`` the load per tire of
    this step); with ``rec`` the recorded quantities in ``aux`` and the CG accelerations in
    ``acc``. ``n`` the number of units (a compile-time constant in the plain loop)."""
    oU = _HEAD
    oG = oU + _NUCOL * n
    oS = oG + n * n
    oP = oS + n
    oPm = oP + n * n
    # work layout: cb, sb, F1x, F1y, Nz, q, M
    ocb = 0
    osb = n
    ofx = 2 * n
    ofy = 3 * n
    onz = 4 * n
    oq = 5 * n
    om = 6 * n
    u = y[0]
    v = y[1]
    r0 = y[2]
    wk[ocb] = 1.0
    wk[osb] = 0.0
    beta = 0.0
    for i in range(1, n):
        beta -= y[1 + n + i]
        s_, c_ = fast_sincos(beta)
        wk[osb + i] = s_
        wk[ocb + i] = c_
    for i in range(n):
        wk[ofx + i] = 0.0
        wk[ofy + i] = 0.0
        wk[onz + i] = 0.0
    mt = par[_MTOT]
    # drive force: open loop plus the PI speed hold
    fd = fd_ol
    e = 0.0
    if uref == uref:
        e = uref - u
        fd += mt * (par[_KP] * e + par[_KI] * y[2 * n + 4])
    sd, cd = fast_sincos(delta)
    for j in range(na):
        oa = j * _NACOL
        i = int(axt[oa + _AU])
        cbi = wk[ocb + i]
        sbi = wk[osb + i]
        # CG velocity of unit i in frame 1, then the axle point
        vx1 = u
        vy1 = v
        for k in range(i + 1):
            gk = par[oG + i * n + k] * y[2 + k]
            vx1 -= gk * wk[osb + k]
            vy1 += gk * wk[ocb + k]
        xj = axt[oa + _AX]
        xr = xj * y[2 + i]
        vx1 -= xr * sbi
        vy1 += xr * cbi
        vx = vx1 * cbi + vy1 * sbi
        vy = -vx1 * sbi + vy1 * cbi
        s = axt[oa + _AS]
        if s == 0.0:
            sj = 0.0
            cj = 1.0
        elif s == 1.0:
            sj = sd
            cj = cd
        else:
            sj, cj = fast_sincos(s * delta)
        vxw = vx * cj + vy * sj
        vyw = -vx * sj + vy * cj
        nt = axt[oa + _ANT]
        fz = fzt[j]
        alpha, fx, fy = axle_forces(fam, int(axt[oa + _ACODE]),
                                    contiguous_view(tp, j * tpw, tpw), fz, vxw, vyw,
                                    kap[j * ncol + kcol], par[_MU], rec)
        fx = fx * nt + axt[oa + _ADRIVE] * fd
        fy = fy * nt
        fxu = fx * cj - fy * sj
        fyu = fx * sj + fy * cj
        wk[onz + i] += xj * fyu
        wk[ofx + i] += fxu * cbi - fyu * sbi
        wk[ofy + i] += fxu * sbi + fyu * cbi
        if rec:
            aux[N_AUX_AXLE * j] = alpha
            aux[N_AUX_AXLE * j + 1] = fx
            aux[N_AUX_AXLE * j + 2] = fy
            aux[N_AUX_AXLE * j + 3] = loads[j]
    fx_s = 0.0
    fy_s = 0.0
    for i in range(n):
        fx_s += wk[ofx + i]
        fy_s += wk[ofy + i]
    sc = 0.0
    ss = 0.0
    for k in range(n):
        rk2 = y[2 + k] * y[2 + k]
        sc += par[oS + k] * rk2 * wk[ocb + k]
        ss += par[oS + k] * rk2 * wk[osb + k]
    qu = fx_s + mt * v * r0 + sc
    qv = fy_s - mt * u * r0 + ss
    # yaw rows; the mass matrix is [[m I, B], [B^T, D]] with B[:, k] = S_k y_k and
    # D_kl = P_kl cos(beta_k - beta_l) + J_k delta_kl: eliminate [u', v'] (Schur complement,
    # E_kl = (P_kl - S_k S_l / m) cos(beta_k - beta_l) + J_k delta_kl)
    for l in range(n):
        cl = wk[ocb + l]
        sl = wk[osb + l]
        sl_ = par[oS + l]
        gl = wk[onz + l]
        for i in range(l, n):
            gl += par[oG + i * n + l] * (-sl * wk[ofx + i] + cl * wk[ofy + i])
        gl -= sl_ * (sl * v * r0 + cl * u * r0)
        for k in range(n):
            rk = y[2 + k]
            gl += par[oP + l * n + k] * rk * rk * (wk[osb + k] * cl - wk[ocb + k] * sl)
            wk[om + l * n + k] = par[oPm + l * n + k] * (cl * wk[ocb + k] + sl * wk[osb + k])
        wk[oq + l] = gl - sl_ * (-sl * qu + cl * qv) / mt
        wk[om + l * n + l] += par[oU + _NUCOL * l + _UJ]
    if n == 1:
        wk[oq] = wk[oq] / wk[om]
    elif n == 2:
        m00 = wk[om]
        m01 = wk[om + 1]
        m10 = wk[om + 2]
        m11 = wk[om + 3]
        det = m00 * m11 - m01 * m10
        q0 = wk[oq]
        q1 = wk[oq + 1]
        wk[oq] = (m11 * q0 - m01 * q1) / det
        wk[oq + 1] = (m00 * q1 - m10 * q0) / det
    else:
        _solve_flat(wk, om, oq, n)
    bu = 0.0
    bv = 0.0
    for k in range(n):
        bu -= par[oS + k] * wk[osb + k] * wk[oq + k]
        bv += par[oS + k] * wk[ocb + k] * wk[oq + k]
    dy[0] = (qu - bu) / mt
    dy[1] = (qv - bv) / mt
    for k in range(n):
        dy[2 + k] = wk[oq + k]
    for k in range(1, n):
        dy[1 + n + k] = y[1 + k] - y[2 + k]
    th = y[2 * n + 3]
    st, ct = fast_sincos(th)
    dy[2 * n + 1] = u * ct - v * st
    dy[2 * n + 2] = u * st + v * ct
    dy[2 * n + 3] = r0
    dy[2 * n + 4] = e
    if rec:
        # CG accelerations in frame 1 (for the outputs and the load transfer)
        for i in range(n):
            axi = dy[0] - v * r0
            ayi = dy[1] + u * r0
            for k in range(i + 1):
                g = par[oG + i * n + k]
                rk = y[2 + k]
                axi += g * (-dy[2 + k] * wk[osb + k] - rk * rk * wk[ocb + k])
                ayi += g * (dy[2 + k] * wk[ocb + k] - rk * rk * wk[osb + k])
            acc[2 * i] = axi
            acc[2 * i + 1] = ayi
        aux[N_AUX_AXLE * na] = fd
        aux[N_AUX_AXLE * na + 1] = delta


@njit(error_model="numpy", inline="always")
def _update_loads(n, ucol, par, acc, wk, axt, na, loads, fzt, grp, lw, NG, Z):
    """Quasi-static axle loads (and loads per tire ``fzt``) from this step's accelerations and
    hitch forces (in place).

    Flat views: ``ucol`` the unit columns (9 rows of n), ``grp`` per axle its group's row of
    ``NG`` and the group's axle count (:func:`_axle_groups`), ``NG`` the group loads (the
    first unit's front group, then every unit's rear or only group), ``lw`` work rows of
    ``n + 1``: hx, hy (n + 1), axl, ayl, Xf, Xr (n); ``acc`` is overwritten with the
    longitudinal and lateral accelerations of every CG in its unit's axes.
    """
    ocb = 0
    osb = n
    ofx = 2 * n
    ofy = 3 * n
    w = n + 1
    hxn = 0.0
    hyn = 0.0
    for i in range(n - 1, -1, -1):
        m = ucol[_UM * n + i]
        # force on the sub-train i.. through the hitch ahead of unit i (frame 1)
        hxn += m * acc[2 * i] - wk[ofx + i]
        hyn += m * acc[2 * i + 1] - wk[ofy + i]
        lw[i] = hxn
        lw[w + i] = hyn
    for i in range(n):
        c = wk[ocb + i]
        s = wk[osb + i]
        lw[2 * w + i] = acc[2 * i] * c + acc[2 * i + 1] * s
        lw[3 * w + i] = -acc[2 * i] * s + acc[2 * i + 1] * c
        lw[4 * w + i] = lw[i] * c + lw[w + i] * s if i > 0 else 0.0
        lw[5 * w + i] = -(lw[i + 1] * c + lw[w + i + 1] * s) if i < n - 1 else 0.0
    pitch_loads(contiguous_view(ucol, _UM * n, n), contiguous_view(ucol, _UH * n, n),
                contiguous_view(ucol, _UC * n, n), contiguous_view(ucol, _UE * n, n),
                contiguous_view(ucol, _UHF * n, n), contiguous_view(ucol, _UHR * n, n),
                par[_XF], contiguous_view(ucol, _UXR * n, n), contiguous_view(lw, 2 * w, n),
                contiguous_view(lw, 4 * w, n), contiguous_view(lw, 5 * w, n), par[_GRAV],
                contiguous_view(NG, 0, 1), contiguous_view(NG, 1, n), Z)
    for i in range(n):
        acc[2 * i] = lw[2 * w + i]
        acc[2 * i + 1] = lw[3 * w + i]
    for j in range(na):
        val = NG[int(grp[2 * j])] / grp[2 * j + 1]
        loads[j] = val if val > 0.0 else 0.0
        fzt[j] = loads[j] / axt[j * _NACOL + _ANT]


@njit(error_model="numpy", inline="always")
def _axle_groups(axt, na, grp):
    """Decode the axles' group codes (column ``_AGROUP``: ``-count`` for the first unit's front
    group, ``1000 i + count`` for unit i's rear or only group) into ``grp``: per axle the
    group's row of the group loads ``[NF, NR_0 .. NR_n-1]`` and its axle count."""
    for j in range(na):
        g = int(axt[j * _NACOL + _AGROUP])
        if g < 0:
            grp[2 * j] = 0.0
            grp[2 * j + 1] = -g
        else:
            grp[2 * j] = 1 + g // 1000
            grp[2 * j + 1] = g % 1000


def work_size(n_states, n_units, n_axles) -> int:
    """Length of the work buffer of :func:`run_train`."""
    n = n_units
    return (6 * n_states + 6 * n + n * n + N_AUX_AXLE * n_axles + 2 + 2 * n + 4 * n_axles
            + 6 * (n + 1) + 1 + 2 * n)


@njit(error_model="numpy", inline="always")
def _view(a):
    """The whole of a C-contiguous array as a flat view without a reference count (valid while
    ``a`` lives: the arguments of the compiled call)."""
    return contiguous_view(a.reshape(a.size), 0, a.size)


@njit(error_model="numpy", inline="always")
def _run(fam, n, y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h, loads0, par_a, ucol_a, axt_a,
         tp2_a, Y, AUX, ACC, buf):
    """The RK4 step loop (see :func:`run_train`): every array read or written at every step is
    a view of an argument without a reference count; one call site of the right-hand side for
    the four stages. ``n`` the number of units."""
    na = axt_a.shape[0]
    ns = y0.shape[0]
    naux = N_AUX_AXLE * na + 2
    ncol = kap_h.shape[1]
    tpw = tp2_a.shape[1]
    par = _view(par_a)
    ucol = _view(ucol_a)
    axt = _view(axt_a)
    tp = _view(tp2_a)
    kap = _view(kap_h)
    # work buffer: y, yt, k1..k4, wk, aux, acc, loads, fzt, grp, lw, NG, Z
    o = 0
    y = contiguous_view(buf, o, ns)
    o += ns
    yt = contiguous_view(buf, o, ns)
    o += ns
    ks = contiguous_view(buf, o, 4 * ns)
    o += 4 * ns
    wk = contiguous_view(buf, o, 6 * n + n * n)
    o += 6 * n + n * n
    aux = contiguous_view(buf, o, naux)
    o += naux
    acc = contiguous_view(buf, o, 2 * n)
    o += 2 * n
    loads = contiguous_view(buf, o, na)
    o += na
    fzt = contiguous_view(buf, o, na)
    o += na
    grp = contiguous_view(buf, o, 2 * na)
    o += 2 * na
    lw = contiguous_view(buf, o, 6 * (n + 1))
    o += 6 * (n + 1)
    NG = contiguous_view(buf, o, 1 + n)
    o += 1 + n
    Z = contiguous_view(buf, o, n)
    for j in range(buf.shape[0]):
        buf[j] = 0.0
    for j in range(ns):
        y[j] = y0[j]
    for j in range(na):
        loads[j] = loads0[j]
        fzt[j] = loads[j] / axt[j * _NACOL + _ANT]
    _axle_groups(axt, na, grp)
    status = OK
    last = nsteps
    which = -1
    h2 = 0.5 * dt
    gmax = par[_GMAX]
    umin2 = par[_UMIN] * par[_UMIN]
    k = 0
    while True:
        i0 = 2 * k
        stop = False
        for stage in range(4):
            # one call site for the stages (t, t + h/2, t + h/2, t + h): _rhs is inlined once
            if stage == 0:
                src = y
                ih = i0
            else:
                h = dt if stage == 3 else h2
                ih = i0 + 2 if stage == 3 else i0 + 1
                ko = (stage - 1) * ns
                for j in range(ns):
                    yt[j] = y[j] + h * ks[ko + j]
                src = yt
            _rhs(fam, n, src, delta_h[ih], kap, ih, ncol, fd_h[ih], uref_h[ih], loads, fzt, par,
                 axt, tp, tpw, na, wk, contiguous_view(ks, stage * ns, ns), stage == 0, aux, acc)
            if stage == 0:
                for j in range(ns):
                    Y[k, j] = y[j]
                for j in range(naux):
                    AUX[k, j] = aux[j]
                _update_loads(n, ucol, par, acc, wk, axt, na, loads, fzt, grp, lw, NG, Z)
                for j in range(2 * n):
                    ACC[k, j] = acc[j]
                if k == nsteps or status != OK:
                    stop = True
                    break
        if stop:
            break
        finite = True
        for j in range(ns):
            y[j] += dt / 6.0 * (ks[j] + 2.0 * ks[ns + j] + 2.0 * ks[2 * ns + j] + ks[3 * ns + j])
            if not np.isfinite(y[j]):
                finite = False
        if not finite:
            status = NOT_FINITE
            last = k
            break
        for i in range(1, n):
            if abs(y[1 + n + i]) > gmax:
                which = i
                status = ARTICULATION
                break
        if status == OK and y[0] * y[0] + y[1] * y[1] < umin2:
            status = STOPPED
        k += 1
        if status != OK:
            last = k  # record the state that left the model's validity, then stop
    return status, last, which


@njit(cache=True, error_model="numpy")
def _run_generic(y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h, loads0, par, ucol, axt, tp2, Y,
                 AUX, ACC, buf):
    """The loop for any tire models (the registry's dispatch, exact kernels, strict IEEE
    arithmetic): also the reference of the fast loops."""
    return _run(FAMILY_GENERIC, ucol.shape[1], y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h,
                loads0, par, ucol, axt, tp2, Y, AUX, ACC, buf)


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _run_plain(units, y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h, loads0, par, ucol, axt, tp2,
               Y, AUX, ACC, buf):
    """The loop for small tire models on every axle (linear, Dugoff, brush inlined, entered
    with ``tan(alpha)``), with the fast-math flags :data:`FAST`, compiled (and cached) per
    number of units: ``units`` is a tuple of that length (its type carries the number, a
    constant of the compiled code: the loops over the units unrolled, the work offsets known,
    about a fifth faster than a run-time count)."""
    return _run(FAMILY_PLAIN, len(units), y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h, loads0,
                par, ucol, axt, tp2, Y, AUX, ACC, buf)


def run_train(y0, dt, nsteps, delta_h, kap_h, fd_h, uref_h, loads0, par, ucol, axt, tp2,
              family=FAMILY_GENERIC):
    """RK4 over ``nsteps`` steps of ``dt``; inputs on the half-step grid (length 2 nsteps + 1).

    ``family`` (:func:`tire_family`) selects the compiled loop: :data:`FAMILY_PLAIN` for small
    tire models on every axle (inlined, fast-math :data:`FAST`), :data:`FAMILY_GENERIC` for any
    (and the reference: the exact kernels in strict IEEE arithmetic).

    Returns ``(Y, AUX, ACC, status, last, which)``: states and recorded quantities at every step
    (rows ``0 .. last``), the status code, the last row and the articulation index that
    passed the limit (status ARTICULATION).
    """
    n = ucol.shape[1]
    na = axt.shape[0]
    ns = y0.shape[0]
    # column-major: each recorded quantity contiguous (the result's columns are copied and
    # transformed column by column)
    Y = np.empty((nsteps + 1, ns), order="F")
    AUX = np.empty((nsteps + 1, N_AUX_AXLE * na + 2), order="F")
    ACC = np.empty((nsteps + 1, 2 * n), order="F")
    buf = np.empty(work_size(ns, n, na))
    c = np.ascontiguousarray
    args = (c(y0, dtype=float), float(dt), int(nsteps), c(delta_h, dtype=float),
            c(kap_h, dtype=float), c(fd_h, dtype=float), c(uref_h, dtype=float),
            c(loads0, dtype=float), c(par, dtype=float), c(ucol, dtype=float),
            c(axt, dtype=float), c(tp2, dtype=float), Y, AUX, ACC, buf)
    if int(family) == FAMILY_PLAIN:
        status, last, which = _run_plain((0,) * n, *args)
    else:
        status, last, which = _run_generic(*args)
    return Y, AUX, ACC, int(status), int(last), int(which)
