"""Feeds the episode monitor in sim-time order (lockstep): one job, no ROS.

rospy delivers each topic on its own thread, so the monitor may see ground truth of a later sim time
before the Plan that ended the episode (in lockstep the simulator runs on as soon as the planner has
answered): the goal's true distance and the path's last point would then depend on thread timing. Here
messages wait until both streams, ground truth and plans, have passed their stamp, and leave in stamp order
(ground truth first at equal stamps: a plan is made on the state of its stamp). The monitor then sees the
same sequence on every rerun.
"""
import heapq
import itertools

GROUND_TRUTH, PLAN = "ground_truth", "plan"
#: at equal stamps, the ground truth goes first (the rank of each stream; the others go last)
_RANK = {GROUND_TRUTH: 0, PLAN: 1}


class StampOrder:
    """Holds messages of named streams and releases them in stamp order once GROUND_TRUTH and PLAN have
    both reached their stamp; other streams (events) only follow along."""

    def __init__(self, deliver):
        """``deliver(stream, stamp, payload)``: called for each released message, in order."""
        self.deliver = deliver
        self._heap = []
        self._newest = {GROUND_TRUTH: None, PLAN: None}
        self._seq = itertools.count()

    def add(self, stream, stamp, payload):
        """A message of ``stream`` stamped ``stamp`` [s of sim time]; releases what it makes due."""
        heapq.heappush(self._heap, (stamp, _RANK.get(stream, 2), next(self._seq), stream, payload))
        if stream in self._newest and (self._newest[stream] is None or stamp > self._newest[stream]):
            self._newest[stream] = stamp
        self._release()

    def _release(self):
        if any(v is None for v in self._newest.values()):
            return
        mark = min(self._newest.values())
        while self._heap and self._heap[0][0] <= mark:
            stamp, _, _, stream, payload = heapq.heappop(self._heap)
            self.deliver(stream, stamp, payload)

    def pending(self):
        """Messages still held [-]."""
        return len(self._heap)
