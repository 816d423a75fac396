"""Fixed-step integration loops of the full vehicle (compiled, no Python per step).

:func:`integrate` runs a whole manoeuvre with classical RK4 or semi-implicit Euler: the
controller step of :mod:`vehdyn.control.kernels` at every step, the right-hand side
:func:`vehdyn.full_vehicle.kernel.rhs` (inlined, one call site for the four RK4 stages), the
safety checks and the decimated output. :func:`run_batch` runs many in parallel
(``prange`` over chunks of runs, no GIL).
"""

from __future__ import annotations

import math
import threading
from functools import partial

import numpy as np
from numba import carray, cfunc, from_dtype, njit, prange, types

from .._polymath import fast_atan2
from ..control.kernels import (
    CODE_PASSTHROUGH,
    MEAS_AX,
    MEAS_AY,
    MEAS_BETA,
    MEAS_DELTA,
    MEAS_DT,
    MEAS_MU,
    MEAS_PSI,
    MEAS_R,
    MEAS_ROLL,
    MEAS_SPEED,
    MEAS_SW_OPEN,
    MEAS_T,
    MEAS_VX,
    MEAS_VY,
    MEAS_X,
    MEAS_Y,
    OUT_AFS,
    OUT_SW,
    controller_step,
)
from ._intrinsics import all_finite, call_c, data_pointer
from .kernel import FAST, WORK_DTYPE, kinematic_outputs, rhs, steer_inputs
from .layout import (
    A_AX,
    A_AY,
    AC_FZ,
    AC_GAP,
    AC_MU,
    AC_ZROAD,
    I_A_TARGET,
    I_BRAKE,
    I_DRIVE,
    I_V_TARGET,
    METHOD_RK4,
    N_AUX,
    N_OUT_COLS,
    N_STATE,
    O_AFS,
    O_AUX,
    O_DELTA,
    O_STATE,
    O_SW,
    O_T,
    S_P,
    S_PHI,
    S_PSI,
    S_Q,
    S_R,
    S_THETA,
    S_U,
    S_V,
    S_W,
    S_X,
    S_Y,
    S_Z,
    S_ZU,
    S_ZUD,
    STATUS_DIVERGENCE,
    STATUS_NAN,
    STATUS_OK,
    STATUS_ROAD_END,
    STATUS_ROLLOVER,
    STATUS_SPIN_OUT,
    STATUS_WHEEL_LIFT,
)
from .packing import PARAM_DTYPE
from .tire_set import FAMILY_GENERIC, FAMILY_MF, FAMILY_PLAIN

__all__ = ["integrate", "run_batch", "new_work", "RUN_BATCH", "loop_cfunc", "LOOP_SIGNATURE"]

_rhs_inline = rhs  # rhs is declared inline="always": the loop's one call site gets its body


def new_work() -> np.ndarray:
    """A zeroed working record (:data:`~vehdyn.full_vehicle.kernel.WORK_DTYPE`) for one run."""
    return np.zeros(1, WORK_DTYPE)


