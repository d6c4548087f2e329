"""State machine of the collector, driven by a kinematic unicycle in the test (no ROS, no roscore)."""
import math

import numpy as np
import pytest

from badgr_learning.collector.state_machine import (
    KIND_CLOSE, KIND_FLIP, CollectorConfig, CollectorStateMachine, State)

DT = 0.05   # control / sensor period of the harness [s]


class Harness:
    """A unicycle that executes the machine's commands and feeds it every input at 20 Hz."""

    def __init__(self, config=None, seed=0, **kw):
        cfg = config or CollectorConfig(**kw)
        self.m = CollectorStateMachine(cfg, rng=seed)
        self.t = 0.0
        self.x = self.y = self.yaw = 0.0
        self.moving = True          # False: wheels blocked, odometry does not move
        self.feeds = {"collision", "bumpiness", "odometry", "imu"}
        self.collision = False
        self.tilt = 0.0
        self.cmds = []              # (t, state, v, w) after every update

    def step(self, n=1):
        for _ in range(n):
            self.t = round(self.t + DT, 9)
            if "collision" in self.feeds:
                self.m.on_collision(self.t, self.collision, KIND_CLOSE if self.collision else 0)
            if "bumpiness" in self.feeds:
                self.m.on_bumpiness(self.t)
            if "odometry" in self.feeds:
                self.m.on_odometry(self.t, self.x, self.y, self.yaw)
            if "imu" in self.feeds:
                self.m.on_imu(self.t, self.tilt)
            v, w = self.m.update(self.t)
            self.cmds.append((self.t, self.m.state, v, w))
            if self.moving:
                self.x += v * math.cos(self.yaw) * DT
                self.y += v * math.sin(self.yaw) * DT
                self.yaw = (self.yaw + w * DT + math.pi) % (2 * math.pi) - math.pi
        return self.m.state

    def run_until(self, pred, limit_s):
        n = int(round(limit_s / DT))
        for _ in range(n):
            self.step()
            if pred(self.m):
                return True
        return False

    def collide_once(self):
        """One collision message with collision=true, then clear again."""
        self.collision = True
        self.step()
        self.collision = False


def drive(h, seconds=1.0):
    assert h.run_until(lambda m: m.state == State.DRIVING, 2.0)
    h.step(int(round(seconds / DT)))
    assert h.m.state == State.DRIVING


def test_waits_for_every_input_then_drives_within_limits():
    h = Harness()
    h.feeds = {"collision", "bumpiness", "odometry"}        # no IMU yet: flip check needs it
    h.step(20)
    assert h.m.state == State.WAITING
    assert all(v == 0 and w == 0 for _, _, v, w in h.cmds)
    h.feeds.add("imu")
    h.step(200)                                           # 10 s of driving
    assert h.m.state == State.DRIVING
    drv = [(t, v, w) for t, s, v, w in h.cmds if s == State.DRIVING]
    v = np.array([c[1] for c in drv])
    w = np.array([c[2] for c in drv])
    assert v.min() >= 0.75 and v.max() <= 1.25 and w.min() >= -1 and w.max() <= 1
    # Held for 0.25 s = 5 harness steps: at most one change per 5 updates (10 s -> <= 40 changes).
    changes = np.count_nonzero(np.diff(v)) + 0
    assert 30 <= changes <= 40, changes
    assert h.m.time_collected_s == pytest.approx(10.0 - DT, abs=1e-6)
    assert h.m.distance_m == pytest.approx(np.sum(v[:-1]) * DT, rel=1e-6)


def _held_runs(tick_period_s, first_late_s, jitter_s, seconds=10.0, seed=3):
    """Run lengths (in ticks) of each held random-walk command while driving, the ticks at 20 Hz on the
    caller's clock with uniform jitter, and the tick that enters DRIVING (the grid's anchor) late by
    first_late_s, as a ROS timer's first callback can be."""
    m = CollectorStateMachine(CollectorConfig(), rng=seed, tick_period_s=tick_period_s)
    rng = np.random.default_rng(seed)
    cmds = []
    for i in range(1, int(round(seconds / DT))):
        t = i * DT + (first_late_s if i == 1 else rng.uniform(-jitter_s, jitter_s))
        m.on_collision(t, False, 0)
        m.on_bumpiness(t)
        m.on_odometry(t, 0.01 * i, 0.0, 0.0)
        m.on_imu(t, 0.0)
        v, w = m.update(t)
        if i == 1:
            assert m.state == State.DRIVING          # the first tick with every input enters DRIVING
        cmds.append((v, w))
    runs, n = [], 1
    for a, b in zip(cmds, cmds[1:]):
        if a == b:
            n += 1
        else:
            runs.append(n)
            n = 1
    return runs  # the last, unfinished run left out


