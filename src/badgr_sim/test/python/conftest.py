import os
import sys

# The library is importable from the source tree without a built workspace.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src"))

from badgr_sim import glsetup  # noqa: E402

glsetup.choose_backend()
