"""The auditory pitch controller on its own (modallock.insilico.controller)."""

import numpy as np
import pytest

from modallock.insilico.controller import AuditoryController
from modallock.simulator.controls import PitchSchedule

F_REF = 187.0


def schedule():
    f = np.geomspace(150.0, 900.0, 40)
    return PitchSchedule((f / F_REF) ** 2, f)  # f̃0 = 187 Hz sqrt(P)


def drive(ctrl, intention, plant, n):
    """Run the control loop over n intervals; return the correction and P at each interval start."""
    ctrl.reset()
    dt = ctrl.interval_s
    cs, ps = [], []
    for k in range(n):
        t0, t1 = dt * np.float64(k), dt * np.float64(k + 1)
        cs.append(ctrl.correction_cents)
        p = float(ctrl.p_of(intention(t0)))
        ps.append(p)
        ctrl.update(intention(t1), plant(p, t1))
    return np.array(cs), np.array(ps)


@pytest.mark.parametrize("delay", [0.12, 0.05])
def test_step_of_intention_followed_with_the_delay(delay):
    """A voice stuck at 250 Hz (locked) and an intention stepping 250 -> 300 Hz at 0.5 s: the
    correction stays 0 until 0.5 s + τ, then grows at g × 315.6 cents per second."""
    g, dt, t_step = 5.0, 0.005, 0.5
    ctrl = AuditoryController(schedule(), g, delay, dt, 1200.0)
    intention = lambda t: 300.0 if t >= t_step - 1e-12 else 250.0  # noqa: E731
    c, p = drive(ctrl, intention, lambda p, t: 250.0, 400)
    t = dt * np.arange(len(c))
    before = t < t_step + delay - 1e-9
    assert np.all(c[before] == 0.0)
    err = 1200 * np.log2(300 / 250)
    after = ~before
    assert t[after][0] == pytest.approx(t_step + delay)
    # forward Euler: the first update, at t0 + τ, already holds one interval's integral
    expected = np.minimum(g * err * (t[after] - (t_step + delay) + dt), 1200.0)  # clipped at c_max
    np.testing.assert_allclose(c[after], expected, rtol=0, atol=1e-9 + g * err * 1e-12)
    # the feed-forward part steps at once, at 0.5 s, not τ later
    i = int(round(t_step / dt))
    assert p[i - 1] == pytest.approx((250 / F_REF) ** 2) and p[i] == pytest.approx((300 / F_REF) ** 2)


def test_zero_gain_is_the_feed_forward_schedule_exactly():
    ctrl = AuditoryController(schedule(), 0.0, 0.12, 0.005, 1200.0)
    intention = lambda t: 200.0 * 2 ** (t / 1.5)  # noqa: E731
    c, p = drive(ctrl, intention, lambda p, t: 0.8 * F_REF * np.sqrt(p), 300)
    assert np.all(c == 0.0)
    feed_forward = [float(ctrl.schedule.p_of(intention(0.005 * np.float64(k)))) for k in range(300)]
    np.testing.assert_array_equal(p, feed_forward)


def test_feedback_removes_a_flat_voice():
    """A voice 50 cents flat of f̃0: with g = 10/s the heard pitch converges to the intention."""
    ctrl = AuditoryController(schedule(), 10.0, 0.12, 0.005, 1200.0)
    plant = lambda p, t: F_REF * np.sqrt(p) * 2 ** (-50 / 1200)  # noqa: E731
    c, p = drive(ctrl, lambda t: 300.0, plant, 1200)
    heard = plant(p[-1], 0)
    assert abs(1200 * np.log2(heard / 300.0)) < 0.5
    assert c[-1] == pytest.approx(50.0, abs=0.5)


def test_delay_not_a_multiple_of_the_interval_is_refused():
    with pytest.raises(ValueError, match="whole number of insilico.control_interval_s"):
        AuditoryController(schedule(), 1.0, 0.123, 0.005, 1200.0)


def test_unvoiced_sound_holds_the_correction():
    ctrl = AuditoryController(schedule(), 5.0, 0.0, 0.005, 1200.0)
    c, _ = drive(ctrl, lambda t: 300.0, lambda p, t: np.nan, 50)
    assert np.all(c == 0.0)
