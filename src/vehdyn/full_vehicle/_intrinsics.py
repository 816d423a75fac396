"""Low-level compiled helpers of the full vehicle's step loop (LLVM intrinsics).

These change how an operation is compiled, never what it computes: a vector square root of four
values bit for bit equal to four scalar ones, and the bit pattern of a float for a NaN test that
no fast-math flag can fold away.
"""

from __future__ import annotations

from llvmlite import ir as llvm_ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["smooth_sign4", "float_bits", "all_finite", "data_pointer", "pointer_offset", "call_c"]

_EXP_MASK = 0x7FF0000000000000


@intrinsic
def smooth_sign4(typingctx, x0, x1, x2, x3, eps):
    """:func:`~vehdyn.full_vehicle.physics.smooth_sign` of four values in one vector square
    root and one vector division (``<4 x double>``: a single AVX instruction each), the same
    IEEE operations as the scalar function, hence the same results bit for bit. (numba
    compiles with LLVM's SLP vectoriser off, so four scalar calls side by side stay four.)"""
    f64 = types.float64
    if not all(isinstance(a, types.Float) for a in (x0, x1, x2, x3, eps)):
        return None

    def codegen(context, builder, signature, args):
        dbl = llvm_ir.DoubleType()
        vt = llvm_ir.VectorType(dbl, 4)
        i32 = llvm_ir.IntType(32)
        v = llvm_ir.Constant(vt, llvm_ir.Undefined)
        for i in range(4):
            v = builder.insert_element(v, args[i], llvm_ir.Constant(i32, i))
        e2 = builder.fmul(args[4], args[4])
        ev = llvm_ir.Constant(vt, llvm_ir.Undefined)
        for i in range(4):
            ev = builder.insert_element(ev, e2, llvm_ir.Constant(i32, i))
        sq = builder.fadd(builder.fmul(v, v), ev)
        sqrt_v4 = cgutils.get_or_insert_function(builder.module,
                                                 llvm_ir.FunctionType(vt, [vt]),
                                                 "llvm.sqrt.v4f64")
        root = builder.call(sqrt_v4, [sq])
        q = builder.fdiv(v, root)
        parts = [builder.extract_element(q, llvm_ir.Constant(i32, i)) for i in range(4)]
        return context.make_tuple(builder, signature.return_type, parts)

    return types.UniTuple(f64, 4)(f64, f64, f64, f64, f64), codegen


@intrinsic
def data_pointer(typingctx, arr):
    """The data pointer of the C-contiguous array ``arr`` as a ``CPointer`` of its dtype.

    The step loop indexes the arrays it reads at every step (road rows, friction map, tire
    parameters) through such pointers: numba emits a call to ``NRT_incref``/``NRT_decref``
    whenever an array variable is bound or passed to a compiled function, and each call spills
    every live floating-point register around it; pointers carry no reference count. Valid
    only while ``arr`` is alive (the duration of the call that made it); C layout only."""
    if not isinstance(arr, types.Array) or arr.layout != "C":
        return None

    def codegen(context, builder, signature, args):
        return context.make_array(arr)(context, builder, value=args[0]).data

    return types.CPointer(arr.dtype)(arr), codegen


@intrinsic
def pointer_offset(typingctx, ptr, n):
    """The pointer ``ptr + n`` (``n`` elements further), as C's pointer arithmetic."""
    if not isinstance(ptr, types.CPointer) or not isinstance(n, types.Integer):
        return None

    def codegen(context, builder, signature, args):
        return builder.gep(args[0], [args[1]])

    return ptr(ptr, n), codegen


@intrinsic
def float_bits(typingctx, x):
    """The IEEE-754 bit pattern of the float64 ``x`` as an int64 (a bit cast)."""
    if not isinstance(x, types.Float) or x.bitwidth != 64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.int64))

    return types.int64(x), codegen


@njit(cache=True, error_model="numpy", inline="always")
def all_finite(s, n):
    """True if none of the first ``n`` values of ``s`` is a NaN or an infinity, tested on the
    bit patterns (exponent all ones) with an OR over the values: integer operations that LLVM
    vectorises and that no fast-math flag of an inlining caller can fold away."""
    bad = 0
    for j in range(n):
        bad |= (float_bits(s[j]) & _EXP_MASK) == _EXP_MASK
    return bad == 0


def _c_arg_type(ty):
    """The C type an argument of :func:`call_c` is passed as: a pointer for arrays (their
    data), records (numba passes them by reference) and pointers, int64 for integers and
    booleans, double for floats; None for any other type."""
    if isinstance(ty, (types.Array, types.Record, types.CPointer)):
        return types.voidptr
    if isinstance(ty, (types.Integer, types.Boolean)):
        return types.int64
    if isinstance(ty, types.Float):
        return types.float64
    return None


@intrinsic
def call_c(typingctx, address, args):
    """Call the C function at ``address`` (a numba ``cfunc``'s ``address``) with the values
    of the tuple ``args`` and return its int64 result.

    Arrays are passed as their data pointer, records and pointers as ``void*``, integers and
    booleans as int64, floats as double: the ``cfunc``'s signature must list the same C types
    in the same order (``LOOP_SIGNATURE`` of :mod:`vehdyn.full_vehicle.loop` for the step
    loops). The callee is machine code of its own, linked into nothing: every caller, in any
    process, runs the same instructions."""
    if not isinstance(address, types.Integer) or not isinstance(args, types.BaseTuple):
        return None
    c_types = [_c_arg_type(t) for t in args.types]
    if any(c is None for c in c_types):
        return None

    def codegen(context, builder, signature, llargs):
        i64 = llvm_ir.IntType(64)
        i8p = llvm_ir.IntType(8).as_pointer()
        vals = []
        for k, (ty, cty) in enumerate(zip(args.types, c_types)):
            v = builder.extract_value(llargs[1], k)
            if isinstance(ty, types.Array):
                v = builder.bitcast(context.make_array(ty)(context, builder, value=v).data, i8p)
            elif cty == types.voidptr:
                v = builder.bitcast(v, i8p)
            elif isinstance(ty, types.Boolean):
                v = builder.zext(v, i64)
            elif isinstance(ty, types.Integer):
                if ty.bitwidth < 64:
                    v = builder.sext(v, i64) if ty.signed else builder.zext(v, i64)
            elif ty.bitwidth != 64:
                v = builder.fpext(v, llvm_ir.DoubleType())
            vals.append(v)
        fnty = llvm_ir.FunctionType(i64, [v.type for v in vals])
        fn = builder.inttoptr(llargs[0], fnty.as_pointer())
        return builder.call(fn, vals)

    return types.int64(address, args), codegen