@njit(cache=True, error_model="numpy", inline="always")
def _check(s, aux, P, dt, lift_timer):
    """Safety checks after a step: returns ``(status, lift_timer)``. The sideslip test
    ``|atan2(v, |u|)| > beta_max`` is evaluated as ``|v| > tan(beta_max) |u|``."""
    if not all_finite(s, N_STATE):  # a NaN or an infinity anywhere
        return STATUS_NAN, lift_timer
    u = s[S_U]
    v = s[S_V]
    # heave relative to the road under the car (a 1.2 m rise of the road is not a divergence)
    z_road = 0.25 * (aux[AC_ZROAD] + aux[AC_ZROAD + 1] + aux[AC_ZROAD + 2] + aux[AC_ZROAD + 3])
    if abs(u) > P.max_speed or abs(v) > P.max_speed or abs(s[S_Z] - z_road) > 1.0:
        return STATUS_DIVERGENCE, lift_timer
    if s[S_X] > P.road_x_hi or s[S_X] < P.road_x_lo:
        return STATUS_ROAD_END, lift_timer
    if abs(s[S_PHI]) > P.max_roll:
        return STATUS_ROLLOVER, lift_timer
    if abs(s[S_R]) > P.max_yaw_rate:
        return STATUS_SPIN_OUT, lift_timer
    vmin = P.sideslip_min_speed
    if u * u + v * v > vmin * vmin and abs(v) > P.tan_max_sideslip * abs(u):
        return STATUS_SPIN_OUT, lift_timer
    n_lift = 0
    for i in range(4):
        if aux[AC_FZ + i] <= 0.0:
            n_lift += 1
        if aux[AC_GAP + i] > P.max_lift_height:
            return STATUS_WHEEL_LIFT, lift_timer
    if n_lift >= 2:
        lift_timer += dt
        if lift_timer > P.max_lift_time:
            return STATUS_WHEEL_LIFT, lift_timer
    else:
        lift_timer = 0.0
    return STATUS_OK, lift_timer


@njit(cache=True, error_model="numpy")
def _write_row(out, row, t, s, aux, sw, afs, delta):
    kinematic_outputs(s, aux)
    out[row, O_T] = t
    for j in range(N_STATE):
        out[row, O_STATE + j] = s[j]
    for j in range(N_AUX):
        out[row, O_AUX + j] = aux[j]
    out[row, O_SW] = sw
    out[row, O_AFS] = afs
    out[row, O_DELTA] = delta


@njit(cache=True, error_model="numpy", inline="always")
def _measure(W, t, s, ax_prev, ay_prev, mu_prev, sw_open, delta_prev, dt):
    """Fill the controller's measurement vector (``vehdyn.control.kernels.MEAS_*``)."""
    meas = W.meas
    u = s[S_U]
    v = s[S_V]
    speed = math.sqrt(u * u + v * v)
    meas[MEAS_T] = t
    meas[MEAS_X] = s[S_X]
    meas[MEAS_Y] = s[S_Y]
    meas[MEAS_PSI] = s[S_PSI]
    meas[MEAS_VX] = u
    meas[MEAS_VY] = v
    meas[MEAS_R] = s[S_R]
    meas[MEAS_AX] = ax_prev
    meas[MEAS_AY] = ay_prev
    meas[MEAS_BETA] = fast_atan2(v, u) if speed > 1e-3 else 0.0
    meas[MEAS_ROLL] = s[S_PHI]
    meas[MEAS_SW_OPEN] = sw_open
    meas[MEAS_MU] = mu_prev
    meas[MEAS_SPEED] = speed
    meas[MEAS_DELTA] = delta_prev
    meas[MEAS_DT] = dt


