# Source this from bash to get the stack's environment: the venv, and the built workspace if present.
# Used by the Makefile, CI and docker; users may `source scripts/env.sh` too.
# ROS setup files reference unset variables: never source them under `set -u`.
case $- in *u*) _badgr_nounset=1; set +u;; *) _badgr_nounset=0;; esac
BADGR_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export BADGR_ROOT
VENV="${VENV:-$BADGR_ROOT/.venv}"
# shellcheck disable=SC1091
[ -f "$VENV/bin/activate" ] && . "$VENV/bin/activate"
if [ -f "$BADGR_ROOT/devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  . "$BADGR_ROOT/devel/setup.bash"
fi
export MUJOCO_GL="${MUJOCO_GL:-egl}"
export PYOPENGL_PLATFORM="${PYOPENGL_PLATFORM:-$MUJOCO_GL}"
export ROS_HOME="${ROS_HOME:-$BADGR_ROOT/.ros_home}"
[ "$_badgr_nounset" = 1 ] && set -u
unset _badgr_nounset
