"""The collector's state machine (BADGR Algorithm 1, lines 1-10): random walk, reset manoeuvres, flips.

ROS-free: every method takes the current time ``t`` in seconds (sim or robot time) and the node feeds it
the decoded inputs. :meth:`CollectorStateMachine.update` returns the (linear, angular) command to publish.

States (values equal badgr_msgs/CollectorStatus.STATE_*):

* WAITING: at start, and after a sim reset or an operator resume, until every input is fresh.
* DRIVING: the time-correlated random walk (:mod:`.random_walk`), one command per hold period.
* BACKING_UP -> TURNING: the reset manoeuvre after a collision (``events/collision`` with collision=true,
  or the odometry stuck watchdog): reverse a distance, then rotate in place by a random angle, then
  DRIVING again. A collision before ``drive_clear_s`` of clear driving escalates: the back-up distance
  and the turn angle grow by ``escalation_factor`` per level, up to ``max_escalation_level``.
  ``max_consecutive_collisions`` in a row means the robot is trapped and is handled like a flip.
* FLIPPED: a flip (Collision.kind == KIND_FLIP, or the IMU tilt check). In sim the node calls the
  ``sim/reset`` service (random pose), retrying every ``reset_retry_s``; on a real robot the collector
  stops and waits for an operator (``collector/resume``).
* STALE: an event source or odometry older than ``max_input_age_s``: stopped, zero command, until
  fresh again (the interrupted manoeuvre is abandoned; the robot resumes in DRIVING and a still-active
  collision immediately starts a new manoeuvre).
* DONE: ``duration_s`` of (sim) time since the first update: stopped for good.

Outside DRIVING, BACKING_UP and TURNING the command is always exactly zero.
"""
import enum
import math
from collections import deque
from dataclasses import dataclass, fields

import numpy as np

from .random_walk import RandomWalk, RandomWalkConfig


class State(enum.IntEnum):
    WAITING = 0
    DRIVING = 1
    BACKING_UP = 2
    TURNING = 3
    FLIPPED = 4
    STALE = 5
    DONE = 6


# Collision.kind values (badgr_msgs/Collision); repeated here so the library needs no ROS.
KIND_NONE, KIND_CLOSE, KIND_IMPACT, KIND_STUCK, KIND_FLIP = 0, 1, 2, 3, 4

INPUTS = ("collision", "bumpiness", "odometry", "imu")


