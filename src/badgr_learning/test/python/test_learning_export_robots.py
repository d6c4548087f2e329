"""Export on bags from robots that are not the simulated Jackal (synthetic bags made here): robot profiles,
partial settings, every missing stream at once, `export --check`, header clocks ahead of record time,
depth images, low yields."""

import json
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest

from badgr_learning import profile as prof
from badgr_learning.check import check_bag
from badgr_learning.export import export
from badgr_learning.labels import clock_rules, low_yield_warning
from badgr_learning.settings import ExportSettings

NODE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nodes', 'export')


def _bag(tmp_path, name='a', **kw):
    from badgr_learning.synthetic import write_synthetic_bag
    d = tmp_path / 'bags'
    d.mkdir(exist_ok=True)
    p = str(d / (name + '.bag'))
    kw.setdefault('width', 32)
    kw.setdefault('height', 24)
    write_synthetic_bag(p, **kw)
    return p


def _rename(src, dst, renames):
    """Copy a bag with some topics renamed ({'/camera/image_raw': '/front/image_color'})."""
    import rosbag
    with rosbag.Bag(src) as i, rosbag.Bag(dst, 'w') as o:
        for topic, m, t in i.read_messages(raw=True):
            o.write(renames.get(topic, topic), m, t, raw=True)
    os.remove(src)
    return dst


def _cli(*args):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run([sys.executable, NODE] + list(args), capture_output=True, text=True, env=env,
                          timeout=120)


# --- robot profiles ---------------------------------------------------------------------------------

@pytest.mark.parametrize('robot', ['sim', 'jackal', 'generic'])
def test_shipped_profiles_are_valid_and_complete(robot):
    p = prof.load_profile(robot)
    assert set(p) == set(prof.TOP_KEYS)  # every key present: the profile is the one source
    for section, keys in prof.SECTION_KEYS.items():
        assert set(p[section]) == set(keys), section
    assert p['name'] == robot


def test_sim_profile_holds_the_simulators_values():
    # The simulated Jackal's facts, as the detectors' and the planner's defaults had them (README tables).
    p = prof.load_profile('sim')
    assert (p['footprint_length_m'], p['footprint_width_m']) == (0.508, 0.430)
    assert (p['laser_x_m'], p['laser_y_m'], p['laser_yaw_rad']) == (0.12, 0.0, 0.0)
    assert p['imu'] == {'mounting': 'rpy', 'mounting_rpy_rad': [0.0, 0.0, 0.0], 'accel_units': 'mps2',
                        'gravity_check_s': 1.0}
    # export's default topic names are the sim profile's
    assert {k: v for k, v in ExportSettings().topics.items() if k in prof.export_topics(p)} == \
        prof.export_topics(p)


def test_profile_errors_name_the_key(tmp_path):
    bad = tmp_path / 'r.yaml'
    bad.write_text('name: r\nfootprint_lenght_m: 0.3\n')
    with pytest.raises(prof.ProfileError, match="unknown key 'footprint_lenght_m'"):
        prof.load_profile(str(bad))
    bad.write_text('imu: {accel_units: G}\n')
    with pytest.raises(prof.ProfileError, match='imu/accel_units'):
        prof.load_profile(str(bad))
    bad.write_text('topics: {imu: 3}\n')
    with pytest.raises(prof.ProfileError, match='topics/imu must be a string'):
        prof.load_profile(str(bad))
    with pytest.raises(prof.ProfileError, match='no such file'):
        prof.load_profile(str(tmp_path / 'nope.yaml'))


def test_export_reads_the_profiles_topics(tmp_path, msgs):
    # A Jackal-style bag: the camera on front/image_color. --robot jackal finds it; the defaults do not.
    src = _bag(tmp_path, 'src', duration_s=3.0)
    bag = _rename(src, str(tmp_path / 'bags' / 'j.bag'), {'/camera/image_raw': '/front/image_color'})
    r = _cli(bag, '--out', str(tmp_path / 'ds'), '--no-progress', '--robot', 'jackal')
    assert r.returncode == 0, r.stderr
    with h5py.File(str(tmp_path / 'ds' / 'j.h5'), 'r') as f:
        assert json.loads(f.attrs['source_topics'])['image'] == '/front/image_color'
    r = _cli(bag, '--out', str(tmp_path / 'ds2'), '--no-progress')
    assert r.returncode == 1 and "'camera/image_raw' (image) is missing" in r.stderr


# --- settings -------------------------------------------------------------------------------------

