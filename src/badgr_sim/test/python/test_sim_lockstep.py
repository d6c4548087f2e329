"""badgr_sim.lockstep: tick times and command latency in sim time, without ROS."""
import pytest

from badgr_sim.lockstep import Lockstep, LockstepError


def run(ls, answers, until_s, step_s=0.01):
    """Drive ``ls`` like the sim node: at each tick answer with the next command of ``answers``; before each
    control step set the due command. Returns [(tick time, ...)], [(time a command took effect, cmd)]."""
    ticks, applied = [], []
    t = 0.0
    answers = list(answers)
    while t < until_s - 1e-9:
        if ls.at_tick(t):
            ticks.append(round(t, 6))
            ls.answered(t, answers.pop(0))
        cmd = ls.due(t)
        if cmd is not None:
            applied.append((round(t, 6), cmd))
        t = round(t + step_s, 6)
    return ticks, applied


def test_ticks_every_period_and_commands_after_the_latency():
    # 4 Hz planner (0.25 s), 100 Hz control steps, 0.05 s latency: ticks 0, 0.25, 0.5; the command of the
    # tick at T takes effect on the step starting at T + 0.05 (0.05, 0.30, 0.55)
    ls = Lockstep(0.25, 0.05, 0.01)
    ticks, applied = run(ls, ["a", "b", "c"], 0.6)
    assert ticks == [0.0, 0.25, 0.5]
    assert applied == [(0.05, "a"), (0.3, "b"), (0.55, "c")]


def test_zero_latency_applies_before_the_periods_first_step():
    ls = Lockstep(0.25, 0.0, 0.01)
    _, applied = run(ls, ["a", "b"], 0.3)
    assert applied == [(0.0, "a"), (0.25, "b")]


def test_latency_longer_than_a_period_keeps_the_order():
    # 0.3 s latency at a 0.25 s period: a (tick 0) at 0.30, b (tick 0.25) at 0.55, c (tick 0.5) at 0.80
    ls = Lockstep(0.25, 0.3, 0.01)
    _, applied = run(ls, ["a", "b", "c", "d"], 0.85)
    assert applied == [(0.3, "a"), (0.55, "b"), (0.8, "c")]


def test_latency_between_steps_rounds_to_the_next_step():
    # 0.043 s after the tick at 0 falls between the steps at 0.04 and 0.05: the command waits for 0.05
    ls = Lockstep(0.25, 0.043, 0.01)
    _, applied = run(ls, ["a"], 0.1)
    assert applied == [(0.05, "a")]


def test_a_period_off_the_control_grid_does_not_drift():
    # 3 Hz: k / 3 s rounded to 0.01 s: 0, 0.33, 0.67, 1.0 (periods of 0.33, 0.34, 0.33 s)
    ls = Lockstep(1.0 / 3.0, 0.0, 0.01)
    ticks, _ = run(ls, list("abcd"), 1.01)
    assert ticks == [0.0, 0.33, 0.67, 1.0]


@pytest.mark.parametrize("kw, needle", [
    (dict(period_s=0.005, latency_s=0.0, control_period_s=0.01), "lockstep_period_s must be >="),
    (dict(period_s=0.25, latency_s=-0.01, control_period_s=0.01), "latency_s must be in [0, 1]"),
    (dict(period_s=0.25, latency_s=float("nan"), control_period_s=0.01), "latency_s must be in [0, 1]"),
    (dict(period_s=0.25, latency_s=1.5, control_period_s=0.01), "latency_s must be in [0, 1]"),
])
def test_impossible_settings_are_refused(kw, needle):
    with pytest.raises(LockstepError) as e:
        Lockstep(**kw)
    assert needle in str(e.value)
