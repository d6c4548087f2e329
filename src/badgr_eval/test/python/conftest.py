import os
import sys

# The library (and badgr_sim's, which it uses) importable from the source tree without a built workspace.
HERE = os.path.dirname(os.path.abspath(__file__))
for p in (os.path.join(HERE, "..", "..", "src"), os.path.join(HERE, "..", "..", "..", "badgr_sim", "src")):
    if p not in sys.path:
        sys.path.insert(0, p)


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: starts a ROS master or runs the simulator for long; "
                                       "`make test-fast` (scripts/test --fast) leaves it out")
