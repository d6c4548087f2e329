"""The collector node's parameters, ROS-free: every private parameter split into the node's own, the random
walk's, the state machine's and the robot profile's, each checked (`split_params`); an unknown name, a bad
value or an impossible combination is a ValueError naming the parameter."""
import math

from badgr_learning.collector.random_walk import RandomWalkConfig
from badgr_learning.collector.state_machine import CollectorConfig
from badgr_learning.profile import TOP_KEYS as PROFILE_KEYS
from badgr_learning.profile import ProfileError, imu_mounting, validate_profile

# Parameters of this node (the rest belong to the random walk or the state machine).
NODE_PARAMS = {
    "robot": "sim",                 # profile name or path (logs); the profile's `simulated` picks sim/reset
    "seed": -1,                     # random seed of the walk and the manoeuvres; -1 = from the OS
    "rate_hz": 20.0,                # control loop and cmd_vel rate [Hz of ROS time]; a multiple of 1/dt_s
    "status_rate_hz": 1.0,          # collector/status rate [Hz of ROS time]
    "log_period_s": 30.0,           # one-line progress summary every this many wall-clock seconds
    "shutdown_grace_s": 1.0,        # after DONE keep publishing zero commands this long (ROS time), then exit
    "reset_service_timeout_s": 10.0,  # wait at most this long (wall) for sim/reset
    # Sim started paused (collect.launch with record:=true): un-pause it (sim/pause false) once every
    # entry {node: NAME, nodelets: [NAME, ...]} is ready: the nodelets (if any) are loaded in that nodelet
    # manager, and the node is connected to every publisher of every topic it subscribes to. So the first
    # split misses nothing (the recorder) and the detectors see the first IMU message (their manager);
    # [] = no gate. After start_gate_timeout_s wall seconds it starts anyway (warning).
    "start_gate": [],
    "start_gate_timeout_s": 60.0,
}
WALK_KEYS = set(RandomWalkConfig.param_names())


def gate_entries(raw):
    """~start_gate checked: a list of {node: NAME, nodelets: [NAME, ...]} (nodelets optional), names
    absolute."""
    def name(v, what):
        if not isinstance(v, str) or not v.startswith("/"):
            raise ValueError("~start_gate: %s must be an absolute node name, got %r" % (what, v))
        return v
    if not isinstance(raw, list):
        raise ValueError("~start_gate must be a list of {node: NAME, nodelets: [NAME, ...]}, got %r" % (raw,))
    entries = []
    for e in raw:
        if not isinstance(e, dict) or "node" not in e or set(e) - {"node", "nodelets"}:
            raise ValueError("~start_gate: each entry is {node: NAME, nodelets: [NAME, ...]}, got %r" % (e,))
        nodelets = e.get("nodelets", [])
        if not isinstance(nodelets, list):
            raise ValueError("~start_gate: nodelets of %r must be a list, got %r" % (e["node"], nodelets))
        entries.append({"node": name(e["node"], "node"),
                        "nodelets": [name(n, "nodelet of %s" % e["node"]) for n in nodelets]})
    return entries


def split_params(raw):
    """The node's private parameters (a dict, as rospy.get_param("~") gives them) -> (node settings dict,
    RandomWalkConfig, CollectorConfig). The profile gives `simulated`, the topics and the IMU mounting."""
    node = dict(NODE_PARAMS)
    walk, machine, prof = {}, {}, {}
    machine_keys = {f for f in CollectorConfig.__dataclass_fields__ if f != "sim"}
    unknown = []
    for k, v in raw.items():
        if k in NODE_PARAMS:
            node[k] = v
        elif k in WALK_KEYS:
            walk[k] = v
        elif k in machine_keys:
            machine[k] = v
        elif k in PROFILE_KEYS:
            prof[k] = v
        else:
            unknown.append(k)
    if unknown:
        raise ValueError("unknown parameter(s) ~%s; known: %s" % (
            ", ~".join(sorted(unknown)),
            ", ".join(sorted(set(NODE_PARAMS) | WALK_KEYS | machine_keys | set(PROFILE_KEYS)))))
    if not isinstance(node["robot"], str) or not node["robot"]:
        raise ValueError("~robot must be a robot profile name or path, got %r" % (node["robot"],))
    try:
        validate_profile(prof, "robot profile (~)")
        imu = prof.get("imu", {})
        flip_off = machine.get("flip_tilt_rad", 1.0) == 0
        node["imu_mounting"] = None if (imu.get("mounting") == "tf" and flip_off) else imu_mounting(imu)
    except ProfileError as e:
        raise ValueError(str(e))
    node["simulated"] = bool(prof.get("simulated", node["robot"] == "sim"))
    topics = prof.get("topics", {})
    defaults = (("cmd_vel", "cmd_vel"), ("odometry", "odometry/filtered"), ("imu", "imu/data"))
    node["topics"] = {k: topics.get(k, d) for k, d in defaults}
    node["start_gate"] = gate_entries(node["start_gate"])
    if node["start_gate"] and not node["simulated"]:
        raise ValueError("~start_gate only applies to robot 'sim' (it un-pauses the simulator)")
    for k in ("rate_hz", "status_rate_hz", "log_period_s", "shutdown_grace_s", "reset_service_timeout_s",
              "start_gate_timeout_s"):
        v = node[k]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ValueError("~%s must be a number > 0, got %r" % (k, v))
        node[k] = float(v)
    if isinstance(node["seed"], bool) or not isinstance(node["seed"], int):
        raise ValueError("~seed must be an integer (-1 = random), got %r" % (node["seed"],))
    machine["sim"] = node["simulated"]
    walk_cfg = RandomWalkConfig.from_dict(walk)
    # Commands change only on control ticks: each random-walk command is held exactly dt_s (one dataset
    # step) only if dt_s is a whole number of control periods.
    ticks = node["rate_hz"] * walk_cfg.dt_s
    if abs(ticks - round(ticks)) > 1e-6 or round(ticks) < 1:
        raise ValueError("~rate_hz (%g Hz) must be a multiple of 1/dt_s (%g Hz) so every command is held "
                         "exactly dt_s = %g s" % (node["rate_hz"], 1.0 / walk_cfg.dt_s, walk_cfg.dt_s))
    return node, walk_cfg, CollectorConfig.from_dict(machine)
