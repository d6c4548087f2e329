"""Pick a headless OpenGL backend for MuJoCo before it is imported: EGL, else OSMesa."""
import os
import subprocess
import sys

_PROBE = "import mujoco; c = mujoco.GLContext(8, 8); c.make_current(); c.free()"


def choose_backend(candidates=("egl", "osmesa")):
    """Keep MUJOCO_GL if the user set it; otherwise use the first backend whose context can be created.
    Returns the chosen name, or None if none works (rendering will then fail with MuJoCo's own error)."""
    if "mujoco" in sys.modules:
        return os.environ.get("MUJOCO_GL")
    if os.environ.get("MUJOCO_GL"):
        return os.environ["MUJOCO_GL"]
    for name in candidates:
        env = dict(os.environ, MUJOCO_GL=name, PYOPENGL_PLATFORM=name)
        try:
            ok = subprocess.run([sys.executable, "-c", _PROBE], env=env, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, timeout=60).returncode == 0
        except (OSError, subprocess.TimeoutExpired):
            ok = False
        if ok:
            os.environ["MUJOCO_GL"] = name
            os.environ["PYOPENGL_PLATFORM"] = name
            return name
    return None
