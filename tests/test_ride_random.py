"""Random response: ME 513 CH 7 Part 2 Example 7.1 and Part 2b Example 7.2, closed-form
integrals (Newland, Åström) against the Lyapunov equation, and the quarter car on ISO roads."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from vehdyn import ParameterError
from vehdyn.ride import BodyBounce, FullCar7, QuarterCar
from vehdyn.ride.random import (
    astrom_integral,
    lyapunov_integral,
    mean_square_from_psd,
    newland_integral,
    response_psd,
    state_space_white_noise_covariance,
    white_noise_mean_square,
)
from vehdyn.road import RoadPSD, iso8608_psd, iso8608_velocity_psd

SALOON = dict(sprung_mass=320.0, unsprung_mass=46.0, ks=15000.0, cs=980.0, kt=145000.0)


@settings(max_examples=40, deadline=None)
@given(m=st.floats(0.5, 500), c=st.floats(1, 5000), k=st.floats(10, 1e6), s0=st.floats(1e-6, 10))
def test_example_7_1_mass_spring_damper_white_force(m, c, k, s0):
    """Slides Example 7.1: x of m x'' + c x' + k x = f(t) under white force of PSD S0 has
    E[x^2] = S0 I2 = pi S0/(k c) (Newland's I2 with B0 = 1, A0 = k, A1 = c, A2 = m); Åström's
    recursion and the Lyapunov equation give the same."""
    exact = math.pi * s0 / (k * c)
    assert s0 * newland_integral([1.0], [k, c, m]) == pytest.approx(exact, rel=1e-9)
    for method in ("lyapunov", "astrom", "newland"):
        assert white_noise_mean_square([1.0], [m, c, k], s0, method=method) == pytest.approx(
            exact, rel=1e-8)


def test_newland_i2_formula_of_the_slides():
    """Slides: I2 = pi (A0 B1^2 + A2 B0^2)/(A0 A1 A2)."""
    a0, a1, a2, b0, b1 = 3.0, 2.0, 5.0, 0.7, 1.3
    assert newland_integral([b0, b1], [a0, a1, a2]) == pytest.approx(
        math.pi * (a0 * b1**2 + a2 * b0**2) / (a0 * a1 * a2), rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(n=st.integers(1, 7), seed=st.integers(0, 10_000))
@example(n=7, seed=3370)  # found by a fresh-clone run: a 1e-9 integral
def test_closed_forms_agree_with_lyapunov_up_to_order_7(n, seed):
    """Newland's determinant formula (n <= 7), Åström's recursion and the Lyapunov route give
    the same integral of |H|^2 for random stable rational H of order n (to 1e-8 / 1e-7); a
    direct adaptive quadrature agrees to its own accuracy (0.1 %)."""
    rng = np.random.default_rng(seed)
    roots = []
    while len(roots) < n:
        if n - len(roots) >= 2 and rng.random() < 0.5:
            re, im = -rng.uniform(0.2, 3), rng.uniform(0.1, 4)
            roots += [complex(re, im), complex(re, -im)]
        else:
            roots.append(complex(-rng.uniform(0.2, 3), 0))
    den = np.real(np.poly(roots)) * rng.uniform(0.5, 2)
    num = rng.normal(size=int(rng.integers(1, n + 1)))
    ly = lyapunov_integral(num, den)
    assert astrom_integral(num, den) == pytest.approx(ly, rel=1e-8)
    assert newland_integral(num[::-1], den[::-1]) == pytest.approx(ly, rel=1e-7)

    def h2(w):
        s = 1j * w
        return abs(np.polyval(num, s) / np.polyval(den, s)) ** 2

    # relative accuracy only (quad's default absolute tolerance, 1.5e-8, exceeds the integral
    # of a small H: n=7, seed=3370 gives 1e-9, which it missed by 0.26 %)
    q = 2 * quad(h2, 0, np.inf, limit=400, epsabs=0.0, epsrel=1e-6)[0]
    assert q == pytest.approx(ly, rel=1e-3)  # adaptive quadrature of a sharp peak: 0.1 %


def test_closed_form_rejects_unstable_or_improper():
    """An unstable denominator or a numerator of degree >= the denominator's: ParameterError."""
    with pytest.raises(ParameterError):
        astrom_integral([1.0], [1.0, -1.0, 2.0])
    with pytest.raises(ParameterError):
        lyapunov_integral([1.0, 0.0], [1.0, 1.0])
    with pytest.raises(ParameterError):
        newland_integral([1.0] * 8, [1.0] * 9)


def test_quarter_car_three_rms_methods_agree():
    """The quarter car on an ISO 8608 road (w = 2: white road velocity, slides "Road Surface
    Velocity Input"): variances by frequency integration, by the closed-form integrals
    (Åström, Newland I4) and by the Lyapunov equation agree: the three exact methods to 1e-8,
    the quadrature (1e-3 to 1e4 Hz) within 1 %."""
    q = QuarterCar(**SALOON)
    gv = iso8608_velocity_psd("C", 20.0)
    assert gv == pytest.approx((2 * math.pi * 0.1) ** 2 * 256e-6 * 20.0)
    for out in ("sprung_acceleration", "suspension_travel", "tire_deflection",
                "dynamic_tire_force"):
        ly = q.white_velocity_variance(out, gv, method="lyapunov")
        for m in ("astrom", "newland"):
            assert q.white_velocity_variance(out, gv, method=m) == pytest.approx(ly, rel=1e-8)
        assert q.white_velocity_variance(out, gv, method="frequency") == pytest.approx(ly,
                                                                                    rel=0.01)


def test_quarter_car_response_psd_equals_h2_times_input():
    """Slides "Response of Linear Systems": S_y = |H|^2 S_x; per road displacement on the
    temporal road PSD equals per road velocity on the velocity PSD."""
    q = QuarterCar(**SALOON)
    f = np.geomspace(0.5, 50, 300)
    v = 25.0
    psd, g_in = q.response_psd(f, iso8608_psd("B", band=None), v, ["sprung_acceleration"])
    hv = q.frf(f, ["sprung_acceleration"])["sprung_acceleration"]
    gv = iso8608_velocity_psd("B", v)
    np.testing.assert_allclose(psd["sprung_acceleration"], response_psd(hv, gv), rtol=1e-9)
    np.testing.assert_allclose((2 * math.pi * f) ** 2 * g_in, gv, rtol=1e-12)


def test_example_7_2_single_dof_on_average_asphalt():
    """Slides Example 7.2: m 250 kg, k 16 kN/m, c 900 N s/m at 60 km/h on "average asphalt"
    as the example codes it (S(n0) = 105e-6 m^2/(rad/m), i.e. 2 pi 105e-6 m^3, n0 = 0.1, w = 2),
    0.1 to 20 Hz. The road velocity PSD is white, (2 pi n0)^2 S(n0) V; the suspension travel
    variance over all frequencies is the closed form Gv M/(4 c) (Newland I2 = pi M/c), which
    all methods reproduce; the band-limited sprung-acceleration rms equals the quadrature of
    the example's analytic |H_sma|^2 Gv."""
    car = BodyBounce(mass=250, ks=16000, c=900)
    v = 60 / 3.6
    s_n0 = 2 * math.pi * 105e-6
    road = RoadPSD.power_law(s_n0, 2.0, band=None)
    f = np.geomspace(0.1, 20, 200)
    g_d = road.temporal(f, v)
    g_v = (2 * math.pi * f) ** 2 * g_d
    # the example's "PSDd(i) = Sfo*(f(i)/fo)^(-ww)" with Sfo = Sno/V and fo = n0 V
    np.testing.assert_allclose(g_d, (s_n0 / v) * (f / (0.1 * v)) ** -2, rtol=1e-12)
    gv = (2 * math.pi * 0.1) ** 2 * s_n0 * v
    np.testing.assert_allclose(g_v, gv, rtol=1e-12)
    closed = gv * 250 / (4 * 900)
    for m in ("lyapunov", "astrom", "newland", "frequency"):
        assert car.white_velocity_variance("suspension_travel", gv, method=m) == pytest.approx(
            closed, rel=0.01)
    # acceleration: the damper feeds white road velocity straight through -> infinite variance
    with pytest.raises(ParameterError):
        car.white_velocity_variance("sprung_acceleration", gv)
    ff = np.geomspace(0.1, 20, 20001)
    psd, _ = car.response_psd(ff, road, v, ["sprung_acceleration"])
    ms = mean_square_from_psd(ff, psd["sprung_acceleration"])

    def h2(fr):
        w = 2 * math.pi * fr
        return w**2 * (16000**2 + (900 * w) ** 2) / ((16000 - 250 * w**2) ** 2 + (900 * w) ** 2)

    ref = gv * quad(h2, 0.1, 20, limit=200)[0]
    assert ms == pytest.approx(ref, rel=1e-4)


def test_shaping_filter_road_lyapunov_equals_frequency_integral():
    """Slides "First-order Shape Filter" road (average asphalt: alpha 0.3 rad/m, sigma^2
    105e-6 m^2): the quarter car's variances from the Lyapunov equation of the model augmented
    with the filter equal the integral of |H|^2 times the filter's temporal PSD."""
    q = QuarterCar(**SALOON)
    alpha, var, v = 0.300, 105e-6, 20.0
    road = RoadPSD.shaping_filter(alpha, var)
    f = np.geomspace(1e-4, 1e3, 60001)
    for out in ("sprung_acceleration", "suspension_travel", "tire_deflection"):
        ly = q.shaping_filter_variance(out, alpha, var, v)
        psd, _ = q.response_psd(f, road, v, [out])
        assert mean_square_from_psd(f, psd[out]) == pytest.approx(ly, rel=0.01)


def test_shaping_filter_time_domain_variance():
    """Slides "First-order Shape Filter Road Input Model - time domain": y0' = -alpha V y0 + w
    with E[w w] = 2 alpha V sigma^2 delta has the stationary variance sigma^2 (Lyapunov)."""
    alpha, var, v = 0.225, 44e-6, 15.0
    p = state_space_white_noise_covariance([[-alpha * v]], [[1.0]], 2 * alpha * v * var)
    assert p[0, 0] == pytest.approx(var, rel=1e-12)


def test_full_car_tracks_same_vs_independent():
    """7-dof model on a random road: with identical tracks there is no roll; independent tracks
    excite roll; for the left-right symmetric car (H_L = H_R at the CG) the independent-track
    CG acceleration PSD, G (|H_L|^2 + |H_R|^2), is half the same-track G |H_L + H_R|^2."""
    fc = FullCar7(1200, 950, 4000, 1.5, 1.5, 2.0, 2.0, 30000, 30000, 2500, 2500, 60, 60,
                  2e5, 2e5)
    f = np.geomspace(0.5, 30, 400)
    road = iso8608_psd("C")
    same, _ = fc.response_psd(f, road, 20.0, ["roll_acceleration", "sprung_acceleration"])
    ind, _ = fc.response_psd(f, road, 20.0, ["roll_acceleration", "sprung_acceleration"],
                             tracks="independent")
    assert np.max(same["roll_acceleration"]) < 1e-20
    assert np.max(ind["roll_acceleration"]) > 1e-3
    # CG bounce of a left-right symmetric car: H_L = H_R, so independent = half of same
    np.testing.assert_allclose(ind["sprung_acceleration"], 0.5 * same["sprung_acceleration"],
                               rtol=1e-9, atol=1e-30)