@pytest.mark.parametrize("first_late_s", [0.0, 0.004, 0.02])
def test_each_command_is_held_five_ticks_when_the_first_tick_is_late(first_late_s):
    # dt_s 0.25 s at 20 Hz: 5 ticks per command, whatever the anchor's lateness (below half a tick) and a
    # +-5 ms jitter of every later tick.
    runs = _held_runs(DT, first_late_s, 0.005)
    assert len(runs) >= 35 and set(runs) == {5}, runs


def test_without_the_tick_period_a_late_anchor_makes_uneven_holds():
    # The failure the tolerance removes (tick_period_s None: the grid accepts only 1e-6 s early). With the
    # grid anchored 4 ms late, the first hold waits a tick more (6), and ticks that jitter +-5 ms around the
    # grid points then hold commands 4, 5 or 6 ticks; with the tick period every hold is 5.
    assert _held_runs(None, 0.004, 0.0)[:2] == [6, 5]
    uneven = _held_runs(None, 0.004, 0.005)
    assert {4, 6} <= set(uneven), uneven
    assert set(_held_runs(DT, 0.004, 0.0)) == {5}


def test_tick_period_must_be_positive():
    for bad in (0.0, -0.05, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="tick_period_s"):
            CollectorStateMachine(CollectorConfig(), tick_period_s=bad)


def test_collision_backs_up_turns_and_resumes():
    h = Harness()
    drive(h, 1.0)
    x0, y0 = h.x, h.y
    h.collide_once()
    assert h.m.state == State.BACKING_UP and h.m.collisions == 1
    backing = []
    while h.m.state == State.BACKING_UP:
        h.step()
        backing.append(h.cmds[-1])
    # The last recorded command is already the turn's; every one before it reverses at 0.5 m/s, straight.
    assert all(v == -0.5 and w == 0 for _, s, v, w in backing[:-1])
    # Level 1: 0.6 m at 0.5 m/s = 1.2 s = 24 steps of 0.025 m (the collision step's command included).
    assert len(backing) == 24
    assert math.hypot(h.x - x0, h.y - y0) == pytest.approx(0.6, abs=1e-9)
    assert h.m.state == State.TURNING
    yaw1 = h.yaw - h.cmds[-1][3] * DT       # before the first turn step, executed in the same update
    assert h.run_until(lambda m: m.state == State.DRIVING, 10.0)
    turned = abs((h.yaw - yaw1 + math.pi) % (2 * math.pi) - math.pi)
    # U[45, 135] deg at 1 rad/s; the turn stops on the first step past the angle (0.05 rad steps).
    angle = abs(h.m.pending_turn)
    assert math.radians(45) <= angle <= math.radians(135)
    assert angle <= turned < angle + DT + 1e-9
    assert h.m.resets == 1 and h.m.consecutive == 1
    # Clear driving for drive_clear_s (2 s) ends the escalation.
    h.step(int(2.0 / DT) + 1)
    assert h.m.consecutive == 0 and h.m.state == State.DRIVING
    assert h.cmds[-1][2] >= 0.75


