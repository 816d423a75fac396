"""Compiled entry points for every tire model: one wheel (``tire_forces_kernel``) or four.

The dispatch over the integer model codes is built at import from the one registry of tire
models (:mod:`vehdyn.tires.registry`): every plain model's kernel has the fixed signature

    kernel(p, fz, alpha, kappa, gamma, vx, mu_scale) -> (fx, fy, mz)

SI units, ISO-W slips; ``vx`` the wheel's forward speed [m/s] (speed-dependent friction);
``mu_scale`` multiplies the peak friction in both directions (1 on the surface the tire data
describe, ~0.5 wet, ~0.1-0.2 ice). Loads ``fz <= 0`` give zeros; a NaN load gives NaN forces
(a simulation stops on it), never zero.

Input limits (documented, the same the models' ``forces()`` check at set-up and refuse beyond):
the linear, Dugoff, brush, Burckhardt and MF 1987 kernels saturate ``|alpha|`` (or
``|tan(alpha)|``) at pi/2 and kappa to ``[-1, KAPPA_MAX = 1e4]`` (a locked wheel to a wheel
spinning at creep speed; ``1 + kappa`` divides their slips), the MF 1987 inclination at pi/2;
the Magic Formula kernels clip nothing but the property file's own valid ranges (when its
``check_limits`` is not "off"); beyond its domain (Fz up to 50 FNOMIN, ``|kappa| <= 1e6``,
``|Vx| <= 1e4`` m/s) their forces may be non-finite, which a simulation reports.

Codes 6 and 7 are the friction circle/ellipse wrappers of :mod:`vehdyn.tires.combined`: their
params are ``[mu_x, mu_y, inner_code, inner params...]``; the inner model is evaluated by the
same dispatch and then limited. A code the
registry does not know is refused at set-up (:func:`vehdyn.tires.registry.check_kernel`); in a
compiled kernel it gives NaN forces.

Four wheels: :func:`pack_wheel_set` packs the front and rear axles' models (each wheel mounted
on its side) into ``(code, params)`` for :func:`tire_forces4`, which evaluates the four wheels
(fl, fr, rl, rr) in one call: all four Magic Formula tires in one SIMD pass
(:func:`vehdyn.tires.mf_kernels.mf_forces4`) when both axles carry ``.tir`` models, a loop with
the kernel inlined when all four carry the same small model (Dugoff, linear, brush), a loop
over the registered scalar kernels otherwise.
"""

from __future__ import annotations

import importlib
import math

import numpy as np
from numba import njit

from .._polymath import fast_atan
from ..errors import ParameterError
from . import mf_params as _P
from ._switch import code_switch
from .combined import ellipse_limit_scalar
from .mf_kernels import mf_forces4, pack_soa
from .registry import check_kernel, code_of, plain_entries
from .simd import LANES, contiguous_view

__all__ = [
    "tire_forces_kernel",
    "tire_forces_kernel_fast",
    "tire_forces_kernel_tan",
    "tire_forces4",
    "pack_wheel_set",
    "WHEELSET_LOOP",
    "WHEELSET_MF",
    "WHEELSET_ONE",
    "CODE_LINEAR",
    "CODE_DUGOFF",
    "CODE_MF87",
    "CODE_BRUSH",
    "CODE_BURCKHARDT",
    "CODE_MF",
    "CODE_CIRCLE",
    "CODE_ELLIPSE",
]

# model codes under their historical names (read from the registry)
CODE_LINEAR = code_of("linear")
CODE_DUGOFF = code_of("dugoff")
CODE_MF87 = code_of("mf87")
CODE_BRUSH = code_of("brush")
CODE_BURCKHARDT = code_of("burckhardt")
CODE_MF = code_of("tir")
CODE_CIRCLE = code_of("friction_circle")
CODE_ELLIPSE = code_of("friction_ellipse")

#: :func:`tire_forces4` code: a loop over the four wheels' scalar kernels.
WHEELSET_LOOP = 0
#: :func:`tire_forces4` code: four Magic Formula tires in one SIMD pass.
WHEELSET_MF = 1
#: :func:`tire_forces4` codes ``WHEELSET_ONE + model code``: all four wheels carry the same
#: small model (registry flag ``inline4``), evaluated by a loop with that kernel inlined.
WHEELSET_ONE = 16

_NAN = math.nan


def _resolve(entry, attr):
    """The registered kernel ``attr`` of ``entry``, compiled from the same Python function
    for inlining at numba-IR level into the dispatch (so that the caller's optimiser sees the
    whole model: no call across a compiled-function boundary, whose array arguments and
    returned tuple cost more than a small model itself). Not cached on its own: the callers
    cache the inlined code."""
    name = getattr(entry, attr)
    if name is None:
        return None
    kern = getattr(importlib.import_module(f"{__package__}.{entry.module}"), name)
    opts = {k: v for k, v in kern.targetoptions.items() if k in ("error_model", "fastmath")}
    return njit(inline="always", **opts)(kern.py_func)


@njit(inline="always")
def _nan3(code, p, fz, a, kappa, gamma, vx, mu):
    return _NAN, _NAN, _NAN