@njit(cache=True, error_model="numpy", nogil=True, fastmath=FAST, inline="always")
def _integrate_into(P, tfam, tcode, tpar_a, road_a, fric_a, sw_open, drive, brake, vtarget, cp,
                    cmem, x0, dt, n_steps, out_every, method, out, final_row, W):
    """The step loop (see :func:`integrate`) on a caller-provided working record ``W``
    (:data:`~vehdyn.full_vehicle.kernel.WORK_DTYPE`). ``tfam`` is the tire family: the
    per-family entry points below pass it as a constant, so that the four-wheel tire code is
    chosen at compile time."""
    tpar = data_pointer(tpar_a)
    road = data_pointer(road_a)
    fric = data_pointer(fric_a)
    s = W.s
    tmp = W.tmp
    aux = W.aux
    aux2 = W.aux2
    inp = W.inp
    cout = W.cout
    for j in range(N_STATE):
        s[j] = x0[j]
    for j in range(inp.size):
        inp[j] = 0.0
    for j in range(N_AUX):
        aux[j] = 0.0
        aux2[j] = 0.0
    ratio = P.steering_ratio
    passthrough = int(cp[0]) == CODE_PASSTHROUGH
    ax_prev = 0.0
    ay_prev = 0.0
    delta_prev = 0.0
    delta_cmd_prev = 0.0
    delta = 0.0
    mu_prev = 1.0
    lift_timer = 0.0
    rows = 0
    status = STATUS_OK
    k = 0
    n_rows_max = out.shape[0]
    to_row = 0  # steps until the next output row
    rk4 = method == METHOD_RK4
    for k in range(n_steps + 1):
        t = k * dt
        if passthrough:  # controller code 0: the scripted steering-wheel angle, no AFS
            cout[OUT_SW] = sw_open[k]
            cout[OUT_AFS] = 0.0
        else:
            _measure(W, t, s, ax_prev, ay_prev, mu_prev, sw_open[k], delta_prev, dt)
            controller_step(cp, cmem, W.meas, cout)
        delta_cmd = cout[OUT_SW] / ratio + cout[OUT_AFS]
        if k == 0 or delta_cmd != delta_cmd_prev:  # the angles' cos/sin only when it changes
            delta = steer_inputs(P, delta_cmd, inp)
            delta_cmd_prev = delta_cmd
        inp[I_DRIVE] = drive[k]
        inp[I_BRAKE] = brake[k]
        inp[I_V_TARGET] = vtarget[k]
        # the target's acceleration over the step (feed-forward of the speed driver)
        inp[I_A_TARGET] = (vtarget[k + 1] - vtarget[k]) / dt if k < n_steps else 0.0
        n_stages = 4 if rk4 else 1
        status = STATUS_OK
        stage = 0
        redo = False  # the stage-0 call again with every output (a stop between rows)
        written = False
        while stage < n_stages:
            # one call site for the RK4 stages (t, t + h/2, t + h/2, t + h): rhs is inlined
            if stage == 0:
                src = s
                th = t
                ax_out = aux
            else:
                h = dt if stage == 3 else 0.5 * dt
                kp = W.ks[stage - 1]
                for j in range(N_STATE):
                    tmp[j] = s[j] + h * kp[j]
                src = tmp
                th = t + h
                ax_out = aux2
            # every auxiliary output only where a row is written (see rhs's ``full``)
            _rhs_inline(th, src, inp, P, road, fric, tfam, tcode, tpar, W.ks[stage], ax_out, W,
                        stage == 0 and (to_row == 0 or redo))
            if stage == 0:
                if redo:  # the full outputs of the state at which the run stopped
                    _write_row(out, rows, t, s, aux, cout[OUT_SW], cout[OUT_AFS], delta)
                    rows += 1
                    break
                ax_prev = aux[A_AX]
                ay_prev = aux[A_AY]
                delta_prev = delta
                mu_prev = 0.5 * (aux[AC_MU] + aux[AC_MU + 1])
                if to_row == 0:
                    if rows < n_rows_max:
                        _write_row(out, rows, t, s, aux, cout[OUT_SW], cout[OUT_AFS], delta)
                        rows += 1
                        written = True
                    to_row = out_every
                to_row -= 1
                status, lift_timer = _check(s, aux, P, dt, lift_timer)
                if status != STATUS_OK:
                    if final_row and not written and rows < n_rows_max:
                        redo = True
                        continue
                    break
                if k == n_steps:
                    break
            stage += 1
        if status != STATUS_OK or k == n_steps:
            break
        k1 = W.ks[0]
        if rk4:
            k2 = W.ks[1]
            k3 = W.ks[2]
            k4 = W.ks[3]
            h6 = dt / 6.0
            for j in range(N_STATE):
                s[j] += h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        else:
            # semi-implicit (symplectic) Euler: velocities and first-order states first ...
            for j in range(S_U, S_ZU):
                s[j] += dt * k1[j]
            for j in range(S_ZUD, N_STATE):
                s[j] += dt * k1[j]
            # ... then positions with the new velocities (and the step's yaw angle, whose cos
            # and sin rhs left in W)
            cpsi = W.cpsi
            spsi = W.spsi
            s[S_X] += dt * (s[S_U] * cpsi - s[S_V] * spsi)
            s[S_Y] += dt * (s[S_U] * spsi + s[S_V] * cpsi)
            s[S_PSI] += dt * s[S_R]
            s[S_Z] += dt * s[S_W]
            s[S_PHI] += dt * s[S_P]
            s[S_THETA] += dt * s[S_Q]
            for i in range(4):
                s[S_ZU + i] += dt * s[S_ZUD + i]
    return status, k, rows


