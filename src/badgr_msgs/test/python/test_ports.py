"""badgr_msgs.ports: a port with a listener or a bound socket is not free; free_port draws in its range and
gives up with a clear error when every draw is taken."""
import random
import socket

import pytest

from badgr_msgs import ports


@pytest.fixture
def listener():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(16)
    yield s.getsockname()[1]
    s.close()


def test_a_listening_port_is_not_free(listener):
    assert not ports.port_is_free(listener)


def test_a_bound_port_is_not_free():
    with socket.socket() as s:
        s.bind(("", 0))
        assert not ports.port_is_free(s.getsockname()[1])


def test_free_port_is_in_range_and_bindable():
    port = ports.free_port(random.Random(3))
    lo, hi = ports.PORT_RANGE
    assert lo <= port <= hi
    with socket.socket() as s:
        s.bind(("", port))


def test_free_port_skips_taken_ports_and_gives_up(listener):
    class Draws:
        """rng stand-in: the taken port first, then a free one."""
        def __init__(self, seq):
            self.seq = list(seq)

        def randint(self, lo, hi):
            return self.seq.pop(0)
    with socket.socket() as s:
        s.bind(("", 0))
        free = s.getsockname()[1]
    assert ports.free_port(Draws([listener, free]), port_range=(0, 65535)) == free
    with pytest.raises(RuntimeError, match="no free ROS master port"):
        ports.free_port(Draws([listener] * 3), tries=3)