def test_partial_topics_are_merged_over_the_defaults(tmp_path, msgs):
    src = _bag(tmp_path, 'src', duration_s=3.0)
    bag = _rename(src, str(tmp_path / 'bags' / 'b.bag'), {'/odometry/filtered': '/wheel/odom'})
    cfg = tmp_path / 's.yaml'
    cfg.write_text('topics:\n  odometry: wheel/odom\n')
    r = _cli(bag, '--out', str(tmp_path / 'ds'), '--no-progress', '--settings', str(cfg))
    assert r.returncode == 0, r.stderr
    with h5py.File(str(tmp_path / 'ds' / 'b.h5'), 'r') as f:
        topics = json.loads(f.attrs['settings'])['topics']
    assert topics['odometry'] == 'wheel/odom' and topics['image'] == 'camera/image_raw'  # the rest kept


@pytest.mark.parametrize('text,words', [
    ('rate_hz: 4\nimage_widht: 64\n', ["unknown key image_widht", 'known:']),
    ('rate_hz: fast\n', ['rate_hz must be a number', "'fast'"]),
    ('topics:\n  camera: cam/image\n', ["topics: unknown stream 'camera'"]),
    ('topics: camera/image_raw\n', ['topics must be a mapping']),
    ('time_source: wall\n', ["time_source must be 'bag' or 'header'"]),
    ('rate_hz: [4\n', ['not valid YAML']),
])
def test_settings_errors_are_one_line_naming_the_key(tmp_path, text, words):
    cfg = tmp_path / 's.yaml'
    cfg.write_text(text)
    r = _cli(str(tmp_path), '--out', str(tmp_path / 'ds'), '--settings', str(cfg))
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and 'Traceback' not in r.stderr, r.stderr
    assert str(cfg) in lines[0]
    for w in words:
        assert w in lines[0], lines[0]


def test_every_missing_stream_is_named_at_once(tmp_path, msgs):
    bag = _bag(tmp_path, 'm', duration_s=3.0, omit=('odometry/filtered', 'cmd_vel', 'events/bumpiness'))
    res = export([bag], str(tmp_path / 'ds'), jobs=1, progress=False)
    err = res['failed'][0]['error']
    for name in ("'odometry/filtered' (odometry)", "'cmd_vel' (cmd_vel)", "'events/bumpiness' (bumpiness)"):
        assert name in err, err
    assert err.count('is missing') == 3


# --- export --check -------------------------------------------------------------------------------

def test_check_lists_every_stream_and_every_problem_without_writing(tmp_path, msgs):
    good = _bag(tmp_path, 'good', duration_s=3.0)
    bad = _bag(tmp_path, 'bad', duration_s=3.0, compressed=True,
               compressed_format='16UC1; compressedDepth png', omit=('odometry/filtered', 'events/collision'))
    out = tmp_path / 'ds'
    r = _cli(good, bad, '--check', '--out', str(out))
    assert r.returncode == 1, r.stdout + r.stderr
    assert not out.exists()  # nothing written
    text = r.stdout
    good_part, bad_part = text.split('bad.bag')[0], text.split('bad.bag')[1]
    # good.bag (sorted first by name? bags are sorted: bad.bag before good.bag)
    assert 'good.bag: 3.0 s' in text or 'good.bag: 2.9 s' in text, text
    # each stream with topic, type, rate and header-record offset
    for stream, topic, typ, rate in (('image', '/camera/image_raw', 'sensor_msgs/Image', '10.0 Hz'),
                                     ('cmd_vel', '/cmd_vel', 'geometry_msgs/Twist', '10.0 Hz'),
                                     ('odometry', '/odometry/filtered', 'nav_msgs/Odometry', '50.0 Hz')):
        line = [ln for ln in text.split('good.bag')[1].splitlines() if ln.strip().startswith(stream + ' ')][0]
        assert topic in line and typ in line and rate in line, line
    assert 'header-record +0.000 s' in text and 'no header' in text
    # bad.bag: both missing streams and the depth image, in one run
    problems = bad_part.split('good.bag')[0]
    assert "'odometry/filtered' (odometry) is missing" in problems
    assert "'events/collision' (collision) is missing" in problems
    assert '16UC1; compressedDepth png' in problems and 'depth' in problems
    assert '3 problems' in problems
    assert 'export --check: 2 bags, 1 with problems' in text
    assert good_part is not None


def test_check_flags_a_slow_stream_against_the_profile_rate(tmp_path, msgs):
    bag = _bag(tmp_path, 'slow', duration_s=4.0, camera_hz=2.0)
    res = check_bag(bag, ExportSettings(), prof.load_profile('sim'))
    assert res['streams']['image']['rate_hz'] == pytest.approx(2.0)
    assert any('image (/camera/image_raw) runs at 2.0 Hz, below half the profile\'s 10.0 Hz' in p
               for p in res['problems']), res['problems']