# ---------------------------------------------------------------- entry points per tire family
# numba compiles (and caches) each family's loop on its first use; a car on Dugoff tires never
# compiles the Magic Formula. Each family's step loop is one C function (a numba ``cfunc``, the
# loop inlined into it) that the parallel batch calls by its address (``call_c``): the loop's
# machine code exists once, and every run, alone or in a batch, on any number of threads, in
# this process or in another that loaded it from numba's cache, executes the same
# instructions, hence the same bits. A loop linked into its caller, as numba links a called
# function, exists twice in a process that compiled it (its own and the caller's re-optimised
# copy): the compiling process ran one copy, a process loading the cache the other, and with
# fused multiply-add they differed in the last bit. The loop stays out of the parallel loop's
# body (inlined there, numba's parfor passes mistranslated it: wrong wheel loads from the first
# step). Every array reaches it C-contiguous (run_batch makes them so).

_F64P = types.CPointer(types.float64)
_I64P = types.CPointer(types.int64)
_PARAM_REC = from_dtype(PARAM_DTYPE)
_WORK_REC = from_dtype(WORK_DTYPE)

#: The C signature of a family's step loop (the order :func:`_run_batch` passes them in);
#: returns the status, writes the stop step and the number of rows to ``ret[0]``, ``ret[1]``.
LOOP_SIGNATURE = types.int64(
    types.CPointer(_PARAM_REC),  # P: the parameter record
    types.int64,  # tcode
    _F64P, types.int64,  # tpar, its length
    _F64P, types.int64,  # road (flattened), its length
    _F64P, types.int64,  # fric (packed friction map), its length
    _F64P, _F64P, _F64P, _F64P,  # sw_open, drive, brake, vtarget (n_steps + 1 values each)
    _F64P, types.int64,  # cp (controller parameters), its length
    _F64P, types.int64,  # cmem (controller memory), its length
    _F64P,  # x0 (N_STATE values)
    types.float64, types.int64, types.int64, types.int64,  # dt, n_steps, out_every, method
    _F64P, types.int64,  # out, its number of rows (N_OUT_COLS columns)
    types.int64,  # final_row (0 or 1)
    types.CPointer(_WORK_REC),  # W: the working record
    _I64P,  # ret: [k, rows]
)


# The loops of the three families. ``forceinline``: LLVM inlines each into its C entry point,
# whose machine code is then the only one that runs (the function's own compiled copy, which
# numba makes as well, is never called). Inlined at numba's IR level instead (inline="always"
# into a function whose arguments are the pointers' arrays), the loop lost the tire loads (a
# numba inliner fault with these records; the wrapper with record arguments is correct).
@njit(error_model="numpy", nogil=True, fastmath=FAST, forceinline=True)
def integrate_into_plain(P, tcode, tpar, road, fric, sw_open, drive, brake, vtarget, cp, cmem,
                         x0, dt, n_steps, out_every, method, out, final_row, W):
    """The step loop for the plain tire family (Dugoff, linear, brush)."""
    return _integrate_into(P, FAMILY_PLAIN, tcode, tpar, road, fric, sw_open, drive, brake,
                           vtarget, cp, cmem, x0, dt, n_steps, out_every, method, out,
                           final_row, W)


