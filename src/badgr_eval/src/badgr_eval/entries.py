"""The entries of experiment and improve-loop YAMLs, one validation per kind: worlds (a world type and seed,
or a world YAML), methods (a policy, its model, planner overrides) and detectors. Experiments
(``experiment``) and loops (``improve.config``) both validate through these, so an entry means the same and
is refused with the same message in either file.
"""
import os

from badgr_eval import schema as S
from badgr_eval.schema import ExperimentError

DETECTORS = ("lidar", "imu", "both")
POLICIES = ("badgr", "lidar", "naive")
#: the keys of every world entry; an experiment adds pairs, a loop the collection's detector
WORLD_KEYS = {"name", "type", "seed", "world"}
METHOD_KEYS = {"name", "policy", "model", "planner", "rtf", "camera"}
#: planner parameters the runner owns (set from the method's policy/model and from the episode).
PLANNER_RESERVED = ("policy", "model", "goal", "seed", "lockstep")


# ----------------------------------------------------------------------------------------------- detectors
def detector(where, v, error=ExperimentError):
    """One of DETECTORS (badgr_drivers' collision detectors: the LIDAR one, the IMU one, or both)."""
    if v not in DETECTORS:
        S.fail(where, "expected one of %s, got %r" % (", ".join(DETECTORS), v), error)
    return v


# ------------------------------------------------------------------------------------------------- worlds
def world(where, w, base_dir, extra_keys=(), error=ExperimentError):
    """A world entry: ``{type, seed}`` (seed default 0) or ``{world: a world YAML}`` (relative to
    ``base_dir``; it carries its own seed), and its name (default ``<type>_<seed>`` or the file's stem).
    ``extra_keys``: the caller's own keys. Returns ``{"name", "source"}``, source ``{"type", "seed"}`` or
    ``{"world": absolute path}``."""
    from badgr_sim import world as W
    S.mapping(where, w, WORLD_KEYS | set(extra_keys), error)
    if ("type" in w) == ("world" in w):
        S.fail(where, "give either type (+ seed) or world (a world YAML path), not %s"
               % ("both" if "type" in w else "neither"), error)
    if "type" in w:
        if w["type"] not in W.WORLD_TYPES:
            S.fail(where + ".type", "unknown world type %r (known: %s)"
                   % (w["type"], ", ".join(W.WORLD_TYPES)), error)
        seed = S.number(where + ".seed", w.get("seed", 0), lo=0, integer=True, error=error)
        source = {"type": w["type"], "seed": seed}
        default = "%s_%d" % (w["type"], seed)
    else:
        if "seed" in w:
            S.fail(where + ".seed", "a world YAML carries its own seed; drop seed", error)
        source = {"world": S.path(where + ".world", w["world"], base_dir, error=error)}
        default = os.path.splitext(os.path.basename(source["world"]))[0]
    return {"name": S.name(where + ".name", w.get("name", default), error), "source": source}


def worlds(where, items, base_dir, each=None, extra_keys=(), error=ExperimentError):
    """A non-empty list of world entries with distinct names. ``each(where_i, raw, entry)``, if given,
    returns the caller's record of entry i (default: the entry itself)."""
    out, seen = [], set()
    for i, w in enumerate(S.non_empty_list(where, items, "worlds", error)):
        wi = "%s[%d]" % (where, i)
        entry = world(wi, w, base_dir, extra_keys, error)
        S.unique(wi + ".name", entry["name"], seen, "world", error)
        out.append(each(wi, w, entry) if each else entry)
    return out


def load_world(where, source, error=ExperimentError):
    """The world description of a world entry's source (generated from its type and seed, or read)."""
    from badgr_sim import world as W
    if "type" in source:
        return W.generate(source["type"], source["seed"])
    import yaml
    try:
        return W.load(source["world"])
    except (OSError, W.WorldError, yaml.YAMLError, KeyError, TypeError) as e:
        S.fail(where + ".world", "cannot load %s: %s" % (source["world"], e), error)


