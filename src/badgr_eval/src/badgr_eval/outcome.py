"""Outcome of one episode from the simulator's ground truth and the planner's messages (ROS-free).

The ROS shell (badgr_eval.episode) feeds an EpisodeMonitor with plain values; every time is sim time
(ground-truth stamps). Outcomes, first one wins:

    goal       the planner reports goal_reached (Plan.goal_reached or state GOAL_REACHED); the true
               distance to the goal then is recorded, and success_gt = it is <= goal radius + GPS allowance
    collision  the first ground-truth contact of the robot with an obstacle (in_contact), or a flip
    trapped    the planner declares it (Plan.state TRAPPED, or its "planner: trapped" log line), or the robot
               stays within trapped_distance_m (0.5 m) of where it was for trapped_window_s (20 s)
    timeout    sim_time_cap_s of sim time since the episode started without another outcome
    error      set by the shell (a process died, the launch failed, the wall-clock guard), or here: the
               planner stopped for stale inputs for stale_error_s (10 s) without a break

The episode starts at the planner's first Plan message (the sim runs while the planner loads its model).
"""
import collections
import math

# badgr_msgs/Plan.state
STATE_PLANNING, STATE_RECOVERING, STATE_TRAPPED, STATE_GOAL_REACHED, STATE_STOPPED = 0, 1, 2, 3, 4
# badgr_msgs/SimGroundTruth.terrain
TERRAIN_NAMES = {0: "concrete", 1: "grass", 2: "tall_grass", 3: "thick_grass", 4: "dirt"}
OUTCOMES = ("goal", "collision", "trapped", "timeout", "error")