@njit(error_model="numpy", nogil=True, fastmath=FAST, forceinline=True)
def integrate_into_mf(P, tcode, tpar, road, fric, sw_open, drive, brake, vtarget, cp, cmem, x0,
                      dt, n_steps, out_every, method, out, final_row, W):
    """The step loop for Magic Formula property files on all four wheels."""
    return _integrate_into(P, FAMILY_MF, tcode, tpar, road, fric, sw_open, drive, brake,
                           vtarget, cp, cmem, x0, dt, n_steps, out_every, method, out,
                           final_row, W)


@njit(error_model="numpy", nogil=True, fastmath=FAST, forceinline=True)
def integrate_into_generic(P, tcode, tpar, road, fric, sw_open, drive, brake, vtarget, cp, cmem,
                           x0, dt, n_steps, out_every, method, out, final_row, W):
    """The step loop for any tire model (the compiled dispatch of the tire registry)."""
    return _integrate_into(P, FAMILY_GENERIC, tcode, tpar, road, fric, sw_open, drive, brake,
                           vtarget, cp, cmem, x0, dt, n_steps, out_every, method, out,
                           final_row, W)


# Their C entry points: a numba cfunc each (compiled by loop_cfunc on first use; module-level
# functions, so that numba's cache tells them apart).
def _loop_plain(P_p, tcode, tpar_p, n_tpar, road_p, n_road, fric_p, n_fric, sw_p, drv_p, brk_p,
                vt_p, cp_p, n_cp, cmem_p, n_mem, x0_p, dt, n_steps, every, method, out_p, n_rows,
                final_row, W_p, ret_p):
    """The C entry point (:data:`LOOP_SIGNATURE`) of :func:`integrate_into_plain`."""
    ret = carray(ret_p, 2)
    status, k, rows = integrate_into_plain(
        carray(P_p, 1)[0], tcode, carray(tpar_p, n_tpar), carray(road_p, n_road),
        carray(fric_p, n_fric), carray(sw_p, n_steps + 1), carray(drv_p, n_steps + 1),
        carray(brk_p, n_steps + 1), carray(vt_p, n_steps + 1), carray(cp_p, n_cp),
        carray(cmem_p, n_mem), carray(x0_p, N_STATE), dt, n_steps, every, method,
        carray(out_p, (n_rows, N_OUT_COLS)), final_row != 0, carray(W_p, 1)[0])
    ret[0] = k
    ret[1] = rows
    return status


def _loop_mf(P_p, tcode, tpar_p, n_tpar, road_p, n_road, fric_p, n_fric, sw_p, drv_p, brk_p,
             vt_p, cp_p, n_cp, cmem_p, n_mem, x0_p, dt, n_steps, every, method, out_p, n_rows,
             final_row, W_p, ret_p):
    """The C entry point (:data:`LOOP_SIGNATURE`) of :func:`integrate_into_mf`."""
    ret = carray(ret_p, 2)
    status, k, rows = integrate_into_mf(
        carray(P_p, 1)[0], tcode, carray(tpar_p, n_tpar), carray(road_p, n_road),
        carray(fric_p, n_fric), carray(sw_p, n_steps + 1), carray(drv_p, n_steps + 1),
        carray(brk_p, n_steps + 1), carray(vt_p, n_steps + 1), carray(cp_p, n_cp),
        carray(cmem_p, n_mem), carray(x0_p, N_STATE), dt, n_steps, every, method,
        carray(out_p, (n_rows, N_OUT_COLS)), final_row != 0, carray(W_p, 1)[0])
    ret[0] = k
    ret[1] = rows
    return status


