"""collect.launch's start gate against the detectors it loads (the bringup's launch file read by
roslaunch.config; the gate's parsing is badgr_learning.collector.params)."""
import os

from badgr_learning.collector import params as node_params


def test_start_gate_waits_for_the_detectors_collect_launch_loads():
    # collect.launch's gate (record in sim) names the recorder and the detectors' manager with exactly the
    # nodelets detectors.launch loads into it: a detector missing from the gate could start after the sim
    # and label the first split late.
    import roslaunch.config
    import rospkg
    launch = os.path.join(rospkg.RosPack().get_path("badgr"), "launch", "collect.launch")
    for detector in ("lidar", "imu", "both"):
        cfg = roslaunch.config.load_config_default([(launch, ["detector:=" + detector])], None)
        gate = node_params.gate_entries(cfg.params["/collector/start_gate"].value)
        loaded = sorted("/" + n.name for n in cfg.nodes
                        if n.package == "nodelet" and n.args.split()[:1] == ["load"]
                        and n.args.split()[2] == "detector_manager")
        assert len(loaded) == (3 if detector == "both" else 2)
        assert [e["node"] for e in gate] == ["/recorder", "/detector_manager"]
        assert gate[0]["nodelets"] == [] and sorted(gate[1]["nodelets"]) == loaded
    cfg = roslaunch.config.load_config_default([(launch, ["record:=false"])], None)
    assert "/collector/start_gate" not in cfg.params
