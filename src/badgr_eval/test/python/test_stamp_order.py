"""stamp_order: the lockstep episode's monitor feed, released in sim-time order whatever the arrival."""
from badgr_eval.stamp_order import GROUND_TRUTH, PLAN, StampOrder


def feed(arrivals):
    out = []
    order = StampOrder(lambda stream, stamp, payload: out.append((stream, stamp, payload)))
    for a in arrivals:
        order.add(*a)
    return out, order


def test_ground_truth_ahead_of_the_plan_waits_for_it():
    # the sim ran on to 0.30 s before the plan of 0.25 s was delivered: the plan still comes before 0.26
    out, order = feed([(GROUND_TRUTH, 0.24, "g24"), (GROUND_TRUTH, 0.26, "g26"), (GROUND_TRUTH, 0.30, "g30"),
                       (PLAN, 0.25, "p25")])
    assert [p for _, _, p in out] == ["g24", "p25"]          # released up to min(0.30, 0.25) = 0.25
    assert order.pending() == 2                              # g26, g30 wait for a plan past them
    order.add(PLAN, 0.50, "p50")
    assert [p for _, _, p in out] == ["g24", "p25", "g26", "g30"]


def test_equal_stamps_put_the_ground_truth_first():
    out, _ = feed([(PLAN, 0.2, "p"), (GROUND_TRUTH, 0.2, "g")])
    assert [p for _, _, p in out] == ["g", "p"]


def test_either_arrival_order_gives_one_sequence():
    msgs = [(GROUND_TRUTH, 0.0, "g0"), (PLAN, 0.0, "p0"), (GROUND_TRUTH, 0.02, "g2"),
            ("bumpiness", 0.01, "b1"),
            (GROUND_TRUTH, 0.25, "g25"), (PLAN, 0.25, "p25"), (GROUND_TRUTH, 0.27, "g27"), (PLAN, 0.5, "p50")]
    a, _ = feed(msgs)
    b, _ = feed(sorted(msgs, key=lambda m: (m[0] != PLAN, m[1])))     # every plan first
    assert a == b
    # 0.27 is released (both streams are past it: ground truth at 0.27, plans at 0.5); 0.5 waits
    assert [p for _, _, p in a] == ["g0", "p0", "b1", "g2", "g25", "p25", "g27"]


def test_nothing_leaves_before_both_streams_have_spoken():
    out, order = feed([(GROUND_TRUTH, 0.1, "g"), ("collision", 0.05, "c")])
    assert out == [] and order.pending() == 2