def _loop_generic(P_p, tcode, tpar_p, n_tpar, road_p, n_road, fric_p, n_fric, sw_p, drv_p, brk_p,
                  vt_p, cp_p, n_cp, cmem_p, n_mem, x0_p, dt, n_steps, every, method, out_p, n_rows,
                  final_row, W_p, ret_p):
    """The C entry point (:data:`LOOP_SIGNATURE`) of :func:`integrate_into_generic`."""
    ret = carray(ret_p, 2)
    status, k, rows = integrate_into_generic(
        carray(P_p, 1)[0], tcode, carray(tpar_p, n_tpar), carray(road_p, n_road),
        carray(fric_p, n_fric), carray(sw_p, n_steps + 1), carray(drv_p, n_steps + 1),
        carray(brk_p, n_steps + 1), carray(vt_p, n_steps + 1), carray(cp_p, n_cp),
        carray(cmem_p, n_mem), carray(x0_p, N_STATE), dt, n_steps, every, method,
        carray(out_p, (n_rows, N_OUT_COLS)), final_row != 0, carray(W_p, 1)[0])
    ret[0] = k
    ret[1] = rows
    return status


_LOOP_PY = {FAMILY_PLAIN: _loop_plain, FAMILY_MF: _loop_mf, FAMILY_GENERIC: _loop_generic}
_LOOP_C: dict = {}  # family -> its compiled cfunc (kept alive: the batch holds its address)
_LOOP_LOCK = threading.Lock()


def loop_cfunc(tfam):
    """The compiled step loop of tire family ``tfam`` (a numba ``cfunc``, compiled on first use
    and cached on disk like the rest)."""
    tfam = int(tfam)
    f = _LOOP_C.get(tfam)
    if f is None:
        with _LOOP_LOCK:
            f = _LOOP_C.get(tfam)
            if f is None:
                f = cfunc(LOOP_SIGNATURE, cache=True, error_model="numpy",
                          fastmath=FAST)(_LOOP_PY[tfam])
                _LOOP_C[tfam] = f
    return f


@njit(cache=True, nogil=True)
def _call_loop(loop, P, tcode, tpar, road, fric, sw, drv, brk, vt, cp, cmem, x0, dt, n_steps,
               every, method, out, final_row, W, ret):
    """One call of the step loop at address ``loop`` with the arguments in the order of
    :data:`LOOP_SIGNATURE` (the one place that lists it); ``P`` a one-record array, ``W`` a
    one-record work array, ``ret`` receives the stop step and the number of rows."""
    return call_c(loop, (P, tcode, tpar, tpar.size, road, road.size, fric, fric.size, sw, drv,
                         brk, vt, cp, cp.size, cmem, cmem.size, x0, dt, n_steps, every, method,
                         out, out.shape[0], final_row, W, ret))


@njit(parallel=True, cache=True, nogil=True)
def _run_batch(loop, P, TC, TPAR, road, fric, SW, DRV, BRK, VT, CP, n_mem, X0, dt, n_steps,
               every, method, final_row, sel, out_sel, status, kstop, nrows, chunk):
    """Runs in chunks of ``chunk`` across the threads (``prange``), each by a call of the
    family's step loop at address ``loop`` (:func:`loop_cfunc`); each chunk allocates its
    working memory once (output rows, controller memory, working record) and reuses it for its
    runs; every run writes only its own rows of ``out_sel`` (the columns ``sel`` of the output
    row; NaN after a stop), ``status``, ``kstop`` and ``nrows``. ``SW``, ``DRV``, ``BRK`` and
    ``VT`` have one row per run or one row shared by all."""
    n_runs = P.shape[0]
    n_rows = out_sel.shape[1]
    n_chunks = (n_runs + chunk - 1) // chunk
    for c in prange(n_chunks):
        out = np.empty((n_rows, N_OUT_COLS))
        cmem = np.empty(n_mem)
        W = np.empty(1, WORK_DTYPE)  # the loop sets what it reads
        ret = np.zeros(2, dtype=np.int64)
        for j in range(c * chunk, min(n_runs, (c + 1) * chunk)):
            cmem[:] = 0.0
            js = j if SW.shape[0] > 1 else 0
            jd = j if DRV.shape[0] > 1 else 0
            jb = j if BRK.shape[0] > 1 else 0
            jv = j if VT.shape[0] > 1 else 0
            st = _call_loop(loop, P[j:j + 1], TC[j], TPAR[j], road, fric, SW[js], DRV[jd],
                            BRK[jb], VT[jv], CP[j], cmem, X0[j], dt, n_steps, every, method, out,
                            final_row, W, ret)
            status[j] = st
            kstop[j] = ret[0]
            rows = ret[1]
            nrows[j] = rows
            for r in range(n_rows):
                for q in range(sel.size):
                    out_sel[j, r, q] = out[r, sel[q]] if r < rows else np.nan


