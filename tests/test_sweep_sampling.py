"""Sampled designs: a Monte Carlo mean against its expectation, the designs' marginals, the
Sobol estimators against the Ishigami function's closed-form indices."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

import vehdyn as vd
from vehdyn.full_vehicle import Scenario
from vehdyn.sweep import LogNormal, Normal, TruncatedNormal, Uniform, make_design
from vehdyn.sweep.sensitivity import first_order_given_data, saltelli_indices


def test_monte_carlo_mean_of_a_linear_metric_of_a_normal_factor():
    """A straight run from a normally distributed lateral start y0 ~ N(0.5 m, 0.2 m): the
    final lateral position is y0 (the symmetric car keeps its line), so its Monte Carlo mean
    lies within 3.5 standard errors of 0.5 m and its spread matches 0.2 m (chi-square 99.9 %
    bounds); every run carries its own sample."""
    base = Scenario(vehicle="thesis-sedan", duration=0.5, speed=20.0,
                    integrator="semi_implicit_euler")
    n = 400
    ds = vd.sweep.run(base, {"y0": Normal(0.5, 0.2)}, design="monte-carlo", n=n, seed=3,
                      metrics=["final:y", "peak:lateral_deviation"])
    y = ds["final:y"].values
    assert y.shape == (n,)
    np.testing.assert_allclose(y, ds["y0"].values, rtol=0, atol=1e-9)
    assert abs(y.mean() - 0.5) < 3.5 * 0.2 / math.sqrt(n)
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], n - 1)
    assert lo < (n - 1) * y.var(ddof=1) / 0.2**2 < hi
    # measured from the start line, the deviation stays zero
    assert float(ds["peak:lateral_deviation"].max()) < 1e-9
    # the same seed gives the same design, another seed another one
    again = vd.sweep.make_design({"y0": Normal(0.5, 0.2)}, "monte-carlo", n, 3)
    np.testing.assert_array_equal(again.values["y0"], ds["y0"].values)
    other = vd.sweep.make_design({"y0": Normal(0.5, 0.2)}, "monte-carlo", n, 4)
    assert not np.array_equal(other.values["y0"], again.values["y0"])


@pytest.mark.parametrize("kind", ["monte-carlo", "lhs", "sobol"])
def test_sampled_designs_follow_their_distributions(kind):
    """Kolmogorov-Smirnov of each factor's sample against its distribution (p > 0.001) and,
    for the Latin hypercube, one sample in each of n equal-probability strata."""
    n = 512
    dists = {"a": Normal(2.0, 0.5), "b": Uniform(-1.0, 3.0), "c": LogNormal(5.0, 1.0),
             "d": TruncatedNormal(0.0, 1.0, -0.5, 2.0)}
    d = make_design(dists, kind, n, seed=11)
    ref = {"a": stats.norm(2.0, 0.5), "b": stats.uniform(-1.0, 4.0),
           "c": stats.lognorm(s=math.sqrt(math.log1p(0.04)),
                              scale=5.0 * math.exp(-0.5 * math.log1p(0.04))),
           "d": stats.truncnorm(-0.5, 2.0)}
    for k, dist in ref.items():
        x = d.values[k]
        assert stats.kstest(x, dist.cdf).pvalue > 1e-3, k
        if kind == "lhs":
            strata = np.floor(dist.cdf(x) * n).astype(int)
            assert np.array_equal(np.sort(strata), np.arange(n))
    assert np.all((d.values["d"] >= -0.5) & (d.values["d"] <= 2.0))
    assert d.values["c"].mean() == pytest.approx(5.0, rel=0.05)


def test_levels_are_crossed_with_the_samples():
    """A list factor in a sampled design: every sample runs at every level (common random
    numbers), dims (run, level)."""
    d = make_design({"x": Uniform(0, 1), "steering": ["conventional", "afs-pid"]},
                    "monte-carlo", 5, 0)
    assert d.dims == {"run": 5, "steering": 2}
    assert list(d.values["steering"][:4]) == ["conventional", "afs-pid"] * 2
    np.testing.assert_array_equal(d.values["x"][0::2], d.values["x"][1::2])


def _ishigami(x1, x2, x3, a=7.0, b=0.1):
    return np.sin(x1) + a * np.sin(x2) ** 2 + b * x3**4 * np.sin(x1)


def test_saltelli_estimators_on_the_ishigami_function():
    """Ishigami (a = 7, b = 0.1, X_i ~ U(-pi, pi)): closed-form S1 = (0.3139, 0.4424, 0),
    ST = (0.5576, 0.4424, 0.2437) (Saltelli et al., Global Sensitivity Analysis: The Primer,
    2008, sec. 4.2); 4096 base points of the design give them within 0.03."""
    a, b = 7.0, 0.1
    v = a**2 / 8 + b * math.pi**4 / 5 + b**2 * math.pi**8 / 18 + 0.5
    v1 = 0.5 * (1 + b * math.pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * math.pi**8 * (1 / 18 - 1 / 50)
    s1_exact = np.array([v1 / v, v2 / v, 0.0])
    st_exact = np.array([(v1 + v13) / v, v2 / v, v13 / v])
    n = 4096
    u = Uniform(-math.pi, math.pi)
    d = make_design({"x1": u, "x2": u, "x3": u}, "saltelli", n, seed=5)
    y = _ishigami(d.values["x1"], d.values["x2"], d.values["x3"])
    blocks = d.blocks
    fab = np.vstack([y[blocks == 2 + i] for i in range(3)])
    s1, st, c1, ct = saltelli_indices(y[blocks == 0], y[blocks == 1], fab, bootstrap=50)
    np.testing.assert_allclose(s1, s1_exact, atol=0.03)
    np.testing.assert_allclose(st, st_exact, atol=0.03)
    assert np.all(c1 > 0) and np.all(c1 < 0.1) and np.all(ct < 0.1)
    # the given-data estimator from a plain Monte Carlo sample, first order only
    m = make_design({"x1": u, "x2": u, "x3": u}, "monte-carlo", 20000, seed=6)
    y = _ishigami(m.values["x1"], m.values["x2"], m.values["x3"])
    got = [first_order_given_data(m.values[k], y) for k in ("x1", "x2", "x3")]
    np.testing.assert_allclose(got, s1_exact, atol=0.03)


def test_grid_main_effects_of_an_additive_function_are_its_variance_shares():
    """On a full grid y = 2 u + w the first-order indices are the variance shares
    4 var(u) / (4 var(u) + var(w)) exactly (an additive function, equal weights)."""
    import xarray as xr

    from vehdyn.sweep import sobol_indices

    u = np.array([0.0, 1.0, 2.0])
    w = np.array([0.0, 3.0])
    y = 2 * u[:, None] + w[None, :]
    ds = xr.Dataset({"m": (("u", "w"), y), "status": (("u", "w"), np.zeros((3, 2), int))},
                    coords={"u": u, "w": w}, attrs={"design": "grid"})
    si = sobol_indices(ds, "m").set_index("factor")["S1"]
    vu, vw = 4 * u.var(), w.var()
    assert si["u"] == pytest.approx(vu / (vu + vw), rel=1e-12)
    assert si["w"] == pytest.approx(vw / (vu + vw), rel=1e-12)
