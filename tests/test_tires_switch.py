"""The flat switch over model codes (vehdyn.tires._switch.code_switch) that the tire
dispatch and the full vehicle's tire set are built with."""

import math

import numpy as np
import pytest
from numba import njit

from vehdyn.tires._switch import code_switch


@njit(inline="always")
def _twice(x, y):
    return 2.0 * x + y


@njit(inline="always")
def _square(x, y):
    return x * x + y


@njit(inline="always")
def _nan(code, x, y):
    return math.nan


_SW = code_switch("demo_switch", [(3, _twice), (7, _square)], ("x", "y"), _nan)


@njit
def _call(code, x, y):
    return _SW(code, x, y)


@njit(inline="always")
def _fill(out, v):
    out[0] = v


@njit(inline="always")
def _fill_other(code, out, v):
    out[0] = -code


_SW_NR = code_switch("demo_fill", [(1, _fill)], ("out", "v"), _fill_other, returns=False)


@njit
def _call_nr(code, out, v):
    _SW_NR(code, out, v)


def test_each_code_reaches_its_case_and_any_other_the_fallback():
    assert _call(3, 1.5, 0.25) == 2.0 * 1.5 + 0.25
    assert _call(7, 1.5, 0.25) == 1.5 * 1.5 + 0.25
    assert math.isnan(_call(5, 1.5, 0.25))
    out = np.zeros(1)
    _call_nr(1, out, 4.0)
    assert out[0] == 4.0
    _call_nr(9, out, 4.0)
    assert out[0] == -9.0


def test_a_switch_without_cases_is_its_fallback():
    sw = code_switch("empty_switch", [], ("x", "y"), _nan)

    @njit
    def call(code, x, y):
        return sw(code, x, y)

    assert math.isnan(call(3, 1.0, 2.0))


def test_duplicate_codes_and_bad_parameter_names_are_refused():
    with pytest.raises(ValueError, match="duplicate codes"):
        code_switch("dup", [(1, _twice), (1, _square)], ("x", "y"), _nan)
    with pytest.raises(ValueError, match="invalid parameter names"):
        code_switch("bad", [(1, _twice)], ("x", "code"), _nan)
    with pytest.raises(ValueError, match="invalid parameter names"):
        code_switch("bad2", [(1, _twice)], ("x y",), _nan)
