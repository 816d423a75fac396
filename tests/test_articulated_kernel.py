"""The fast compiled loop of the nonlinear train against its reference loop (issue 12).

The plain tire family (small models on every axle: linear, Dugoff, brush) runs in a loop with
the tire kernels inlined, entered with ``tan(alpha)``, and fast-math flags; the generic family
(the tire registry's dispatch, exact kernels, strict IEEE arithmetic) is the reference: both
assemble the same right-hand side (:func:`vehdyn.articulated.kernel._rhs`). On every shipped
combination the two give the same results to round-off (1e-9 of each output's peak) over a
jackknife-free run, steering and braking. No timing is asserted here (see
``benchmarks/articulated.py``).
"""

from __future__ import annotations

import numpy as np
import pytest

import vehdyn as vd
from vehdyn.articulated import NonlinearTrain, list_combinations, load_combination
from vehdyn.articulated import kernel as kn


def _reference(comb):
    ref = NonlinearTrain(comb)
    ref.tire_family = kn.FAMILY_GENERIC
    return ref


def _same(a, b, rtol=1e-9):
    assert a.columns == b.columns
    assert a.time.size == b.time.size
    for c in a.columns:
        x, y = a.array(c), b.array(c)
        scale = np.max(np.abs(y))
        assert np.max(np.abs(x - y)) <= rtol * scale, (c, np.max(np.abs(x - y)), scale)


@pytest.mark.parametrize("name", list_combinations())
def test_fast_loop_equals_the_reference_loop(name):
    comb = load_combination(name)
    fast = NonlinearTrain(comb)
    assert fast.tire_family == kn.FAMILY_PLAIN  # every shipped combination is on small models
    ref = _reference(comb)
    steer = vd.maneuvers.sine(np.radians(0.5), 0.5, 0.5, 1.0)
    _same(fast.simulate(15.0, steer, 6.0, 0.001), ref.simulate(15.0, steer, 6.0, 0.001))
    # braking on the last unit's axles with the speed hold off (longitudinal slip, load
    # transfer) and a ramp of drive force before it
    last = [j for j, a in enumerate(fast.axle_names)
            if a.startswith(comb.units[-1].name + ".")]
    brake = {j: vd.maneuvers.step(-0.1, 2.0) for j in last}
    kw = dict(brake_slip=brake, speed_target=None, drive_force=vd.maneuvers.step(2000.0, 0.5))
    _same(fast.simulate(15.0, steer, 4.0, 0.002, **kw), ref.simulate(15.0, steer, 4.0, 0.002, **kw))


def test_tire_family():
    assert kn.tire_family([kn._INLINE4[0].code] * 3) == kn.FAMILY_PLAIN
    assert kn.tire_family([1, 3, 0]) == kn.FAMILY_PLAIN  # Dugoff, brush, linear mixed
    assert kn.tire_family([1, 2]) == kn.FAMILY_GENERIC  # an MF87 axle
    assert kn.tire_family([5]) == kn.FAMILY_GENERIC  # Magic Formula


def test_tan_slip_angle_is_the_tangent_of_the_slip_angle():
    from numba import njit

    @njit
    def both(vy, vx):
        return kn.slip_angle(vy, vx), kn.tan_slip_angle(vy, vx)

    for vy, vx in ((0.3, 20.0), (-2.0, 5.0), (1.0, -3.0), (4.0, 1e-3), (0.0, 7.0)):
        a, t = both(vy, vx)
        assert a == pytest.approx(np.arctan2(vy, abs(vx)), rel=1e-15, abs=1e-300)
        assert t == pytest.approx(np.tan(np.arctan2(vy, abs(vx))), rel=1e-12, abs=1e-300)
    assert both(0.0, 0.0)[1] == 0.0
    assert both(1.0, 0.0)[1] == np.inf and both(-1.0, 0.0)[1] == -np.inf
