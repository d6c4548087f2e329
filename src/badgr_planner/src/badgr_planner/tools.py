"""The package's C++ tools (badgr_planner_bench, _replay, _agreement) as built by this workspace."""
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
