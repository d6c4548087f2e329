"""The package's C++ tools (badgr_planner_bench, _replay, _agreement) and its TorchScript operator library
(libbadgr_planner_ops.so, what the shipped model.pt calls) as built by this workspace."""
import os


def find_tool(name):
    """Path of the C++ tool `name` in the devel or install space on CMAKE_PREFIX_PATH; FileNotFoundError
    naming what to do when the workspace is not built or not sourced."""
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        path = os.path.join(prefix, 'lib', 'badgr_planner', name)
        if prefix and os.access(path, os.X_OK):
            return path
    raise FileNotFoundError('%s not found under CMAKE_PREFIX_PATH: build the workspace and source its setup'
                            % name)


OPS_LIBRARY = 'libbadgr_planner_ops.so'
OPS_LIBRARY_ENV = 'BADGR_PLANNER_OPS'


def _ops_loaded():
    import torch
    try:
        torch.ops.badgr.action_lstm
    except (AttributeError, RuntimeError):
        return False
    return True


def ops_library_path():
    """The package's operator library: $BADGR_PLANNER_OPS if set, else the first lib/libbadgr_planner_ops.so
    under CMAKE_PREFIX_PATH (the workspace's devel or install space once its setup is sourced), else the
    first one on LD_LIBRARY_PATH. FileNotFoundError naming what to do when none is found."""
    explicit = os.environ.get(OPS_LIBRARY_ENV)
    if explicit:
        if not os.path.isfile(explicit):
            raise FileNotFoundError('%s=%s: no such file' % (OPS_LIBRARY_ENV, explicit))
        return explicit
    dirs = [os.path.join(p, 'lib') for p in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep) if p]
    dirs += [p for p in os.environ.get('LD_LIBRARY_PATH', '').split(os.pathsep) if p]
    for d in dirs:
        path = os.path.join(d, OPS_LIBRARY)
        if os.path.isfile(path):
            return path
    raise FileNotFoundError(
        'the planning model (model.pt, PlanningModule) runs badgr::action_lstm, an operator of '
        'badgr_planner\'s %s, which was not found (%s unset; not in lib/ under CMAKE_PREFIX_PATH nor on '
        'LD_LIBRARY_PATH): build the workspace (scripts/build) and source devel/setup.bash (scripts/env.sh)'
        % (OPS_LIBRARY, OPS_LIBRARY_ENV))


def load_ops(required=True):
    """Register the package's TorchScript operators (badgr::action_lstm, called by model.pt's planning
    module) in this process, once: needed before tracing a PlanningModule or a plain torch.jit.load of a
    model.pt that holds one (badgr_learning's load_for_inference calls it; importing badgr_learning.model or
    badgr_planner.reference tries it, required=False). Returns whether they are registered; raises when not
    and `required`."""
    if _ops_loaded():
        return True
    try:
        import torch
        path = ops_library_path()
        torch.ops.load_library(path)
        if not _ops_loaded():
            raise RuntimeError('%s loaded but registered no badgr::action_lstm' % path)
    except (OSError, RuntimeError):
        if required:
            raise
        return False
    return True