class EpisodeMonitor:
    def __init__(self, goal_xy, goal_radius_m=2.0, gps_allowance_m=2.74, sim_time_cap_s=120.0,
                 trapped_window_s=20.0, trapped_distance_m=0.5, stale_error_s=10.0, path_step_m=0.1):
        self.goal = (float(goal_xy[0]), float(goal_xy[1]))
        self.goal_radius_m = goal_radius_m
        self.gps_allowance_m = gps_allowance_m
        self.cap_s = sim_time_cap_s
        self.window_s = trapped_window_s
        self.trapped_m = trapped_distance_m
        self.stale_error_s = stale_error_s
        self.path_step_m = path_step_m
        self.outcome = None
        self.reason = ""
        self.t_start = None          # sim time of the first plan
        self.t = None                # newest ground-truth stamp
        self.t_end = None
        self.pose = None             # newest (x, y)
        self.path = []               # subsampled every path_step_m
        self.path_length_m = 0.0
        self.terrain_m = collections.Counter()
        self.collisions = []
        self.collision_events = 0
        self.bumpiness = []
        self.plan_times = []
        self.reported_rates = []
        self.stale_stops = 0
        self.stale_since = None
        self.stale_reason = ""
        self.recoveries = 0
        self.recovering = False
        self.planner_goal_distance_m = None
        self.goal_true_distance_m = None
        self.time_to_goal_s = None
        self._window = collections.deque()   # (t, x, y) every 0.25 s of sim time
        self._last_terrain = None
        self._detector_on = False
        self._slot = 0

    # ------------------------------------------------------------------------------------------ inputs
    def on_ground_truth(self, t, x, y, in_contact=False, contact_geom="", terrain=0, flipped=False):
        self.t = t
        if self.outcome is not None:
            return
        if self.t_start is None:
            self.pose = (x, y)
            self._last_terrain = terrain
            return
        if not self.path:
            self.path.append(self.pose or (x, y))
        last = self.path[-1]
        d = math.hypot(x - last[0], y - last[1])
        if d >= self.path_step_m:
            self.path.append((x, y))
            self.path_length_m += d
            # the segment's length is counted on the terrain under its end point
            self.terrain_m[TERRAIN_NAMES.get(int(terrain), str(terrain))] += d
        self.pose = (x, y)
        slot = int((t - self.t_start) / 0.25 + 1e-6)   # one sample per 0.25 s slot of sim time
        if slot != self._slot:
            self._slot = slot
            self._window.append((t, x, y))
        if in_contact:
            self.collisions.append({"t_s": round(t - self.t_start, 3), "x": round(x, 3), "y": round(y, 3),
                                    "geom": contact_geom})
            return self._decide("collision", "contact with %s" % (contact_geom or "an obstacle"))
        if flipped:
            return self._decide("collision", "flipped (no obstacle contact reported)")
        self._check_time()

    def on_plan(self, t, goal_reached=False, state=STATE_PLANNING, stop_reason="", rate_hz=0.0,
                goal_distance_m=None):
        """A badgr_msgs/Plan received at sim time t (its stamp, or the newest ground-truth stamp)."""
        if self.outcome is not None:
            return
        if t is None:
            t = self.t
        if t is None:
            return
        if self.t is None:
            self.t = t
        if self.t_start is None:
            self.t_start = t
            if self.pose is not None:
                self.path = [self.pose]
                self._window.append((t, self.pose[0], self.pose[1]))
        if goal_distance_m is not None and goal_distance_m > 0:
            self.planner_goal_distance_m = float(goal_distance_m)
        if rate_hz and rate_hz > 0:
            self.reported_rates.append(float(rate_hz))
        if goal_reached or state == STATE_GOAL_REACHED:
            self.t = max(self.t if self.t is not None else t, t)
            self.goal_true_distance_m = self.true_distance()
            self.time_to_goal_s = t - self.t_start
            return self._decide("goal", "planner reported goal reached (GPS %.2f m, true %.2f m)"
                                % (self.planner_goal_distance_m or float("nan"), self.goal_true_distance_m))
        if state == STATE_TRAPPED:
            return self._decide("trapped", "planner declared trapped%s"
                                % (": " + stop_reason if stop_reason else ""))
        if state == STATE_STOPPED:
            if "stale" in stop_reason:
                self._stale(t, stop_reason)
            return self._check_time()
        # planning or recovering: inputs are fresh
        self.plan_times.append(t)
        self.stale_since = None
        if state == STATE_RECOVERING and not self.recovering:
            self.recoveries += 1
        self.recovering = state == STATE_RECOVERING
        self._check_time()

    def on_log(self, t, text):
        """A planner line from /rosout (fallback while Plan.state is not filled in)."""
        if self.outcome is not None or self.t_start is None:
            return
        if text.startswith("planner: trapped"):
            return self._decide("trapped", "planner declared trapped: %s" % text[len("planner: "):])
        if "stopped: stale inputs" in text:
            self._stale(t if t is not None else self.t, text.split("stopped: ", 1)[1])
        elif "rotating in place" in text and not self.recovering:
            self.recoveries += 1
            self.recovering = True
        self._check_time()

    def on_bumpiness(self, t, angular_speed_radps):
        if self.outcome is None and self.t_start is not None:
            self.bumpiness.append(float(angular_speed_radps))

    def on_collision_event(self, t, collision=True):
        """events/collision: the detectors' reports; onsets of collision = true are counted."""
        if self.outcome is None and self.t_start is not None and collision and not self._detector_on:
            self.collision_events += 1
        self._detector_on = bool(collision)

    def fail(self, reason):
        """An error found by the shell (process died, launch failed, wall-clock guard)."""
        self._decide("error", reason)

    # ------------------------------------------------------------------------------------------- logic
    def _stale(self, t, reason):
        if self.stale_since is None:
            self.stale_since = t
            # inputs still arriving while the planner starts are not counted as stops
            self.stale_stops += 1 if self.plan_times else 0
            self.stale_reason = reason
        elif t is not None and t - self.stale_since >= self.stale_error_s:
            self._decide("error", "planner stopped for stale inputs for %.1f s of sim time: %s"
                         % (t - self.stale_since, self.stale_reason))

    def _check_time(self):
        if self.outcome is not None or self.t_start is None or self.t is None:
            return
        t = self.t
        if self.stale_since is not None and t - self.stale_since >= self.stale_error_s:
            return self._decide("error", "planner stopped for stale inputs for %.1f s of sim time: %s"
                                % (t - self.stale_since, self.stale_reason))
        while len(self._window) > 1 and t - self._window[1][0] >= self.window_s:
            self._window.popleft()
        if self._window and t - self._window[0][0] >= self.window_s:
            t0, x0, y0 = self._window[0]
            if all(math.hypot(x - x0, y - y0) < self.trapped_m for _, x, y in self._window) and \
                    math.hypot(self.pose[0] - x0, self.pose[1] - y0) < self.trapped_m:
                return self._decide("trapped", "moved less than %.2f m in %.0f s of sim time"
                                    % (self.trapped_m, self.window_s))
        if t - self.t_start >= self.cap_s:
            return self._decide("timeout", "sim-time cap of %.0f s" % self.cap_s)

    def _decide(self, outcome, reason):
        if self.outcome is None:
            self.outcome, self.reason = outcome, reason
            self.t_end = self.t
            if self.pose is not None and (not self.path or self.path[-1] != self.pose):
                if self.path:
                    self.path_length_m += math.hypot(self.pose[0] - self.path[-1][0],
                                                     self.pose[1] - self.path[-1][1])
                self.path.append(self.pose)

    # ------------------------------------------------------------------------------------------ output
    def true_distance(self):
        if self.pose is None:
            return None
        return math.hypot(self.goal[0] - self.pose[0], self.goal[1] - self.pose[1])

    def sim_time_s(self):
        if self.t_start is None:
            return 0.0
        end = self.t_end if self.t_end is not None else self.t
        return max(0.0, end - self.t_start)

    def planner_rate_hz(self):
        """Planning steps per second of sim time (Plans with state planning / recovering)."""
        ts = self.plan_times
        if len(ts) < 2 or ts[-1] <= ts[0]:
            return None
        return (len(ts) - 1) / (ts[-1] - ts[0])

    def success_gt(self):
        return (self.outcome == "goal" and self.goal_true_distance_m is not None
                and self.goal_true_distance_m <= self.goal_radius_m + self.gps_allowance_m)

    def result(self):
        total = sum(self.terrain_m.values())
        rates = sorted(self.reported_rates)
        return {
            "outcome": self.outcome,
            "reason": self.reason,
            "success_gt": bool(self.success_gt()),
            "sim_time_s": round(self.sim_time_s(), 3),
            "time_to_goal_s": None if self.time_to_goal_s is None else round(self.time_to_goal_s, 3),
            "goal_true_distance_m": _r(self.goal_true_distance_m),
            "final_distance_m": _r(self.true_distance()),
            "planner_goal_distance_m": _r(self.planner_goal_distance_m),
            "path": [[round(x, 2), round(y, 2)] for x, y in self.path],
            "path_length_m": round(self.path_length_m, 3),
            "collisions": self.collisions,
            "collision_events": self.collision_events,
            "bumpiness_mean_radps": _r(sum(self.bumpiness) / len(self.bumpiness)
                                       if self.bumpiness else None, 5),
            "bumpiness_samples": len(self.bumpiness),
            "terrain_fraction": ({k: round(v / total, 4) for k, v in sorted(self.terrain_m.items())}
                                 if total else {}),
            "planner_rate_hz": _r(self.planner_rate_hz()),
            "planner_rate_reported_hz": _r(rates[len(rates) // 2] if rates else None),
            "planning_steps": len(self.plan_times),
            "stale_input_stops": self.stale_stops,
            "recoveries": self.recoveries,
        }


def _r(v, nd=3):
    return None if v is None else round(float(v), nd)
