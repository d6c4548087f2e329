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


def load_ops():
    """Register the package's TorchScript operators (badgr::action_lstm, called by model.pt's planning
    module) in this Python process before a plain torch.jit.load of model.pt: lib/libbadgr_planner_ops.so
    in the devel or install space on CMAKE_PREFIX_PATH (badgr_learning's load_for_inference does the same
    for itself; importing badgr_planner.reference tries this). FileNotFoundError naming what to do when it
    is not built."""
    import torch
    try:
        torch.ops.badgr.action_lstm
        return
    except (AttributeError, RuntimeError):
        pass
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        path = os.path.join(prefix, 'lib', 'libbadgr_planner_ops.so')
        if prefix and os.path.isfile(path):
            torch.ops.load_library(path)
            return
    raise FileNotFoundError('libbadgr_planner_ops.so (the operator model.pt calls) not found under '
                            'CMAKE_PREFIX_PATH: build the workspace and source its setup')
