#!/usr/bin/env bash
# Source the workspace (venv + devel) and run the given command.
set -e
# shellcheck disable=SC1091
. /badgr/scripts/env.sh
exec "$@"
