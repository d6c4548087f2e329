"""Lockstep with a planner, without ROS: when the simulator stops for the planner and when an answered
command takes effect.

The simulator advances one planner period (``period_s``, the planner's 1 / rate), stops at its end T (a
tick) and waits for the planner's command for T; the command takes effect ``latency_s`` of sim time after T
(the modelled planning and transport delay), on the first control step at or after T + latency_s. Tick k
falls on the control step nearest k x period_s, so ticks never drift and a period that is no multiple of
the control step alternates its lengths by one step. Everything here is sim time: a rerun is identical.
"""
import math


class LockstepError(ValueError):
    """A lockstep setting that cannot be used (the message names it)."""


class Lockstep:
    """Tick times and the commands waiting for their latency; see the module docstring."""

    def __init__(self, period_s, latency_s, control_period_s):
        if not (math.isfinite(control_period_s) and control_period_s > 0):
            raise LockstepError("control period must be > 0, got %r" % (control_period_s,))
        if not (math.isfinite(period_s) and period_s >= control_period_s):
            raise LockstepError("lockstep_period_s must be >= the sim's control period %g s, got %r"
                                % (control_period_s, period_s))
        if not (math.isfinite(latency_s) and 0 <= latency_s <= 1.0):
            raise LockstepError("latency_s must be in [0, 1] s, got %r" % (latency_s,))
        self.period_s = float(period_s)
        self.latency_s = float(latency_s)
        self.control_period_s = float(control_period_s)
        self._eps = 0.5 * self.control_period_s
        self._k = 0
        self._pending = []            # [(sim time it takes effect [s], (linear, angular))], in time order

    def tick_time(self, k):
        """Sim time of tick k: the control step nearest k x period_s [s]."""
        return round(k * self.period_s / self.control_period_s) * self.control_period_s

    def at_tick(self, t):
        """True when sim time t is the next tick (the simulator stops there for the planner)."""
        return t + self._eps >= self.tick_time(self._k)

    def answered(self, t, cmd):
        """The planner's command ``cmd`` for the tick at sim time t; the next tick comes one period on."""
        self._pending.append((t + self.latency_s, cmd))
        self._k += 1

    def due(self, t):
        """The command to set before the control step starting at sim time t (the newest one whose latency
        has passed), or None."""
        cmd = None
        while self._pending and self._pending[0][0] <= t + 1e-6:     # float noise of sim times only
            cmd = self._pending.pop(0)[1]
        return cmd
