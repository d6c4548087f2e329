"""SimConfig.ground_truth_enabled false (what `generate` runs with): no ground-truth samples, and every
sensor sample identical to a run with it on (the contact check it skips only feeds ground truth)."""
import numpy as np

from badgr_sim import world as W
from badgr_sim.simulator import SimConfig, Simulator


def _drive(gt):
    sim = Simulator(W.generate("wall", 0), SimConfig(seed=4, camera_enabled=False, ground_truth_enabled=gt))
    out = []
    for k in range(300):     # 3 s at 1 m/s towards the wall, turning a little: contacts included
        out.append(sim.step((1.0, 0.2 * np.sin(k / 30.0))))
    sim.close()
    return out


def test_ground_truth_off_changes_no_sensor_sample():
    on, off = _drive(True), _drive(False)
    assert sum(len(r.ground_truth) for r in on) == 150      # 3 s at 50 Hz
    assert sum(len(r.ground_truth) for r in off) == 0
    for a, b in zip(on, off):
        assert a.time == b.time
        for x, y in zip(a.imu, b.imu):
            np.testing.assert_array_equal(x.linear_acceleration, y.linear_acceleration)
            np.testing.assert_array_equal(x.orientation_wxyz, y.orientation_wxyz)
        assert [(o.x, o.y, o.yaw, o.v) for o in a.odom] == [(o.x, o.y, o.yaw, o.v) for o in b.odom]
        for x, y in zip(a.scan, b.scan):
            np.testing.assert_array_equal(x.ranges, y.ranges)
