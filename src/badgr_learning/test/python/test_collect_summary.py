"""collect_summary --ground-truth: the recall of the collision labels against sim contacts, by bearing."""
import os

import pytest

from learning_fixtures import load_executable

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts', 'collect_summary')
DRIVING, BACKING_UP = 1, 2


@pytest.fixture(scope='module')
def cs():
    return load_executable(SCRIPT, 'collect_summary')


def gt_rows(events, t_end=20.0, dt=0.1):
    """Ground-truth rows every dt; events: [(t0, t1, geom, state)] contact intervals (robot at the origin
    facing +x), DRIVING otherwise."""
    rows = []
    for k in range(int(round(t_end / dt))):
        t = k * dt
        hit = [e for e in events if e[0] <= t < e[1]]
        geom, state = (hit[0][2], hit[0][3]) if hit else ('', DRIVING)
        rows.append((t, bool(hit), 4, geom, 0.0, 0.0, 0.0, state))
    return rows


def test_contacts_are_matched_to_resets_by_bearing(cs):
    obstacles = {'tree_ahead': (1.0, 0.1), 'rock_side': (0.0, -0.8), 'wall_back': (-1.0, 0.0)}
    gt = gt_rows([(2.0, 2.3, 'tree_ahead', DRIVING),      # bearing 5.7 deg, an event 0.4 s after: labelled
                  (6.0, 6.2, 'rock_side', DRIVING),       # bearing 90 deg, no event: missed
                  (6.8, 7.0, 'rock_side', DRIVING),       # 0.8 s after the last: the same contact
                  (12.0, 12.5, 'wall_back', BACKING_UP),  # while backing up: not counted
                  (15.0, 15.1, 'pole_x', DRIVING)])       # not in the world file: "unknown", missed
    out = cs.check_contacts(gt, label_onsets=[2.4, 12.2], obstacles=obstacles)
    assert out['contacts_while_driving'] == 3 and out['labelled'] == 1
    assert out['by_bearing_deg'] == {'0-20': {'contacts': 1, 'labelled': 1},
                                     '90-180': {'contacts': 1, 'labelled': 0},
                                     'unknown': {'contacts': 1, 'labelled': 0}}


def test_an_event_long_after_the_contact_does_not_label_it(cs):
    gt = gt_rows([(2.0, 2.3, 'tree', DRIVING)])
    late = cs.check_contacts(gt, label_onsets=[2.2 + 2.1], obstacles={'tree': (1.0, 0.0)})
    early = cs.check_contacts(gt, label_onsets=[2.0 - 0.4], obstacles={'tree': (1.0, 0.0)})
    assert late['labelled'] == 0 and early['labelled'] == 1
    assert cs.check_contacts([], [], {}) is None