#: The compiled batch (every tire family: the family's loop is an argument).
RUN_BATCH = _run_batch


@njit(cache=True, nogil=True)
def _run_one(loop, P, tcode, tpar, road, fric, sw, drv, brk, vt, cp, n_mem, x0, dt, n_steps,
             every, method, final_row, out, ret):
    """One run by a call of the family's step loop at address ``loop``, writing its rows
    straight into ``out`` (NaN after the last row written); returns the status, the stop
    step and the number of rows in ``ret``. The same loop as :func:`_run_batch` calls (the
    same bits), without the parallel batch's compile (about 4 s) and copy of the rows."""
    cmem = np.zeros(n_mem)
    W = np.empty(1, WORK_DTYPE)  # the loop sets what it reads
    st = _call_loop(loop, P, tcode, tpar, road, fric, sw, drv, brk, vt, cp, cmem, x0, dt, n_steps,
                    every, method, out, final_row, W, ret)
    for r in range(ret[1], out.shape[0]):
        for q in range(out.shape[1]):
            out[r, q] = np.nan
    return st


def _check_inputs(who, P, X0, TPAR, SW, DRV, BRK, VT, CP, n_steps):
    """The loop reads the arrays through their data pointers (C layout and float64 are made
    by the callers): the record type and the shapes it relies on, checked here."""
    if np.asarray(P).dtype != PARAM_DTYPE or np.ndim(P) != 1:
        raise ValueError(f"{who}: P must be a 1-D array of PARAM_DTYPE records")
    for name, a, width in (("X0", X0, N_STATE), ("TPAR", TPAR, None), ("SW", SW, n_steps + 1),
                           ("DRV", DRV, n_steps + 1), ("BRK", BRK, n_steps + 1),
                           ("VT", VT, n_steps + 1), ("CP", CP, None)):
        if np.ndim(a) != 2 or (width is not None and np.shape(a)[1] < width):
            raise ValueError(f"{who}: {name} must be 2-D with at least {width} columns, "
                             f"got shape {np.shape(a)}")


def run_batch(P, tfam, TC, TPAR, road, fric, SW, DRV, BRK, VT, CP, n_mem, X0, dt, n_steps,
              every, method, sel, out_sel, status, kstop, chunk, *, final_row=False,
              nrows=None):
    """Many runs in parallel (``prange`` over chunks of ``chunk`` runs, no GIL), all of the tire
    family ``tfam``. ``P`` an array of parameter records, ``TC``/``TPAR`` the runs' tire codes
    and parameter rows, ``X0`` the initial states; the columns ``sel`` of each run's output
    rows go to ``out_sel`` (runs x rows x columns), the stop status and step to ``status`` and
    ``kstop``, the number of rows written to ``nrows`` (optional)."""
    if nrows is None:
        nrows = np.zeros(P.shape[0], dtype=np.int64)
    for name, a in (("out_sel", out_sel), ("status", status), ("kstop", kstop),
                    ("nrows", nrows)):
        if not a.flags.c_contiguous:
            raise ValueError(f"run_batch: {name} must be C-contiguous (written in place)")
    _check_inputs("run_batch", P, X0, TPAR, SW, DRV, BRK, VT, CP, n_steps)
    c = np.ascontiguousarray
    f = partial(np.ascontiguousarray, dtype=np.float64)
    loop = loop_cfunc(tfam).address
    _run_batch(loop, c(P), c(TC, dtype=np.int64), f(TPAR), f(road).ravel(), f(fric).ravel(),
               f(SW), f(DRV), f(BRK), f(VT), f(CP), max(int(n_mem), 1), f(X0), float(dt),
               int(n_steps), int(every), int(method), int(bool(final_row)),
               c(sel, dtype=np.int64), out_sel, status, kstop, nrows, int(chunk))
    return nrows