def test_repeated_collisions_escalate_backup_and_turn():
    h = Harness(seed=3)
    drive(h, 1.0)
    distances, turns = [], []
    for level in range(1, 6):
        x0, y0 = h.x, h.y
        h.collide_once()                    # collides again as soon as it drives: no clear driving
        assert h.m.consecutive == level
        assert h.run_until(lambda m: m.state == State.TURNING, 20.0)
        distances.append(math.hypot(h.x - x0, h.y - y0))
        yaw1 = h.yaw - h.cmds[-1][3] * DT
        total = 0.0
        while h.m.state == State.TURNING:
            h.step()
            total += abs(h.cmds[-2][3]) * DT
        turns.append(abs(h.m.pending_turn))
        assert turns[-1] <= total < turns[-1] + DT + 1e-9
        assert yaw1 is not None
    # Back-up 0.6 * 1.5^(k-1) m: 0.6, 0.9, 1.35, 2.0 (capped from 2.025), then level 4 again (cap 4);
    # in steps of 0.025 m, the first whole step at or past the target.
    assert distances == pytest.approx([0.6, 0.9, 1.35, 2.0, 2.0], abs=0.025 + 1e-9)
    # Turn ranges: [45, 135], [67.5, 180], [101.25, 180], [151.875, 180], level 4 again.
    lows = [45, 67.5, 101.25, 151.875, 151.875]
    for k, (a, lo) in enumerate(zip(turns, lows)):
        assert math.radians(lo) - 1e-9 <= a <= math.radians(135 if k == 0 else 180) + 1e-9, (k, a)
    assert h.m.collisions == 5 and h.m.resets == 5


def test_trapped_robot_is_reset_like_a_flip_in_sim():
    h = Harness(max_consecutive_collisions=3)
    drive(h, 1.0)
    for _ in range(2):
        h.collide_once()
        assert h.run_until(lambda m: m.state == State.DRIVING, 20.0)
    h.collide_once()
    assert h.m.state == State.FLIPPED and h.m.flips == 0 and "trapped" in h.m.message
    assert h.m.take_sim_reset_request(h.t)


def test_flip_in_sim_calls_reset_and_resumes_after_fresh_inputs():
    h = Harness()
    drive(h, 1.0)
    h.m.on_collision(h.t, True, KIND_FLIP)
    assert h.m.state == State.FLIPPED and h.m.flips == 1
    assert h.m.take_sim_reset_request(h.t) is True
    assert h.m.take_sim_reset_request(h.t) is False        # one call in flight at a time
    h.step(3)
    assert all(v == 0 and w == 0 for _, _, v, w in h.cmds[-3:])
    # A failed reset is retried after reset_retry_s (2 s).
    h.m.on_sim_reset_result(h.t, False, "no free pose")
    assert not h.m.take_sim_reset_request(h.t + 1.9)
    assert h.m.take_sim_reset_request(h.t + 2.0)
    h.m.on_sim_reset_result(h.t, True, "placed")
    assert h.m.state == State.WAITING and h.m.consecutive == 0
    # Inputs received before (or at) the reset do not count: still waiting with no new messages.
    h.feeds = set()
    h.step(1)
    assert h.m.state == State.WAITING and h.cmds[-1][2:] == (0.0, 0.0)
    h.feeds = {"collision", "bumpiness", "odometry", "imu"}
    h.step(1)
    assert h.m.state == State.DRIVING and h.m.flips == 1


def test_flip_on_real_robot_waits_for_operator():
    h = Harness(sim=False)
    drive(h, 1.0)
    assert h.m.operator_resume(h.t)[0] is False             # nothing to resume while driving
    h.m.on_collision(h.t, True, KIND_FLIP)
    for _ in range(100):                                    # 5 s: never a sim reset, never a command
        assert not h.m.take_sim_reset_request(h.t)
        h.step()
    assert h.m.state == State.FLIPPED
    assert all(v == 0 and w == 0 for _, s, v, w in h.cmds[-100:])
    ok, _ = h.m.operator_resume(h.t)
    assert ok
    h.step(1)
    assert h.m.state == State.DRIVING


def test_imu_tilt_flip_needs_the_hold_time():
    h = Harness()
    drive(h, 1.0)
    h.tilt = math.radians(70)
    h.step(int(0.5 / DT))                                   # 0.5 s < flip_hold_s 1 s
    h.tilt = 0.0
    h.step(1)
    assert h.m.state == State.DRIVING and h.m.flips == 0
    h.tilt = math.radians(70)
    h.step(int(1.0 / DT) + 1)
    assert h.m.state == State.FLIPPED and h.m.flips == 1


@pytest.mark.parametrize("dropped", ["collision", "bumpiness", "odometry", "imu"])
def test_stale_input_stops_and_never_drives(dropped):
    h = Harness()
    drive(h, 1.0)
    h.collide_once()                                        # mid-manoeuvre when the input drops
    assert h.m.state == State.BACKING_UP
    h.feeds.discard(dropped)
    h.step(int(1.0 / DT) + 2)                               # past max_input_age_s = 1 s
    assert h.m.state == State.STALE
    x, y = h.x, h.y
    h.step(100)
    assert h.m.state == State.STALE and (h.x, h.y) == (x, y)
    assert all(v == 0 and w == 0 for _, s, v, w in h.cmds[-100:])
    h.feeds.add(dropped)
    h.step(1)
    assert h.m.state == State.DRIVING


