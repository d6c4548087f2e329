"""RtfGuard: the simulator's rtf cap lowered while the planner misses its rate (hand arithmetic)."""
import pytest

from badgr_eval.rtf_guard import RtfGuard


def feed(g, rates, t0=0.0):
    out = []
    for k, r in enumerate(rates):
        new = g.on_plan(t0 + 0.25 * k, r)
        if new is not None:
            out.append(new)
    return out


def test_keeps_the_cap_while_the_planner_keeps_its_rate():
    g = RtfGuard(2.0, 4.0)
    assert feed(g, [4.0, 3.9, 3.81] * 20) == [] and g.rtf == 2.0   # 3.8 = 0.95 x 4 is the tolerance


def test_ignores_the_start_up_window_then_lowers_by_the_rate_ratio():
    g = RtfGuard(2.0, 4.0)            # settle 8, patience 4, margin 0.9
    # 8 start-up plans at 1 Hz are ignored; then 4 at 3.0 and 3.2 Hz: worst 3.0 -> 2 x 3.0 / 4 x 0.9 = 1.35
    assert feed(g, [1.0] * 8 + [3.2, 3.0, 3.2, 3.2]) == [pytest.approx(1.35)]
    assert g.changes == [(2.75, 1.35, 3.0)]


def test_waits_for_the_window_to_refill_and_halves_at_most():
    g = RtfGuard(2.0, 4.0, settle=0)
    assert feed(g, [3.0] * 4) == [pytest.approx(1.35)]
    g = RtfGuard(2.0, 4.0, settle=3)
    # a stalled planner (0.5 Hz) halves the cap (not 2 x 0.5 / 4 x 0.9 = 0.225); the next 3 plans are ignored
    assert feed(g, [4.0] * 3 + [0.5] * 4 + [0.5] * 3 + [0.5] * 4) == [1.0, 0.5]


def test_one_good_plan_resets_the_count_and_min_rtf_holds():
    g = RtfGuard(1.0, 4.0, settle=0, min_rtf=0.6)
    assert feed(g, [3.0, 3.0, 3.0, 4.0, 3.0, 3.0, 3.0]) == []
    assert feed(g, [1.0] * 4) == [0.6]
    assert feed(g, [1.0] * 20) == [] and g.rtf == 0.6


def test_refuses_a_zero_rate_target_or_cap():
    with pytest.raises(ValueError):
        RtfGuard(0.0, 4.0)
    with pytest.raises(ValueError):
        RtfGuard(1.0, 0.0)