def integrate(P, tfam, tcode, tpar, road, fric, sw_open, drive, brake, vtarget, cp, cmem, x0,
              dt, n_steps, out_every, method, out, final_row=True):
    """Run ``n_steps`` fixed steps of ``dt`` from state ``x0``; returns ``(status, k, rows)``.

    ``P`` is the parameter record, ``(tfam, tcode, tpar)`` the tire set
    (:func:`vehdyn.full_vehicle.tire_set.pack_tire_set`; the loop is compiled once per tire
    family, so that a car on Dugoff tires never compiles the Magic Formula), ``road`` the
    wheel-track rows flattened, ``fric`` the packed friction map. ``sw_open``, ``drive``,
    ``brake`` hold the scripted steering-wheel angle [rad] and the total drive and brake torques
    [N m] at the step times (zero-order hold over each step), ``vtarget`` the speed driver's
    target [m/s] (its forward difference over each step is the driver's feed-forward
    acceleration). Before
    every step the measurement vector is filled and ``controller_step(cp, cmem, meas, out)``
    called (controller code 0, the pass-through, is applied directly); the front road-wheel
    angle is ``out[OUT_SW] / ratio + out[OUT_AFS]``. ``method`` 0 is classical RK4, 1
    semi-implicit Euler (velocities first, then positions with the new velocities). Every
    ``out_every`` steps a row ``[t, state, aux, sw, afs, delta]`` is written to ``out``; with
    ``final_row`` a run that stops between output instants also writes the state at which it
    stopped (``out`` needs a spare row). ``status`` is 0 or a ``STATUS_*`` code with ``k`` the
    step at which the run stopped; ``rows`` the number of rows written.

    The run calls the one compiled copy of its family's loop (:func:`loop_cfunc`) that every
    batch calls, hence gives the same bits as in any batch (``cmem`` gives the controller
    memory's size; it starts zeroed). Rows after the last one written are NaN.
    """
    if not (isinstance(out, np.ndarray) and out.flags.c_contiguous and out.dtype == np.float64
            and out.ndim == 2 and out.shape[1] == N_OUT_COLS):
        raise ValueError(f"integrate: out must be a C-contiguous float64 array of "
                         f"{N_OUT_COLS} columns (written in place)")
    one = np.asarray(P).reshape(1)
    f = partial(np.ascontiguousarray, dtype=np.float64)
    rows2 = [f(a).reshape(1, -1) for a in (x0, tpar, sw_open, drive, brake, vtarget, cp)]
    _check_inputs("integrate", one, *rows2, n_steps)
    x0c, tparc, swc, drvc, brkc, vtc, cpc = (a[0] for a in rows2)
    ret = np.zeros(2, dtype=np.int64)
    st = _run_one(loop_cfunc(tfam).address, np.ascontiguousarray(one), int(tcode), tparc,
                  f(road).ravel(), f(fric).ravel(), swc, drvc, brkc, vtc, cpc,
                  max(np.asarray(cmem).size, 1), x0c, float(dt), int(n_steps), int(out_every),
                  int(method), int(bool(final_row)), out, ret)
    return int(st), int(ret[0]), int(ret[1])