# ------------------------------------------------------------------------------------------------ methods
def model_path(where, v, base_dir, error=ExperimentError):
    """A method's model: $(find PKG) as roslaunch substitutes it (a model shipped in a package, e.g.
    $(find badgr_planner)/models/general/model.pt), $VAR / ${VAR} expanded (models made outside the
    repository, e.g. experiments/self_improvement/), then a path relative to ``base_dir``."""
    if not isinstance(v, str):
        S.fail(where, "expected a path, got %r" % (v,), error)
    from badgr_learning.recipe_config import substitute_find

    def missing(pkg):
        S.fail(where, "%r: no ROS package %s (source the workspace)" % (v, pkg), error)
    expanded = os.path.expandvars(substitute_find(v, missing))
    if "$" in expanded:
        S.fail(where, "%r: environment variable not set" % v, error)
    return S.path(where, expanded, base_dir, must_exist=False, error=error)


def planner_overrides(where, over, planner=None, error=ExperimentError):
    """A method's planner parameters: scalars, none the runner sets, each a key of ``planner`` (the
    planner.yaml defaults; None: not checked)."""
    over = over or {}
    if not isinstance(over, dict):
        S.fail(where, "expected a mapping of planner parameters, got %r" % (over,), error)
    for k, v in over.items():
        if k in PLANNER_RESERVED:
            S.fail("%s.%s" % (where, k), "set by the runner (use the method's policy/model, the experiment's "
                   "seed and lockstep)", error)
        if planner is not None and k not in planner:
            S.fail("%s.%s" % (where, k), "not a parameter in badgr_planner/config/planner.yaml", error)
        if isinstance(v, (dict, list)):
            S.fail("%s.%s" % (where, k), "expected a scalar, got %r" % (v,), error)
    return dict(over)


def camera(where, v, error=ExperimentError):
    """A method's sim camera: one of badgr_learning.camera.CAMERAS (pinhole | fisheye), navigate.launch's
    camera_model; None: the model's (runner.method_camera)."""
    from badgr_learning.camera import CAMERAS
    if v is not None and v not in CAMERAS:
        S.fail(where, "expected one of %s, got %r" % (", ".join(CAMERAS), v), error)
    return v


def method(where, m, base_dir, planner=None, default_rtf=None, error=ExperimentError):
    """A method entry: its policy (POLICIES), name (default: the policy), model, planner overrides, rtf
    (default ``default_rtf``: a heavier policy may need a lower rtf than the baselines to keep its rate) and
    camera (the sim's; None: the model's, pinhole for the other policies).
    Returns ``{"name", "policy", "model", "planner", "rtf", "camera"}`` (model None: the policy's
    default)."""
    S.mapping(where, m, METHOD_KEYS, error)
    if m.get("policy") not in POLICIES:
        S.fail(where + ".policy", "expected one of %s, got %r" % (", ".join(POLICIES), m.get("policy")),
               error)
    model, rtf = m.get("model"), m.get("rtf")
    return {"name": S.name(where + ".name", m.get("name", m["policy"]), error), "policy": m["policy"],
            "model": None if model is None else model_path(where + ".model", model, base_dir, error),
            "planner": planner_overrides(where + ".planner", m.get("planner"), planner, error),
            "rtf": default_rtf if rtf is None else S.number(where + ".rtf", rtf, lo=0, error=error),
            "camera": camera(where + ".camera", m.get("camera"), error)}


def methods(where, items, base_dir, planner=None, default_rtf=None, error=ExperimentError):
    """A non-empty list of method entries (method()) with distinct names."""
    out, seen = [], set()
    for i, m in enumerate(S.non_empty_list(where, items, "methods", error)):
        mi = "%s[%d]" % (where, i)
        out.append(method(mi, m, base_dir, planner, default_rtf, error))
        S.unique(mi + ".name", out[-1]["name"], seen, "method", error)
    return out
