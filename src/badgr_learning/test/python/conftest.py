"""Shared fixtures of the export / dataset / model / training tests (no roscore needed)."""

import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, '..', '..', 'src')
if SRC not in sys.path:  # tests also run from a plain checkout with only badgr_msgs built
    sys.path.insert(0, SRC)


@pytest.fixture
def msgs():
    """badgr_msgs (needs the workspace built and sourced)."""
    return pytest.importorskip('badgr_msgs.msg')
