"""The sim node's parameters, read and validated without ROS: one job, from the node's private parameters
(a plain dict, as ``rospy.get_param("~")`` returns them) to a ``NodeSettings`` and its world.

Every ``SimConfig`` field is taken from a parameter of the same name; the node's own parameters are listed
in ``NodeSettings``. An impossible value is a ``SettingsError`` naming the parameter: the node refuses to
start with it. ``parse_rtf`` is the one rule for ``rtf``, at start and when the node rereads it live.
"""
import math
from dataclasses import dataclass, field, fields

from . import world as W
from .lockstep import Lockstep, LockstepError
from .simulator import ConfigError, SimConfig


class SettingsError(ValueError):
    """A sim node parameter that cannot be used (the message names it)."""


@dataclass
class NodeSettings:
    """What the node needs beside the simulator's ``SimConfig``; the defaults are the node's."""
    config: SimConfig
    world: str = "urban"                 # a world type or a world YAML file (W.from_spec)
    world_seed: int = 0                  # seed of a generated world; defaults to the config's (noise) seed
    # base of relative `world` and `save_world` paths: roslaunch runs nodes in ROS_HOME, so sim.launch passes
    # the directory roslaunch was started from ($(optenv PWD))
    caller_dir: str = ""
    start: dict = field(default_factory=dict)   # {x, y, yaw} overriding the world's start [m, m, rad]
    save_world: str = ""                 # write the world description YAML here ("" = not written)
    rtf: float = 1.0                     # real-time-factor cap; 0 = as fast as possible
    auto_reset_on_flip: bool = False
    publish_ground_truth: bool = True
    start_paused: bool = False
    # lockstep with a planner (badgr_sim.lockstep): stop every lockstep_period_s of sim time until the planner
    # answers; its command takes effect latency_s of sim time later
    lockstep: bool = False
    lockstep_period_s: float = 0.25      # the planner's control period (navigate.launch: 1 / rate) [s]
    latency_s: float = 0.05              # sim time from a tick to its command taking effect [s]
    lockstep_timeout_s: float = 10.0     # wall time to wait for one answer before ending with an error [s]
    lockstep_start_timeout_s: float = 120.0  # the same for the first answer (the planner loads its model) [s]


def parse_rtf(raw):
    """``rtf`` as a float >= 0 (0 = as fast as possible); anything else is a SettingsError."""
    try:
        v = float(raw)
    except (TypeError, ValueError):
        v = float("nan")
    if not (v >= 0 and math.isfinite(v)):
        raise SettingsError("rtf must be >= 0 (0 = as fast as possible), got %r" % (raw,))
    return v


def read(params):
    """``NodeSettings`` from the node's private parameters ``params`` (a dict; absent keys take defaults).
    Raises SettingsError naming the parameter (a bad ``SimConfig`` value: ConfigError's message)."""
    cfg = {f.name: params[f.name] for f in fields(SimConfig) if f.name in params}
    try:
        config = SimConfig.from_dict(cfg)
    except (ConfigError, ValueError, TypeError) as e:
        raise SettingsError("bad parameter: %s" % e)
    start = {}
    for key in ("x", "y", "yaw"):
        val = params.get("start_" + key, "")
        if val != "":
            try:
                start[key] = float(val)
            except (TypeError, ValueError):
                raise SettingsError("start_%s must be a number or empty, got %r" % (key, val))
    try:
        world_seed = int(params.get("world_seed", config.seed))
    except (TypeError, ValueError):
        raise SettingsError("world_seed must be an integer, got %r" % (params.get("world_seed"),))
    lockstep = _lockstep(params, config)
    return NodeSettings(**lockstep, config=config, world=str(params.get("world", "urban")),
                        world_seed=world_seed,
                        caller_dir=str(params.get("caller_dir", "")), start=start,
                        save_world=str(params.get("save_world", "") or ""),
                        rtf=parse_rtf(params.get("rtf", 1.0)),
                        auto_reset_on_flip=bool(params.get("auto_reset_on_flip", False)),
                        publish_ground_truth=bool(params.get("publish_ground_truth", True)),
                        start_paused=bool(params.get("start_paused", False)))


def _lockstep(params, config):
    """The lockstep parameters (NodeSettings' lockstep fields), checked against each other and the sim's
    control period (``config``); SettingsError naming the parameter."""
    defaults = NodeSettings(config=config)
    out = {"lockstep": bool(params.get("lockstep", False))}
    for key in ("lockstep_period_s", "latency_s", "lockstep_timeout_s", "lockstep_start_timeout_s"):
        raw = params.get(key, getattr(defaults, key))
        try:
            out[key] = float(raw)
        except (TypeError, ValueError):
            raise SettingsError("%s must be a number, got %r" % (key, raw))
    for key in ("lockstep_timeout_s", "lockstep_start_timeout_s"):
        if not (out[key] > 0 and math.isfinite(out[key])):
            raise SettingsError("%s must be > 0 [s of wall time], got %r" % (key, out[key]))
    if out["lockstep"]:
        if bool(params.get("start_paused", False)):
            raise SettingsError("start_paused cannot be used with lockstep (the planner paces the simulator)")
        try:
            Lockstep(out["lockstep_period_s"], out["latency_s"], config.control_period_s)
        except LockstepError as e:
            raise SettingsError(str(e))
    return out


def build_world(settings):
    """The world the settings name, with their start overrides applied. Raises SettingsError naming the
    world spec when it cannot be built (a missing file, an unknown type, a bad YAML)."""
    try:
        world = W.from_spec(settings.world, settings.world_seed, settings.caller_dir)
    except (W.WorldError, OSError, KeyError, TypeError, ValueError) as e:
        raise SettingsError("cannot build world %r: %s" % (settings.world, e))
    world["start"].update(settings.start)
    return world


def save_world_path(settings):
    """The absolute path ``save_world`` names (relative: against ``caller_dir``), or "" when not set."""
    return W.resolve_path(settings.save_world, settings.caller_dir) if settings.save_world else ""