# --- clocks ---------------------------------------------------------------------------------------

def test_header_clock_ahead_shifts_headerless_commands(tmp_path, msgs):
    # Header stamps run 15 s ahead of record time; cmd_vel (Twist) has no header. With time_source header
    # the commands are shifted by the measured +15 s, so every step pairs a command with its image: the
    # same steps and labels as the bag on one clock (before: cmd_vel stayed on record time, 2 steps).
    ref = _bag(tmp_path, 'ref', duration_s=10.0, collisions=[(4.0, 4.5)], resets=[(4.6, 6.0)])
    ahead = _bag(tmp_path, 'ahead', duration_s=10.0, collisions=[(4.0, 4.5)], resets=[(4.6, 6.0)],
                 header_offset_s=15.0)
    hdr = ExportSettings(time_source='header')
    res = export([ref, ahead], str(tmp_path / 'ds'), hdr, jobs=1, progress=False)
    assert not res['failed'], res['failed']
    st = {os.path.basename(r['bag']): r['stats'] for r in res['exported']}
    assert st['ahead.bag']['header_offset_s'] == pytest.approx(15.0, abs=1e-6)
    assert st['ahead.bag']['steps'] == st['ref.bag']['steps'] == 32
    ds = tmp_path / 'ds'
    with h5py.File(str(ds / 'ref.h5'), 'r') as a, h5py.File(str(ds / 'ahead.h5'), 'r') as b:
        np.testing.assert_allclose(b['stamp'][:] - 15.0, a['stamp'][:], atol=1e-6)
        np.testing.assert_allclose(b['commands'][:], a['commands'][:], atol=1e-6)
        np.testing.assert_array_equal(b['collision'][:], a['collision'][:])
    # headerless: refuse fails the bag and prints the offset
    res = export([ahead], str(tmp_path / 'ds2'), ExportSettings(time_source='header', headerless='refuse'),
                 jobs=1, progress=False)
    err = res['failed'][0]['error']
    assert 'cmd_vel has no header stamps' in err and '+15.00 s' in err, err
    # the CLI prints the offset
    r = _cli(ahead, '--out', str(tmp_path / 'ds3'), '--no-progress', '--settings',
             str(_write(tmp_path / 'h.yaml', 'time_source: header\n')))
    assert r.returncode == 0, r.stderr
    assert 'ahead.bag: header stamps run +15.000 s from record time (cmd_vel shifted by it)' in r.stdout


def _write(p, text):
    p.write_text(text)
    return p


def test_clock_rules_by_hand():
    hdr, shift, refuse = (ExportSettings(time_source='header'), ExportSettings(time_source='header'),
                          ExportSettings(time_source='header', headerless='refuse'))
    # offsets image +15.0, odometry +15.2: median +15.1, spread 0.2 <= 0.5 (one clock); 15.1 > 0.05, so
    # the header-less cmd_vel is shifted (or refused)
    offs = {'image': 15.0, 'odometry': 15.2}
    assert clock_rules(offs, {'cmd_vel'}, [], [], shift) == (pytest.approx(15.1), [], ['cmd_vel'])
    offset, problems, shifted = clock_rules(offs, {'cmd_vel'}, [], [], refuse)
    assert not shifted and len(problems) == 1 and 'cmd_vel has no header stamps' in problems[0]
    # within 0.05 s of record time: nothing to shift
    assert clock_rules({'image': 0.04, 'odometry': 0.04}, {'cmd_vel'}, [], [], hdr)[1:] == ([], [])
    # image +0.0, odometry +0.6: spread 0.6 > 0.5, two clocks
    problems = clock_rules({'image': 0.0, 'odometry': 0.6}, {'cmd_vel'}, [], [], hdr)[1]
    assert len(problems) == 1 and 'not on one clock' in problems[0] and 'odometry +0.60 s' in problems[0]
    # time_source bag: 11 images over 2.0 s of record time whose header stamps span 2.4 s: 2.4 / 2.0 - 1
    # = 0.2 > 0.1, another clock; 2.1 s is 0.05 off: fine; 10 images are too few to judge
    rec = np.linspace(0.0, 2.0, 11)
    bag = ExportSettings()
    assert 'recorded on another clock' in clock_rules({'image': 0.0}, set(), rec, rec * 1.2, bag)[1][0]
    assert clock_rules({'image': 0.0}, set(), rec, rec * 1.05, bag)[1] == []
    assert clock_rules({'image': 0.0}, set(), rec[:10], rec[:10] * 1.2, bag)[1] == []
    assert clock_rules({}, set(), [], [], hdr) == (None, [], [])


