"""A compiled switch over integer model codes, built from the tire registry at import.

:func:`code_switch` makes one function ``f(code, *args)`` whose body is a flat ``if/elif``
over the codes, each branch calling its case (an ``inline="always"`` numba function) and a
fallback for any other code. numba inlines each case once. The chain of closures this
replaces (each link calling the next) was inlined recursively: for the five small models,
numba copied and re-typed the links 15 times, about half of the full-vehicle loop's first
compile.
"""

from __future__ import annotations

from numba import njit

__all__ = ["code_switch"]


def code_switch(name, cases, params, fallback, *, returns=True):
    """The switch ``name(code, *params)`` over ``cases``, compiled for inlining.

    Parameters
    ----------
    name : str
        The function's name (shown in numba's messages).
    cases : sequence of (int, function)
        ``(code, case)``: ``case(*params)`` is called (its value returned when ``returns``)
        when ``code`` equals the integer; the codes must be distinct.
    params : sequence of str
        The parameter names after ``code``.
    fallback : function
        Called as ``fallback(code, *params)`` for any other code.
    returns : bool
        Whether the cases and the fallback return a value.

    Returns
    -------
    numba dispatcher
        ``njit(inline="always")`` of the generated function.
    """
    codes = [int(c) for c, _ in cases]
    if len(set(codes)) != len(codes):
        raise ValueError(f"code_switch {name}: duplicate codes {codes}")
    bad = [p for p in params if not p.isidentifier() or p == "code"]
    if bad:
        raise ValueError(f"code_switch {name}: invalid parameter names {bad}")
    ret = "return " if returns else ""
    args = ", ".join(params)
    lines = [f"def {name}(code, {args}):"]
    ns = {"_fallback": fallback, "__name__": __name__}
    for k, (c, fn) in enumerate(zip(codes, (f for _, f in cases))):
        ns[f"_case{k}"] = fn
        lines.append(f"    {'if' if k == 0 else 'elif'} code == {c}:")
        lines.append(f"        {ret}_case{k}({args})")
    if codes:
        lines.append("    else:")
        lines.append(f"        {ret}_fallback(code, {args})")
    else:
        lines.append(f"    {ret}_fallback(code, {args})")
    exec(compile("\n".join(lines) + "\n", f"<vehdyn code_switch {name}>", "exec"), ns)
    return njit(inline="always")(ns[name])
