"""Shared fixtures of the export / dataset / model / training tests (no roscore needed)."""

import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, '..', '..', 'src')
if SRC not in sys.path:  # tests also run from a plain checkout with only badgr_msgs built
    sys.path.insert(0, SRC)


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: runs several trainings (left out by scripts/test --fast)")


@pytest.fixture
def msgs():
    """badgr_msgs (needs the workspace built and sourced)."""
    return pytest.importorskip('badgr_msgs.msg')


@pytest.fixture(scope='session')
def synthetic_bags(tmp_path_factory):
    """Two 8 s synthetic bags (a collision at 3 s, a reset, a bumpy second at 5 s) in one directory."""
    pytest.importorskip('badgr_msgs.msg')
    from badgr_learning.synthetic import write_synthetic_bag
    d = tmp_path_factory.mktemp('bags')
    for i in range(2):
        write_synthetic_bag(str(d / ('bag%d.bag' % i)), duration_s=8.0, collisions=[(3.0, 3.5)],
                            resets=[(3.6, 4.5)], bumpy=[(5.0, 6.0)])
    return str(d)


@pytest.fixture(scope='session')
def data_dir(synthetic_bags, tmp_path_factory):
    """The synthetic bags exported with the default settings: a dataset of two files."""
    from badgr_learning.export import export
    out = str(tmp_path_factory.mktemp('train') / 'ds')
    res = export([synthetic_bags], out, jobs=1, progress=False)
    assert not res['failed']
    return out
