"""Unit tests of the bag tests' event matching (pure Python, no roscore)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'nodes'))
import event_matching as em  # noqa: E402


def test_episodes_merge_and_filter():
    s = [(0.0, False), (0.1, True), (0.2, True), (0.3, False), (0.4, True), (0.5, False), (2.0, True),
         (2.05, False)]
    assert em.episodes(s) == [(0.1, 0.2), (0.4, 0.4), (2.0, 2.0)]
    # gap 0.4 - 0.2 = 0.2 <= 0.25 merges the first two; 2.0 - 0.4 = 1.6 does not
    assert em.episodes(s, merge_gap_s=0.25) == [(0.1, 0.4), (2.0, 2.0)]
    assert em.episodes(s, merge_gap_s=0.25, min_len_s=0.2) == [(0.1, 0.4)]
    assert em.episodes([(0.0, True), (1.0, True)]) == [(0.0, 1.0)]  # open at the end
    assert em.episodes([]) == []


def test_match_with_tolerance():
    truth = [(10.0, 12.0), (20.0, 21.0)]
    # fires 0.8 s before the first contact (inside before_s = 1), and a false alarm at 15 s
    det = [(9.0, 9.2), (15.0, 15.5)]
    p, r, md, mt = em.match(det, truth, before_s=1.0, after_s=1.0)
    assert (md, mt) == (1, 1)
    assert p == 0.5 and r == 0.5
    # 1.2 s before is outside the window
    assert em.match([(8.7, 8.8)], truth, 1.0, 1.0)[3] == 0
    assert em.match([], [], 1.0, 1.0)[:2] == (1.0, 1.0)
    assert em.match([], truth, 1.0, 1.0)[:2] == (1.0, 0.0)


def test_value_at():
    s = [(1.0, 'a'), (2.0, 'b')]
    assert em.value_at(s, 0.5) is None
    assert em.value_at(s, 1.0) == 'a'
    assert em.value_at(s, 1.9) == 'a'
    assert em.value_at(s, 5.0) == 'b'