def test_random_dropouts_never_give_a_command_with_a_stale_input():
    rng = np.random.default_rng(7)
    h = Harness(seed=7)
    last = {k: None for k in h.feeds}
    names = sorted(h.feeds)
    for _ in range(4000):
        h.feeds = {k for k in names if rng.random() > 0.02 * (1 + 10 * (rng.random() < 0.05))}
        if rng.random() < 0.01:
            h.collision = True
        for k in h.feeds:
            last[k] = h.t + DT
        h.step()
        h.collision = False
        t, s, v, w = h.cmds[-1]
        stale = any(last[k] is None or t - last[k] > 1.0 for k in names)
        if stale:
            assert (v, w) == (0.0, 0.0) and s not in (State.DRIVING, State.BACKING_UP, State.TURNING)


def test_stuck_watchdog_starts_a_reset():
    h = Harness()
    drive(h, 1.0)
    h.moving = False                                        # wheels blocked: odometry frozen
    assert h.run_until(lambda m: m.state == State.BACKING_UP, 6.0)
    assert "stuck" in h.m.message and h.m.collisions == 1
    # Still blocked: the back-up times out after 2 * 1.2 s + 1 s = 3.4 s and the turn starts.
    t0 = h.t
    assert h.run_until(lambda m: m.state == State.TURNING, 5.0)
    assert h.t - t0 == pytest.approx(3.4, abs=DT + 1e-9)
    assert "timed out" in h.m.message


def test_stuck_watchdog_off():
    h = Harness(stuck_distance_m=0.0)
    drive(h, 1.0)
    h.moving = False
    h.step(200)
    assert h.m.state == State.DRIVING and h.m.collisions == 0


def test_duration_ends_in_done_with_zero_command():
    h = Harness(duration_s=3.0)
    h.step(int(3.0 / DT))                                   # first update at t = 0.05: 2.95 s elapsed
    assert not h.m.done
    h.step(2)                                               # 3.05 s elapsed
    assert h.m.done and h.cmds[-1][2:] == (0.0, 0.0)
    h.m.on_collision(h.t, True, KIND_FLIP)
    assert h.m.state == State.DONE and h.m.flips == 0


def test_collisions_outside_driving_do_not_count():
    h = Harness()
    h.feeds = set()
    h.m.on_collision(0.01, True, KIND_CLOSE)                # waiting: ignored
    assert h.m.collisions == 0 and h.m.state == State.WAITING


def test_status_fields_match_the_message():
    from badgr_learning.collector import state_machine
    h = Harness()
    drive(h, 1.0)
    st = h.m.status()
    assert st["state"] == int(State.DRIVING) == 1 and st["state_name"] == "DRIVING"
    assert set(st) == {"state", "state_name", "time_collected_s", "distance_m", "collisions", "resets",
                       "flips", "consecutive_collisions", "linear_cmd_mps", "angular_cmd_radps", "message"}
    assert "DRIVING" in h.m.summary()
    # The state numbers are badgr_msgs/CollectorStatus.STATE_*.
    assert [s.value for s in state_machine.State] == list(range(7))


@pytest.mark.parametrize("bad", [
    {"backup_speed_mps": 0.0}, {"turn_min_rad": 2.0, "turn_max_rad": 1.0}, {"turn_max_rad": 4.0},
    {"max_input_age_s": -1.0}, {"escalation_factor": 0.5}, {"max_escalation_level": 1.5},
    {"duration_s": float("nan")}, {"sim": "yes"}, {"no_such_param": 1}])
def test_bad_config_is_a_clear_error(bad):
    with pytest.raises(ValueError):
        CollectorConfig.from_dict(bad)


def test_config_from_dict_accepts_ints():
    c = CollectorConfig.from_dict({"duration_s": 60, "sim": False, "max_consecutive_collisions": 5})
    assert c.duration_s == 60.0 and isinstance(c.duration_s, float) and c.sim is False
