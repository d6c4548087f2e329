"""Keeps the planner at its rate: lowers the simulator's real-time factor while the planner falls behind.

The planner reports the rate it achieved over the last second of sim time in every Plan (`rate_hz`). At a
real-time factor the machine cannot carry (a slow CPU, several episodes side by side) it falls below its
target, and the episode no longer measures the method at its rate. The guard watches those reports and,
after `patience` consecutive plans below `tolerance` x target, lowers the cap: rtf x rate / target (the
factor that would have let it keep up), x `margin`, at most halving it per step and never below `min_rtf`;
then it waits `settle` plans (the planner's one-second window refills) before judging again. The episode
sets the new cap on the simulator's live `~rtf` parameter; the record keeps every change.
"""


class RtfGuard:
    def __init__(self, rtf, target_hz, tolerance=0.95, patience=4, settle=8, margin=0.9, min_rtf=0.1):
        if not rtf > 0 or not target_hz > 0:
            raise ValueError("RtfGuard needs rtf > 0 and target_hz > 0 (got %r, %r)" % (rtf, target_hz))
        self.rtf = float(rtf)
        self.target_hz = float(target_hz)
        self.tolerance, self.patience, self.settle = tolerance, int(patience), int(settle)
        self.margin, self.min_rtf = margin, min_rtf
        self.changes = []          # [(sim time [s], new rtf, the rate that caused it [Hz])]
        self._below = []           # consecutive rates below the tolerance
        self._wait = settle        # plans to ignore first: the planner's rate window fills at start-up

    def on_plan(self, t, rate_hz):
        """A Plan's achieved rate at sim time t; returns the new rtf when the cap must change, else None."""
        if self._wait > 0:
            self._wait -= 1
            return None
        if not rate_hz or rate_hz <= 0 or rate_hz >= self.tolerance * self.target_hz:
            self._below = []
            return None
        self._below.append(float(rate_hz))
        if len(self._below) < self.patience or self.rtf <= self.min_rtf:
            return None
        worst = min(self._below)
        new = max(self.min_rtf, self.rtf * max(0.5, min(1.0, worst / self.target_hz) * self.margin))
        self._below = []
        self._wait = self.settle
        if new >= self.rtf:
            return None
        self.rtf = new
        self.changes.append((round(float(t), 2), round(new, 3), round(worst, 2)))
        return new