@dataclass
class CollectorConfig:
    """Parameters of the collector (ROS parameters of the same names; units in the names)."""

    sim: bool = True                        # sim: a flip calls sim/reset; real robot: wait for an operator
    duration_s: float = 0.0                 # stop after this much (sim) time; 0 = run until stopped
    max_input_age_s: float = 1.0            # an input older than this is stale -> stop
    backup_speed_mps: float = 0.5           # reverse speed of the reset manoeuvre (magnitude)
    backup_distance_m: float = 0.6          # back-up distance at escalation level 1
    backup_max_distance_m: float = 2.0      # cap of the escalated back-up distance
    turn_speed_radps: float = 1.0           # in-place rotation speed of the reset manoeuvre
    turn_min_rad: float = math.pi / 4       # random turn angle magnitude ~ U[min, max] at level 1
    turn_max_rad: float = 3 * math.pi / 4
    escalation_factor: float = 1.5          # back-up distance and turn range grow by this per level
    max_escalation_level: int = 4           # levels above this reuse this level's sizes
    drive_clear_s: float = 2.0              # clear driving this long ends the escalation
    max_consecutive_collisions: int = 8     # this many in a row: trapped, handled like a flip
    maneuver_timeout_factor: float = 2.0    # a manoeuvre not confirmed by odometry ends after
    #                                         factor * nominal time + 1 s (e.g. stuck wheels)
    stuck_timeout_s: float = 5.0            # watchdog: driving this long with ...
    stuck_distance_m: float = 0.15          # ... less odometry path than this is a collision; 0 = off
    flip_tilt_rad: float = math.radians(60)  # IMU tilt above this ...
    flip_hold_s: float = 1.0                # ... for this long is a flip; flip_tilt_rad 0 = IMU check off
    reset_retry_s: float = 2.0              # retry a failed sim reset after this long
    max_odom_jump_m: float = 2.0            # an odometry step longer than this is a teleport, not path

    def validated(self):
        c = CollectorConfig(**{f.name: getattr(self, f.name) for f in fields(self)})
        for f in fields(self):
            v = getattr(c, f.name)
            if f.name == "sim":
                if not isinstance(v, bool):
                    raise ValueError("collector parameter sim must be a bool, got %r" % (v,))
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError("collector parameter %s must be a finite number, got %r" % (f.name, v))

        def need(cond, what):
            if not cond:
                raise ValueError("collector parameter error: " + what)
        need(c.duration_s >= 0, "duration_s must be >= 0")
        need(c.max_input_age_s > 0, "max_input_age_s must be > 0")
        need(c.backup_speed_mps > 0, "backup_speed_mps must be > 0")
        need(c.backup_distance_m >= 0, "backup_distance_m must be >= 0")
        need(c.backup_max_distance_m >= c.backup_distance_m,
             "backup_max_distance_m must be >= backup_distance_m")
        need(c.turn_speed_radps > 0, "turn_speed_radps must be > 0")
        need(0 <= c.turn_min_rad <= c.turn_max_rad <= math.pi, "need 0 <= turn_min_rad <= turn_max_rad <= pi")
        need(c.escalation_factor >= 1, "escalation_factor must be >= 1")
        need(c.max_escalation_level >= 1 and float(c.max_escalation_level).is_integer(),
             "max_escalation_level must be an integer >= 1")
        need(c.max_consecutive_collisions >= 1 and float(c.max_consecutive_collisions).is_integer(),
             "max_consecutive_collisions must be an integer >= 1")
        need(c.drive_clear_s >= 0, "drive_clear_s must be >= 0")
        need(c.maneuver_timeout_factor >= 1, "maneuver_timeout_factor must be >= 1")
        need(c.stuck_timeout_s > 0, "stuck_timeout_s must be > 0")
        need(c.stuck_distance_m >= 0, "stuck_distance_m must be >= 0 (0 disables the watchdog)")
        need(0 <= c.flip_tilt_rad <= math.pi, "flip_tilt_rad must be in [0, pi] (0 disables the IMU check)")
        need(c.flip_hold_s >= 0, "flip_hold_s must be >= 0")
        need(c.reset_retry_s > 0, "reset_retry_s must be > 0")
        need(c.max_odom_jump_m > 0, "max_odom_jump_m must be > 0")
        c.max_escalation_level = int(c.max_escalation_level)
        c.max_consecutive_collisions = int(c.max_consecutive_collisions)
        return c

    @classmethod
    def from_dict(cls, d):
        """Build from a dict of parameters; an unknown key is an error, missing keys keep defaults."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ValueError("unknown collector parameter(s): %s (known: %s)"
                             % (", ".join(unknown), ", ".join(sorted(names))))
        c = cls()
        for k, v in d.items():
            if isinstance(getattr(c, k), float) and isinstance(v, int) and not isinstance(v, bool):
                v = float(v)
            setattr(c, k, v)
        return c.validated()

    @property
    def imu_required(self):
        return self.flip_tilt_rad > 0


def _wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


class CollectorStateMachine:
    """Random-walk data collection with reset manoeuvres. See the module docstring."""

    def __init__(self, config=None, walk_config=None, rng=None, tick_period_s=None):
        """tick_period_s: the caller's update() period [s] (1 / the node's rate_hz). A tick up to half of it
        before a hold-grid time counts as on the grid, so a late first tick (the grid is anchored there) does
        not make every later one fall just short and hold each command a tick too long. None: ticks exactly
        on the grid (1e-6 s of float rounding)."""
        if tick_period_s is not None and not (math.isfinite(tick_period_s) and tick_period_s > 0):
            raise ValueError("tick_period_s must be a finite number > 0, got %r" % (tick_period_s,))
        self.grid_tolerance_s = 0.5 * tick_period_s if tick_period_s else 1e-6
        self.config = (config or CollectorConfig()).validated()
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        self.walk = RandomWalk(walk_config or RandomWalkConfig(), self.rng)
        self.required = tuple(i for i in INPUTS if i != "imu" or self.config.imu_required)
        self.state = State.WAITING
        self.state_since = None
        self.last_seen = {i: None for i in INPUTS}
        self.fresh_after = -math.inf      # inputs must be newer than this (set by a reset / resume)
        self.t_start = None
        self.t_last = None
        # Counters (badgr_msgs/CollectorStatus).
        self.time_collected_s = 0.0
        self.distance_m = 0.0
        self.collisions = 0
        self.resets = 0
        self.flips = 0
        self.consecutive = 0
        self.message = "starting"
        self.events = deque(maxlen=200)   # (t, text) of notable events, newest last
        self.command = (0.0, 0.0)
        # Odometry.
        self.pose = None                  # (x, y, yaw) of the last odometry message
        self.pose_t = None                # its time [s]
        self.odom_path = deque()          # (t, cumulative path) while driving, for the stuck watchdog
        self.tilt_since = None
        # Manoeuvre.
        self.maneuver = None              # dict: kind, target, progress, t0, timeout (, sign)
        self.pending_turn = 0.0           # signed turn angle of the running reset manoeuvre [rad]
        self._walk_cmd = (0.0, 0.0)
        self.next_walk_t = None
        self.drive_since = None
        # Flip handling.
        self.flip_reason = ""
        self.reset_in_flight = False
        self.next_reset_t = -math.inf

    # ------------------------------------------------------------------ inputs
    def _seen(self, name, t):
        self.last_seen[name] = t

    def on_collision(self, t, collision, kind=KIND_NONE):
        """An events/collision message (published continuously by the detector)."""
        self._seen("collision", t)
        if not collision:
            return
        if kind == KIND_FLIP:
            self._flip(t, "flip reported by the collision detector")
        elif self.state == State.DRIVING:
            self._start_reset(t, "collision (kind %d)" % kind)

    def on_bumpiness(self, t):
        """An events/bumpiness message: only its freshness matters to the collector."""
        self._seen("bumpiness", t)

    def on_odometry(self, t, x, y, yaw):
        """odometry/filtered: position [m] and yaw [rad] in the odom frame."""
        self._seen("odometry", t)
        if self.pose is not None:
            step = math.hypot(x - self.pose[0], y - self.pose[1])
            if step <= self.config.max_odom_jump_m:
                self.distance_m += step
                # Manoeuvre progress counts only motion that began after the manoeuvre did.
                if self.maneuver is not None and self.pose_t >= self.maneuver["t0"]:
                    m = self.maneuver
                    if m["kind"] == "backup":
                        m["progress"] += step
                    else:
                        m["progress"] += abs(_wrap(yaw - self.pose[2]))
        self.pose = (x, y, yaw)
        self.pose_t = t
        if self.state == State.DRIVING:
            self.odom_path.append((t, self.distance_m))

    def on_imu(self, t, tilt_rad):
        """imu/data reduced to the tilt: angle between measured gravity and the robot's z axis [rad]."""
        self._seen("imu", t)
        c = self.config
        if not c.imu_required or self.state in (State.FLIPPED, State.DONE):
            self.tilt_since = None
            return
        if tilt_rad > c.flip_tilt_rad:
            if self.tilt_since is None:
                self.tilt_since = t
            if t - self.tilt_since >= c.flip_hold_s:
                self._flip(t, "IMU tilt %.0f deg for %.1f s" % (math.degrees(tilt_rad), t - self.tilt_since))
        else:
            self.tilt_since = None

    def operator_resume(self, t):
        """collector/resume: an operator has put the robot back on its wheels. Returns (ok, message)."""
        if self.state != State.FLIPPED:
            return False, "not waiting for an operator (state %s)" % self.state.name
        self._log(t, "operator resume")
        self._after_recovery(t)
        return True, "resumed: waiting for fresh inputs"

    def take_sim_reset_request(self, t):
        """True once per attempt when the node should call sim/reset (sim only)."""
        if (self.config.sim and self.state == State.FLIPPED and not self.reset_in_flight
                and t >= self.next_reset_t):
            self.reset_in_flight = True
            return True
        return False

    def on_sim_reset_result(self, t, success, message=""):
        """Result of the sim/reset call requested by :meth:`take_sim_reset_request`."""
        self.reset_in_flight = False
        if self.state != State.FLIPPED:
            return
        if success:
            self._log(t, "sim reset done: %s" % message)
            self._after_recovery(t)
        else:
            self.next_reset_t = t + self.config.reset_retry_s
            self._log(t, "sim reset failed (%s), retry in %.1f s" % (message, self.config.reset_retry_s))

    # ------------------------------------------------------------------ core
    def _log(self, t, text):
        self.message = text
        self.events.append((t, text))

    def _enter(self, t, state):
        self.state = state
        self.state_since = t
        if state == State.DRIVING:
            self.drive_since = t
            self.next_walk_t = t
            self.odom_path.clear()
        if state not in (State.BACKING_UP, State.TURNING):
            self.maneuver = None

    def _stale_inputs(self, t):
        out = []
        for name in self.required:
            seen = self.last_seen[name]
            if seen is None or seen <= self.fresh_after or t - seen > self.config.max_input_age_s:
                out.append(name)
        return out

    def _level(self):
        return min(max(self.consecutive, 1), self.config.max_escalation_level)

    def backup_distance_m(self, level):
        c = self.config
        return min(c.backup_distance_m * c.escalation_factor ** (level - 1), c.backup_max_distance_m)

    def turn_range_rad(self, level):
        c = self.config
        g = c.escalation_factor ** (level - 1)
        return min(c.turn_min_rad * g, math.pi), min(c.turn_max_rad * g, math.pi)

    def _start_reset(self, t, reason):
        c = self.config
        self.collisions += 1
        self.consecutive += 1
        if self.consecutive >= c.max_consecutive_collisions:
            self._flip(t, "trapped: %d consecutive collisions" % self.consecutive, count=False)
            return
        level = self._level()
        d = self.backup_distance_m(level)
        lo, hi = self.turn_range_rad(level)
        angle = float(self.rng.uniform(lo, hi)) * (1.0 if self.rng.random() < 0.5 else -1.0)
        self._log(t, "%s #%d (level %d): back up %.2f m, turn %.0f deg"
                  % (reason, self.collisions, level, d, math.degrees(angle)))
        self.pending_turn = angle
        self._start_maneuver(t, "backup", d, d / c.backup_speed_mps)

    def _start_maneuver(self, t, kind, target, nominal_s):
        self._enter(t, State.BACKING_UP if kind == "backup" else State.TURNING)
        self.maneuver = {"kind": kind, "target": target, "progress": 0.0, "t0": t,
                         "timeout": t + self.config.maneuver_timeout_factor * nominal_s + 1.0}

    def _flip(self, t, reason, count=True):
        if self.state in (State.FLIPPED, State.DONE):
            return
        if count:
            self.flips += 1
        self.flip_reason = reason
        self.reset_in_flight = False
        self.next_reset_t = t
        what = "calling sim/reset" if self.config.sim else "waiting for an operator (collector/resume)"
        self._log(t, "%s: %s" % (reason, what))
        self._enter(t, State.FLIPPED)

    def _after_recovery(self, t):
        self.fresh_after = t
        self.consecutive = 0
        self.pose = None
        self.tilt_since = None
        self._enter(t, State.WAITING)

    def update(self, t):
        """Advance to time t [s]; return the (linear [m/s], angular [rad/s]) command to publish."""
        c = self.config
        if self.t_start is None:
            self.t_start = t
            self.state_since = t
        dt = 0.0 if self.t_last is None else max(t - self.t_last, 0.0)
        if self.state in (State.DRIVING, State.BACKING_UP, State.TURNING):
            self.time_collected_s += dt
        self.t_last = t

        if self.state != State.DONE and c.duration_s > 0 and t - self.t_start >= c.duration_s:
            self._log(t, "duration %.0f s reached" % c.duration_s)
            self._enter(t, State.DONE)
        if self.state in (State.DONE, State.FLIPPED):
            return self._out(0.0, 0.0)

        stale = self._stale_inputs(t)
        if stale:
            if self.state not in (State.WAITING, State.STALE):
                self._log(t, "stale input(s): %s: stopped" % ", ".join(stale))
                self._enter(t, State.STALE)
            return self._out(0.0, 0.0)
        if self.state in (State.WAITING, State.STALE):
            self._log(t, "inputs fresh: driving")
            self._enter(t, State.DRIVING)

        if self.state == State.DRIVING:
            if self.consecutive and t - self.drive_since >= c.drive_clear_s:
                self.consecutive = 0
            if self._stuck(t):
                self._start_reset(t, "stuck (odometry watchdog)")
            else:
                if t >= self.next_walk_t - self.grid_tolerance_s:
                    # One new command per hold period, on a fixed grid; after a pause restart the grid.
                    self._walk_cmd = self.walk.step()
                    self.next_walk_t += self.walk.config.dt_s
                    if self.next_walk_t <= t:
                        self.next_walk_t = t + self.walk.config.dt_s
                return self._out(*self._walk_cmd)
        if self.state == State.FLIPPED:
            return self._out(0.0, 0.0)

        m = self.maneuver
        reached = m["progress"] >= m["target"] - 1e-6      # 1e-6: float sums of odometry steps
        if reached or t >= m["timeout"]:
            how = "done" if reached else "timed out at %.2f of %.2f" % (
                m["progress"], m["target"])
            if m["kind"] == "backup":
                angle = self.pending_turn
                self._start_maneuver(t, "turn", abs(angle), abs(angle) / c.turn_speed_radps)
                self.maneuver["sign"] = 1.0 if angle >= 0 else -1.0
                self.message = "back-up %s; turning" % how
            else:
                self.resets += 1
                self._log(t, "reset manoeuvre #%d complete (turn %s): driving" % (self.resets, how))
                self._enter(t, State.DRIVING)
                return self.update(t)
        if self.state == State.BACKING_UP:
            return self._out(-c.backup_speed_mps, 0.0)
        return self._out(0.0, self.maneuver["sign"] * c.turn_speed_radps)

    def _stuck(self, t):
        c = self.config
        if c.stuck_distance_m <= 0 or t - self.drive_since < c.stuck_timeout_s or not self.odom_path:
            return False
        while len(self.odom_path) > 1 and self.odom_path[1][0] <= t - c.stuck_timeout_s:
            self.odom_path.popleft()
        t0, d0 = self.odom_path[0]
        if t0 > t - c.stuck_timeout_s + 0.5 * c.max_input_age_s:
            return False   # not a full window of odometry yet
        return self.distance_m - d0 < c.stuck_distance_m

    def _out(self, v, w):
        self.command = (float(v), float(w))
        return self.command

    @property
    def done(self):
        return self.state == State.DONE

    def status(self):
        """The fields of badgr_msgs/CollectorStatus (without the header)."""
        return {"state": int(self.state), "state_name": self.state.name,
                "time_collected_s": self.time_collected_s, "distance_m": self.distance_m,
                "collisions": self.collisions, "resets": self.resets, "flips": self.flips,
                "consecutive_collisions": self.consecutive, "linear_cmd_mps": self.command[0],
                "angular_cmd_radps": self.command[1], "message": self.message}

    def summary(self):
        """One-line progress summary for the log."""
        elapsed = 0.0 if self.t_start is None or self.t_last is None else self.t_last - self.t_start
        return ("collector: %s | %.0f s elapsed, %.0f s collected, %.1f m | collisions %d, resets %d, "
                "flips %d | last: %s" % (self.state.name, elapsed, self.time_collected_s, self.distance_m,
                                         self.collisions, self.resets, self.flips, self.message))