def _chain(name, items):
    """``f(code, p, fz, a, kappa, gamma, vx, mu)`` calling ``items[i][1]`` for the code
    ``items[i][0]`` (one flat switch, :func:`~vehdyn.tires._switch.code_switch`), NaN for
    other codes."""
    return code_switch(name, items, ("p", "fz", "a", "kappa", "gamma", "vx", "mu"), _nan3)


def _atan_entry(kern):
    """``kern`` entered with ``tan(alpha)``: ``alpha = atan(tan_alpha)`` (polynomial atan)."""
    @njit(inline="always")
    def _entry(p, fz, ta, kappa, gamma, vx, mu):
        return kern(p, fz, fast_atan(ta), kappa, gamma, vx, mu)
    return _entry


_PLAIN = plain_entries()
_INLINE4 = tuple(e for e in _PLAIN if e.inline4)
# exact kernels (alpha entry), polynomial-math kernels where registered, tan(alpha) entries
_EXACT = _chain("exact_kernel", [(e.code, _resolve(e, "kernel")) for e in _PLAIN])
_FAST = _chain("fast_kernel", [(e.code, _resolve(e, "kernel_fast") or _resolve(e, "kernel"))
                               for e in _PLAIN])
_TAN = _chain("tan_kernel", [(e.code, _resolve(e, "kernel_tan")
                              or _atan_entry(_resolve(e, "kernel_fast") or _resolve(e, "kernel")))
                             for e in _PLAIN])


@njit(inline="always")
def _zero_or_nan(fz):
    """The forces of a wheel that is not on the ground: zeros, NaN for a NaN load."""
    v = 0.0 if fz <= 0.0 else _NAN
    return v, v, v


@njit(cache=True, error_model="numpy")
def tire_forces_kernel(code, p, fz, alpha, kappa, gamma, vx, mu_scale):
    """Forces ``(fx, fy, mz)`` [N, N, N m] of the model ``code`` with packed params ``p``
    (exact kernels: libm transcendentals).

    A plain model gets ``p`` itself (no slice: a slice is a new array reference, an atomic
    reference-count update per call); only the friction-limit wrappers take a view of their
    inner model's params."""
    if not fz > 0.0:
        return _zero_or_nan(fz)
    if code == CODE_CIRCLE or code == CODE_ELLIPSE:
        q = contiguous_view(p, 3, p.shape[0] - 3)
        fx, fy, mz = _EXACT(int(p[2]), q, fz, alpha, kappa, gamma, vx, mu_scale)
        return ellipse_limit_scalar(fx, fy, mz, p[0] * mu_scale * fz, p[1] * mu_scale * fz)
    return _EXACT(code, p, fz, alpha, kappa, gamma, vx, mu_scale)


@njit(cache=True, error_model="numpy", inline="always")
def tire_forces_kernel_fast(code, p, fz, alpha, kappa, gamma, vx, mu_scale):
    """:func:`tire_forces_kernel` with the polynomial-math build of the models that register
    one (MF87, Magic Formula): no libm call, for compiled loops."""
    if not fz > 0.0:
        return _zero_or_nan(fz)
    if code == CODE_CIRCLE or code == CODE_ELLIPSE:
        q = contiguous_view(p, 3, p.shape[0] - 3)
        fx, fy, mz = _FAST(int(p[2]), q, fz, alpha, kappa, gamma, vx, mu_scale)
        return ellipse_limit_scalar(fx, fy, mz, p[0] * mu_scale * fz, p[1] * mu_scale * fz)
    return _FAST(code, p, fz, alpha, kappa, gamma, vx, mu_scale)


@njit(cache=True, error_model="numpy")
def tire_forces_kernel_tan(code, p, fz, tan_alpha, kappa, gamma, vx, mu_scale):
    """:func:`tire_forces_kernel_fast` entered with ``tan(alpha)``: Dugoff and brush use it
    directly, the other models take ``alpha = atan(tan_alpha)`` (polynomial atan)."""
    if not fz > 0.0:
        return _zero_or_nan(fz)
    if code == CODE_CIRCLE or code == CODE_ELLIPSE:
        q = contiguous_view(p, 3, p.shape[0] - 3)
        fx, fy, mz = _TAN(int(p[2]), q, fz, tan_alpha, kappa, gamma, vx, mu_scale)
        return ellipse_limit_scalar(fx, fy, mz, p[0] * mu_scale * fz, p[1] * mu_scale * fz)
    return _TAN(code, p, fz, tan_alpha, kappa, gamma, vx, mu_scale)


# -- four wheels ---------------------------------------------------------------------------
def _one_model_loop(kern):
    """The four wheels through the single (inlined) tan-entry kernel ``kern``."""
    @njit(inline="always")
    def _loop(params, fz, ta, kappa, gamma, vx, mu, fx, fy, mz):
        for i in range(LANES):
            q = contiguous_view(params, int(params[3 * i + 1]), int(params[3 * i + 2]))
            f = fz[i]
            if f > 0.0:
                fx[i], fy[i], mz[i] = kern(q, f, ta[i], kappa[i], gamma[i], vx[i], mu[i])
            else:
                fx[i], fy[i], mz[i] = _zero_or_nan(f)
    return _loop


