"""The four tires of the full vehicle as one set, and the compiled path that evaluates it.

:func:`pack_tire_set` packs a vehicle's front and rear tire models with
:func:`vehdyn.tires.kernels.pack_wheel_set` (each wheel's model mounted on its side: a Magic
Formula file whose TYRESIDE names the other side is mirrored) and adds the *family* of the set,
which selects at compile time the code that evaluates the four wheels
(:func:`tire_set_forces` is resolved on the family's literal value):

- ``FAMILY_PLAIN``: the same small model (Dugoff, linear, brush) on all wheels, its kernel
  inlined in a loop over the wheels;
- ``FAMILY_MF``: Magic Formula property files on all wheels, one vectorised pass over the four;
- ``FAMILY_GENERIC``: anything else (mixed models, MF87, Burckhardt, friction-limit wrappers)
  through the tire registry's dispatch.

The step loop is compiled (and cached) once per family the user runs, so a car on Dugoff tires
never compiles the Magic Formula. The equations are the tire models' own in every case.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.core.errors import TypingError
from numba.extending import overload

from ..tires import from_spec
from ..tires._switch import code_switch
from ..tires.kernels import (
    _INLINE4,
    LANES,
    WHEEL_LOOP_PARAMS,
    WHEELSET_MF,
    WHEELSET_ONE,
    _atan_entry,
    _one_model_loop,
    _resolve,
    pack_wheel_set,
    tire_forces4,
)
from ..tires.mf_kernels import mf_forces4
from ._jit import FAST

__all__ = ["FAMILY_PLAIN", "FAMILY_MF", "FAMILY_GENERIC", "pack_tire_set", "tire_set_forces"]

#: The same small model (Dugoff, linear, brush) on all four wheels, inlined.
FAMILY_PLAIN = 0
#: Magic Formula property files on all four wheels (one vectorised pass).
FAMILY_MF = 1
#: Any set of the tire registry's models, through its compiled dispatch.
FAMILY_GENERIC = 2

_PLAIN_CODES = tuple(WHEELSET_ONE + e.code for e in _INLINE4)


def pack_tire_set(vehicle) -> tuple[int, int, np.ndarray]:
    """``(family, code, params)`` of the vehicle's four tires (fl, fr, rl, rr): the wheel-set
    code and packed parameters of :func:`vehdyn.tires.kernels.pack_wheel_set` and the family
    of compiled code that evaluates them."""
    code, params = pack_wheel_set(from_spec(vehicle.front.tire), from_spec(vehicle.rear.tire))
    if code == WHEELSET_MF:
        fam = FAMILY_MF
    elif code in _PLAIN_CODES:
        fam = FAMILY_PLAIN
    else:
        fam = FAMILY_GENERIC
    return fam, int(code), np.ascontiguousarray(params, dtype=np.float64)


@njit(inline="always")
def _nan_set(code, params, fz, ta, kappa, gamma, vx, mu, fx, fy, mz):
    for i in range(LANES):
        fx[i] = fy[i] = mz[i] = math.nan


def _plain_chain(items):
    """The one-model loops of the plain family, chosen by the wheel-set code (one flat
    switch); NaN forces for a code outside the family (never packed so)."""
    return code_switch("plain_tire_set", items, WHEEL_LOOP_PARAMS, _nan_set, returns=False)


_PLAIN_SET = _plain_chain([(WHEELSET_ONE + e.code,
                            _one_model_loop(_resolve(e, "kernel_tan")
                                            or _atan_entry(_resolve(e, "kernel"))))
                           for e in _INLINE4])


@njit(inline="always")
def _mf_set(params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
    mf_forces4(params, 0, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
    for i in range(LANES):
        if not fz[i] > 0.0:
            fx[i] = 0.0 if fz[i] <= 0.0 else math.nan
            fy[i] = fx[i]
            mz[i] = fx[i]


def tire_set_forces(family, code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
    """Forces ``fx, fy, mz`` (written into the length-4 arrays) of the four tires at their
    loads ``fz`` [N], transient slips ``tan_alpha`` and ``kappa``, inclination angles
    ``gamma`` [rad, ISO-W], wheel-frame speeds ``vx`` [m/s] and road adhesion factors ``mu``;
    ``params`` the packed set (:func:`pack_tire_set`, an array or its data pointer).

    In Python this evaluates :func:`vehdyn.tires.kernels.tire_forces4`; in compiled code the
    implementation is chosen at compile time by the literal value of ``family``."""
    tire_forces4(code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)


# The family's implementation is compiled on its own (once per family; inlined at numba's IR
# level, numba copied and re-typed it five times in typing the loop, about a quarter of the
# first compile) and inlined by LLVM (forceinline).
@overload(tire_set_forces, jit_options={"forceinline": True, "error_model": "numpy",
                                        "fastmath": FAST})
def _tire_set_forces_overload(family, code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy,
                              mz):
    if not isinstance(family, types.IntegerLiteral):
        raise TypingError("tire_set_forces: the tire family must be a compile-time literal")
    fam = family.literal_value
    if fam == FAMILY_PLAIN:
        def impl(family, code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
            _PLAIN_SET(code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
        return impl
    if fam == FAMILY_MF:
        def impl(family, code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
            _mf_set(params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
        return impl

    def impl(family, code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz):
        tire_forces4(code, params, fz, tan_alpha, kappa, gamma, vx, mu, fx, fy, mz)
    return impl