def test_check_and_export_apply_the_same_clock_rules(tmp_path, msgs):
    # The bag whose header stamps run 15 s ahead: with headerless refuse export fails it and --check lists
    # the same reason; with shift export pairs the commands and --check notes the shift.
    ahead = _bag(tmp_path, 'ahead', duration_s=4.0, header_offset_s=15.0)
    refuse = ExportSettings(time_source='header', headerless='refuse')
    err = export([ahead], str(tmp_path / 'ds'), refuse, jobs=1, progress=False)['failed'][0]['error']
    problems = check_bag(ahead, refuse)['problems']
    assert problems == [err[len('ahead.bag: '):]], (problems, err)
    res = check_bag(ahead, ExportSettings(time_source='header'))
    assert not res['problems'] and res['notes'] == ['cmd_vel has no header stamps: shifted by the measured '
                                                    'offset +15.00 s']
    assert check_bag(ahead, ExportSettings())['problems'] == []   # record time: the header clock unused


def test_default_settings_digest_is_unchanged_by_the_new_setting():
    # Datasets exported before `headerless` and `stuck_onset_s` existed must still be recognised as up to
    # date: at their defaults the digest is that of the settings without them.
    import hashlib
    d = ExportSettings().to_dict()
    d.pop('headerless')
    d.pop('stuck_onset_s')
    assert ExportSettings().digest() == hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()
    assert ExportSettings(headerless='refuse').digest() != ExportSettings().digest()
    assert ExportSettings(stuck_onset_s=0.7).digest() != ExportSettings().digest()


# --- images ---------------------------------------------------------------------------------------

@pytest.mark.parametrize('kw,word', [
    ({'compressed': True, 'compressed_format': '16UC1; compressedDepth png'}, '16UC1; compressedDepth png'),
    ({'compressed': True, 'compressed_format': '16UC1; png compressed'}, '16UC1'),
    ({'encoding': '16UC1'}, "'16UC1'"),
    ({'encoding': '32FC1'}, "'32FC1'"),
])
def test_depth_images_are_refused_by_name(tmp_path, msgs, kw, word):
    bag = _bag(tmp_path, 'd', duration_s=2.0, **kw)
    res = export([bag], str(tmp_path / 'ds'), jobs=1, progress=False)
    err = res['failed'][0]['error']
    assert word in err and 'depth' in err and '/camera/image_raw' in err, err


# --- yields ---------------------------------------------------------------------------------------

def test_low_yield_warns_with_the_reasons_counted(tmp_path, msgs):
    # 30 s bag: grid t_k = 0.01 + 0.25 k up to (29.9 - 0.01) / 0.25 = 119.56 -> 119 steps (k = 0..118, the
    # last at 29.51 s). The collector backs up until 29.3 s: only t_k = 29.51 is DRIVING -> 1 of 119 (0.84 %).
    bag = _bag(tmp_path, 'low', duration_s=30.0, resets=[(0.0, 29.3)])
    r = _cli(bag, '--out', str(tmp_path / 'ds'), '--no-progress')
    assert r.returncode == 0, r.stderr
    w = [ln for ln in r.stderr.splitlines() if ln.startswith('WARNING: low.bag')]
    assert w, r.stderr
    assert '1 usable step of 119 (0.84 %)' in w[0] and '118 collector not DRIVING' in w[0], w[0]


def test_low_yield_warning_rules():
    # hand-made stats: 5 of 1000 steps (0.5 %) -> a warning naming each reason and the stale streams
    st = {'grid_steps': 1000, 'steps': 5, 'dropped_gap': 900, 'dropped_not_driving': 95, 'gap_image': 900,
          'gap_odometry': 3, 'gap_cmd_vel': 0, 'collisions': 0, 'collision_messages': 0}
    w = low_yield_warning('x.bag', st)
    assert '5 usable steps of 1000 (0.50 %)' in w and '900 an input too old' in w
    assert '95 collector not DRIVING' in w
    assert 'image 900, odometry 3, cmd_vel 0' in w
    assert low_yield_warning('x.bag', dict(st, steps=10)) is None  # exactly 1 %: fine
    # the detector fired but no usable step holds a collision
    w = low_yield_warning('y.bag', {'grid_steps': 100, 'steps': 80, 'collisions': 0, 'collision_messages': 12,
                                    'dropped_in_collision': 0, 'dropped_not_driving': 20})
    assert 'fired in 12 messages but no usable step holds a collision' in w