@njit(inline="always")
def _generic_loop(code, params, fz, ta, kappa, gamma, vx, mu, fx, fy, mz):
    """The four wheels, each through the registry's dispatch (any wheel-set code)."""
    for i in range(LANES):
        c = int(params[3 * i])
        q = contiguous_view(params, int(params[3 * i + 1]), int(params[3 * i + 2]))
        fx[i], fy[i], mz[i] = tire_forces_kernel_tan(c, q, fz[i], ta[i], kappa[i], gamma[i],
                                                     vx[i], mu[i])


#: The parameters of a four-wheel loop after its code.
WHEEL_LOOP_PARAMS = ("params", "fz", "ta", "kappa", "gamma", "vx", "mu", "fx", "fy", "mz")


def _loop_chain(items):
    """``f(code, params, ...)`` running the loop of ``items[i][1]`` for wheel-set code
    ``items[i][0]``; the generic per-wheel loop for any other code."""
    return code_switch("wheel_set_loops", items, WHEEL_LOOP_PARAMS, _generic_loop,
                       returns=False)


_LOOPS = _loop_chain([(WHEELSET_ONE + e.code,
                       _one_model_loop(_resolve(e, "kernel_tan")
                                       or _atan_entry(_resolve(e, "kernel"))))
                      for e in _INLINE4])


_WHEEL_SIDES = ("left", "right", "left", "right")  # fl, fr, rl, rr


def _mounted(model, side, field):
    if not hasattr(model, "kernel"):
        raise ParameterError(field, model, "a vehdyn.tires.TireModel")
    mount = getattr(model, "mounted", None)
    return mount(side) if mount is not None else model


def pack_wheel_set(front_model, rear_model) -> tuple[int, np.ndarray]:
    """Pack the four wheels of a car for :func:`tire_forces4`.

    The wheels are fl, fr, rl, rr (left wheels first on each axle); each wheel's model is
    mounted on its side (a Magic Formula file whose TYRESIDE names the other side is
    mirrored; symmetric models are used as they are).

    Returns
    -------
    (code, params) : (int, ndarray)
        ``WHEELSET_MF`` and the struct-of-arrays block of the four packed Magic Formula
        vectors when both axles carry Magic Formula (``.tir``) models; otherwise ``[code_i,
        offset_i, length_i for the 4 wheels, the wheels' params...]`` with the code
        ``WHEELSET_ONE + model code`` when all four wheels carry the same small model (a loop
        with its kernel inlined), ``WHEELSET_LOOP`` for any other set (mixed models front and
        rear included: one kernel call per wheel). Raises ParameterError for a model whose
        kernel code the registry does not know.
    """
    wheels = [_mounted(m, s, f"{axle}_model")
              for m, s, axle in zip((front_model, front_model, rear_model, rear_model),
                                    _WHEEL_SIDES, ("front", "front", "rear", "rear"))]
    kernels = []
    for w, name in zip(wheels, ("fl", "fr", "rl", "rr")):
        code, params = w.kernel()
        kernels.append(check_kernel(code, params, f"tire_{name}"))
    if all(c == CODE_MF and p.size == _P.N_PACKED for c, p in kernels):
        return WHEELSET_MF, pack_soa([p for _, p in kernels])
    codes = {c for c, _ in kernels}
    same = codes.pop() if len(codes) == 1 else None
    header = np.empty(3 * LANES)
    chunks = []
    offset = header.size
    for i, (c, p) in enumerate(kernels):
        header[3 * i: 3 * i + 3] = (c, offset, p.size)
        chunks.append(p)
        offset += p.size
    packed = np.concatenate([header, *chunks]).astype(np.float64)
    if same is not None and any(e.code == same for e in _INLINE4):
        return WHEELSET_ONE + same, packed
    return WHEELSET_LOOP, packed


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def tire_forces4(code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
    """Forces of the four wheels fl, fr, rl, rr packed by :func:`pack_wheel_set`.

    ``params`` the packed array or its data pointer (``CPointer(float64)``, valid while the
    array lives; a compiled step loop passes pointers to avoid reference counting); inlined
    at numba-IR level into the caller.

    Inputs are 1-d float64 arrays of length 4: load [N], ``tan(alpha)`` (the transient lateral
    slip; Dugoff and brush use it directly, the others take ``alpha = atan(tan_alpha)``),
    longitudinal slip [-], inclination (ISO-W, of each wheel as mounted) [rad], wheel-frame
    forward speed [m/s], road adhesion factor [-]. ``fx``, ``fy``, ``mz`` (length 4) receive
    the forces in each wheel's ISO-W frame. A wheel with ``fz <= 0`` gives zeros. No
    allocation; the Magic Formula set runs in one SIMD pass with polynomial math."""
    if code == WHEELSET_MF:
        mf_forces4(params, 0, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
        for i in range(LANES):
            if not fz[i] > 0.0:
                fx[i], fy[i], mz[i] = _zero_or_nan(fz[i])
        return
    _LOOPS(code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
