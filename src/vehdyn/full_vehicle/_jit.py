"""Compilation flags of the full vehicle's compiled code (one place for the loop and the small
physics functions it calls).

:data:`FAST` are the fast-math flags of the hot code: no "nnan"/"ninf", so NaN and infinity
stay detectable; no "reassoc" (it reorders sums). "contract" (fused multiply-add) and "arcp"
(1/m hoisted out of the step loop) make the result depend on the context the code is
optimised in: the same source inlined into two callers may round differently in the last bit.
The step loop is therefore compiled once, into one C entry point that every run calls
(:mod:`vehdyn.full_vehicle.loop`), so that a run gives the same bits alone, in a batch, in
this process or in one that loaded numba's cache (a Dask worker).

:data:`fast_inline` compiles a small function of scalars (the named equations of
:mod:`~vehdyn.full_vehicle.physics`, :mod:`~vehdyn.full_vehicle.corner`,
:mod:`~vehdyn.full_vehicle.body`) on its own, with these flags and numpy's error model, and
marks it for LLVM to inline into every caller (``forceinline``): the loop runs it inlined,
as fast as numba's IR-level inlining made it, without numba copying and re-typing its body at
every call site (that copying was about half of the first run's compile time).
"""

from __future__ import annotations

from numba import njit

__all__ = ["FAST", "fast_inline"]

FAST = {"arcp", "nsz", "contract"}

fast_inline = njit(cache=True, error_model="numpy", fastmath=FAST, forceinline=True)
