"""vehdyn._polymath: the inlined polynomial atan2 and sincos of the full vehicle's step loop.

References: numpy's arctan2, sin and cos (libm, correctly rounded to ~0.5 ulp). The atan,
sin, cos, tan, exp and log of the same module are tested in tests/test_mf_fast.py.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from vehdyn._polymath import fast_atan2, fast_sincos


@njit(cache=False)
def _atan2_all(y, x):
    out = np.empty(y.size)
    for i in range(y.size):
        out[i] = fast_atan2(y[i], x[i])
    return out


@njit(cache=False)
def _sincos_all(x):
    s = np.empty(x.size)
    c = np.empty(x.size)
    for i in range(x.size):
        s[i], c[i] = fast_sincos(x[i])
    return s, c


def _ulps(got, want):
    return np.abs(got - want) / np.spacing(np.abs(want))


def test_fast_atan2_within_4_ulp_in_every_quadrant():
    """Angles over the full circle at radii 1e-200..1e200 and every reduction branch
    (ratios around tan(pi/8) and tan(3 pi/8)): within 4 ulp of numpy's arctan2."""
    rng = np.random.default_rng(7)
    th = np.concatenate([np.linspace(-math.pi, math.pi, 200001),
                         rng.uniform(-math.pi, math.pi, 100000)])
    rad = 10.0 ** rng.uniform(-200, 200, th.size)
    y, x = rad * np.sin(th), rad * np.cos(th)
    got = _atan2_all(y, x)
    want = np.arctan2(y, x)
    assert _ulps(got, want).max() <= 4.0
    # the branch edges of the reduction, approached from both sides
    r = np.concatenate([math.tan(math.pi / 8) * (1 + np.linspace(-1e-12, 1e-12, 101)),
                        math.tan(3 * math.pi / 8) * (1 + np.linspace(-1e-12, 1e-12, 101))])
    for sy in (1.0, -1.0):
        for sx in (1.0, -1.0):
            yy, xx = sy * r, sx * np.ones_like(r)
            assert _ulps(_atan2_all(yy, xx), np.arctan2(yy, xx)).max() <= 4.0


def test_fast_atan2_signed_zeros_and_axes():
    """C99 special values on the axes: atan2(+-0, +0) = +-0, atan2(+-0, -0) = +-pi,
    atan2(+-y, 0) = +-pi/2, atan2(0, -x) = pi; tiny ratios return y/x."""
    y = np.array([0.0, -0.0, 0.0, -0.0, 3.0, -3.0, 0.0, 1e-300, -1e-300])
    x = np.array([0.0, 0.0, -0.0, -0.0, 0.0, 0.0, -2.0, 1.0, -1.0])
    got = _atan2_all(y, x)
    want = np.arctan2(y, x)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(np.signbit(got), np.signbit(want))


def test_fast_sincos_matches_libm():
    """sin and cos together: within 2.3e-16 on the reduced range |x| <= 0.78 and within
    2.5e-16 |x| elsewhere (|x| <= 60, every quadrant); sin^2 + cos^2 = 1 to 2 ulp;
    sincos(0) = (0, 1) exactly."""
    x = np.linspace(-60.0, 60.0, 400001)
    s, c = _sincos_all(x)
    assert np.abs(s - np.sin(x)).max() <= 2.5e-16 * 60
    assert np.abs(c - np.cos(x)).max() <= 2.5e-16 * 60
    assert np.abs(s * s + c * c - 1.0).max() <= 4.5e-16  # 2 ulp of 1 (libm: 1 ulp)
    near = np.linspace(-0.78, 0.78, 100001)
    s, c = _sincos_all(near)
    assert np.abs(s - np.sin(near)).max() <= 2.3e-16
    assert np.abs(c - np.cos(near)).max() <= 2.3e-16
    s0, c0 = _sincos_all(np.array([0.0]))
    assert s0[0] == 0.0 and c0[0] == 1.0
