"""Export of tiny synthetic bags: counts, rates, label alignment by hand, skips, bad bags, encodings."""

import json
import os
import shutil

import h5py
import numpy as np
import pytest

from badgr_learning import bagio
from badgr_learning.collector import state_machine
from badgr_learning.export import export, find_bags
from badgr_learning.fileio import sha256_file
from badgr_learning.settings import ExportSettings

T0 = 1000.0


def _bag(tmp_path, name='a', **kw):
    from badgr_learning.synthetic import write_synthetic_bag
    d = tmp_path / 'bags'
    d.mkdir(exist_ok=True)
    p = str(d / (name + '.bag'))
    write_synthetic_bag(p, **kw)
    return p


def test_constants_match_messages(msgs):
    # export and the collector read the kinds and states from the state machine (no messages at import)
    assert state_machine.KIND_FLIP == msgs.Collision.KIND_FLIP
    assert state_machine.KIND_STUCK == msgs.Collision.KIND_STUCK
    for s in state_machine.State:
        assert s.value == getattr(msgs.CollectorStatus, 'STATE_' + s.name), s


@pytest.mark.parametrize('compression', ['lz4', 'bz2', 'none'])
def test_chunk_reader_equals_rosbag(tmp_path, msgs, compression):
    # export's own chunk parser (BagReader.messages) must yield exactly what rosbag's read_messages does
    import rosbag
    bag = _bag(tmp_path, duration_s=3.0, compression=compression, chunk_threshold=64 * 1024,
               collisions=[(1.0, 1.2)])
    topics = ['/camera/image_raw', '/odometry/filtered', '/events/collision', '/cmd_vel']
    with rosbag.Bag(bag) as b:
        ref = sorted((t, raw[1], m.to_nsec()) for t, raw, m in b.read_messages(topics=topics, raw=True))
    with bagio.BagReader(bag) as b:
        got = sorted((t, d, int(round(s * 1e9))) for t, d, _, s in b.messages(topics))
    assert len(ref) == 30 + 150 + 30 + 30
    assert [(t, d) for t, d, _ in got] == [(t, d) for t, d, _ in ref]
    # times: float seconds keep ~0.1 us at t ~ 1000 s
    assert max(abs(a[2] - b[2]) for a, b in zip(got, ref)) < 1000


def test_round_trip_labels_by_hand(tmp_path, msgs):
    # 10 s bag; images at t0 + 0.1 i + 0.01, 10 Hz events / cmd / status at t0 + 0.1 i, odometry 50 Hz.
    # Collision messages true at 4.0..4.4 s, reset (BACKING_UP, cmd -0.5) at 4.6..5.9 s, bumpy 2.0..2.9 s.
    bag = _bag(tmp_path, duration_s=10.0, collisions=[(4.0, 4.5)], resets=[(4.6, 6.0)],
               bumpy=[(2.0, 3.0)])
    out = str(tmp_path / 'ds')
    res = export([bag], out, jobs=1, progress=False)
    assert not res['failed'] and len(res['exported']) == 1
    with h5py.File(os.path.join(out, 'a.h5'), 'r') as f:
        stamp = f['stamp'][:] - T0
        # The grid starts at the first image (0.01 s: every required stream has a message by then) and
        # runs in 0.25 s steps while [t_k, t_k + 0.25] lies inside the streams: the last message of the
        # required streams is odometry at 9.98 s, cmd/events at 9.9 s -> (9.9 - 0.01) / 0.25 = 39.56 -> 39
        # whole steps, k = 0..38, t_k = 0.01 .. 9.51.
        stats = json.loads(f.attrs['stats'])
        assert stats['grid_steps'] == 39
        # Dropped: 4.01 and 4.26 (still in the 4.0-4.4 collision) and 4.76, 5.01, 5.26, 5.51, 5.76
        # (status BACKING_UP at t_k) -> 39 - 2 - 5 = 32 kept.
        assert stats['dropped_in_collision'] == 2
        assert stats['dropped_not_driving'] == 5
        assert f['stamp'].shape == (32,)
        assert stamp[0] == pytest.approx(0.01)
        # 4 Hz: consecutive stamps within an episode are 0.25 s apart
        ep = f['episode'][:]
        same = ep[1:] == ep[:-1]
        np.testing.assert_allclose(np.diff(stamp)[same], 0.25, atol=1e-9)
        # step 3.76 s covers [3.76, 4.01): the collision message at 4.0 s is inside -> the only collision
        coll = f['collision'][:]
        assert coll.sum() == 1
        assert stamp[coll][0] == pytest.approx(3.76)
        # episodes: 0.01..3.76 (16 steps, ends in the collision), 4.51 (1 step: status still DRIVING at
        # 4.5 s, the reset starts at 4.6 s), 6.01..9.51 (15 steps)
        np.testing.assert_array_equal(np.bincount(ep), [16, 1, 15])
        done = f['done'][:]
        np.testing.assert_array_equal(np.nonzero(done)[0], [15, 16, 31])
        # bumpy: step 1.76 holds the 2.0 s message; 2.01..2.76 have a bumpy message in effect; 3.01 has
        # the 3.0 s (not bumpy) one in effect -> 5 steps; figure = mean of the 0.5 / 0.05 samples inside
        bumpy_stamps = stamp[f['bumpy'][:]]
        np.testing.assert_allclose(bumpy_stamps, [1.76, 2.01, 2.26, 2.51, 2.76], atol=1e-9)
        bz = f['bumpiness'][:]
        # step 1.76 holds samples 1.8, 1.9 (0.05) and 2.0 (0.5): mean 0.2
        assert bz[stamp.round(2) == 1.76][0] == pytest.approx(0.2, abs=1e-6)
        # image: newest at or before t_k. t_k = 0.26 -> image 2 (0.21 s) -> value 22; 3.76 -> image 37
        img = f['image'][:]
        assert img.shape == (32, 96, 128, 3) and img.dtype == np.uint8
        assert img[1, 50, 60].tolist() == [22, 23, 24]
        assert img[15, 0, 0, 0] == 20 + 37
        np.testing.assert_allclose(f['image_stamp'][1] - T0, 0.21, atol=1e-6)
        # position: x = 1 m/s * t, interpolated at t_k; yaw 0
        np.testing.assert_allclose(f['position'][:, 0], stamp, atol=1e-6)
        np.testing.assert_allclose(f['position'][:, 1], 0.0, atol=1e-9)
        np.testing.assert_allclose(f['yaw'][:], 0.0, atol=1e-9)
        # command over [0.01, 0.26): 0.09 s of cmd 0 (angular 0) + 0.1 s of cmd 1 + 0.06 s of cmd 2,
        # angular_i = 0.1 sin(0.1 i): (0.1*0.0998 + 0.06*0.1987)/0.25 = 0.08763
        c = f['commands'][:]
        assert c[0, 0] == pytest.approx(1.0)
        assert c[0, 1] == pytest.approx((0.1 * 0.1 * np.sin(0.1) + 0.06 * 0.1 * np.sin(0.2)) / 0.25, abs=1e-5)
        # step 4.51 covers [4.51, 4.76): forward until the reverse command at 4.6 -> linear 1.0, not mixed
        assert c[16, 0] == pytest.approx(1.0)
        # GPS (5 Hz, lat 37.9 + 1e-6 i at 0.1 i s): step 0.26 -> fix at 0.2 s (i = 2)
        np.testing.assert_allclose(f['gps'][1], [37.9 + 2e-6, -122.3, 10.0])
        assert np.all(f['heading'][:] == 0.0)
        # provenance
        assert f.attrs['source_bag'] == 'a.bag'
        assert f.attrs['source_sha256'] == sha256_file(bag)
        assert f.attrs['rate_hz'] == 4.0
        assert json.loads(f.attrs['settings'])['topics']['odometry'] == 'odometry/filtered'
    man = json.load(open(os.path.join(out, 'manifest.json')))
    assert man['total_steps'] == 32 and man['files'][0]['file'] == 'a.h5'


def test_same_bag_same_bytes(tmp_path, msgs):
    # export is a pure function: HDF5 object times are off, so a later export is byte-identical
    import time
    bag = _bag(tmp_path, duration_s=3.0)
    export([bag], str(tmp_path / 'd1'), jobs=1, progress=False)
    time.sleep(1.1)  # HDF5 stores times in whole seconds: make sure the clock has moved on
    export([bag], str(tmp_path / 'd2'), jobs=1, progress=False)
    for f in ('a.h5', 'manifest.json'):
        assert sha256_file(str(tmp_path / 'd1' / f)) == sha256_file(str(tmp_path / 'd2' / f))


def test_second_run_skips_and_settings_change_reexports(tmp_path, msgs):
    bag = _bag(tmp_path, duration_s=4.0)
    out = str(tmp_path / 'ds')
    r1 = export([bag], out, jobs=1, progress=False)
    assert len(r1['exported']) == 1
    mtime = os.path.getmtime(os.path.join(out, 'a.h5'))
    man1 = open(os.path.join(out, 'manifest.json')).read()
    r2 = export([bag], out, jobs=1, progress=False)
    assert len(r2['skipped']) == 1 and not r2['exported']
    assert os.path.getmtime(os.path.join(out, 'a.h5')) == mtime
    assert open(os.path.join(out, 'manifest.json')).read() == man1
    r3 = export([bag], out, ExportSettings(bumpy_threshold_radps=0.01), jobs=1, progress=False)
    assert len(r3['exported']) == 1
    with h5py.File(os.path.join(out, 'a.h5'), 'r') as f:
        assert f['bumpy'][:].all()  # every figure (0.05) is above the 0.01 relabel threshold


def test_bag_without_driving_gives_an_empty_file_and_is_skipped(tmp_path, msgs):
    # the collector never drives (BACKING_UP for the whole bag): no step is usable
    bag = _bag(tmp_path, duration_s=3.0, resets=[(0.0, 10.0)])
    out = str(tmp_path / 'ds')
    res = export([bag], out, jobs=1, progress=False)
    assert not res['failed'] and res['exported'][0]['stats']['steps'] == 0
    assert res['exported'][0]['stats']['dropped_not_driving'] == res['exported'][0]['stats']['grid_steps']
    with h5py.File(os.path.join(out, 'a.h5'), 'r') as f:
        assert f['image'].shape == (0, 96, 128, 3) and f['commands'].shape == (0, 2)
    assert len(export([bag], out, jobs=1, progress=False)['skipped']) == 1
    from badgr_learning.dataset import dataset_files
    with pytest.raises(ValueError, match='empty'):
        dataset_files(out)


def _expect_fail(res, bag_name, *words):
    assert len(res['failed']) == 1, res
    msg = res['failed'][0]['error']
    assert bag_name in msg, msg
    for w in words:
        assert w in msg, msg
    return msg


def test_bad_bags_reported_others_exported(tmp_path, msgs):
    good = _bag(tmp_path, 'good', duration_s=4.0)
    src = _bag(tmp_path, 'src', duration_s=4.0, textured=True)  # 2.4 MB: 4 lz4 chunks of 0.75 MB
    data = open(src, 'rb').read()
    d = tmp_path / 'bags'
    # truncated: the second half (chunks and the index at the end) is gone
    (d / 'truncated.bag').write_bytes(data[:len(data) // 2])
    # corrupt: garbage over the middle of the data
    mid = len(data) // 2
    (d / 'corrupt.bag').write_bytes(data[:mid] + os.urandom(4096) + data[mid + 4096:])
    os.remove(src)
    missing = _bag(tmp_path, 'missing', duration_s=4.0, omit=('odometry/filtered',))
    assert missing
    out = str(tmp_path / 'ds')
    res = export([str(d)], out, jobs=2, progress=False)
    assert [os.path.basename(r['bag']) for r in res['exported']] == ['good.bag']
    errors = {os.path.basename(r['bag']): r['error'] for r in res['failed']}
    assert set(errors) == {'truncated.bag', 'corrupt.bag', 'missing.bag'}
    assert 'odometry/filtered' in errors['missing.bag'] and 'missing' in errors['missing.bag']
    assert 'reindex' in errors['truncated.bag']        # the index at the end is gone
    assert 'corrupt' in errors['corrupt.bag']          # lz4 chunk data damaged: found while reading
    # nothing partial left behind, and the good bag is complete
    assert sorted(os.listdir(out)) == ['good.h5', 'manifest.json']
    assert good


def test_unindexed_bag_says_reindex(tmp_path, msgs):
    import genpy
    import rosbag
    from geometry_msgs.msg import Twist
    p = str(tmp_path / 'unindexed.bag')
    bag = rosbag.Bag(p, 'w')
    for i in range(20):
        bag.write('/cmd_vel', Twist(), genpy.Time.from_sec(T0 + i))
    bag.flush()
    shutil.copy(p, str(tmp_path / 'copy.bag'))  # a recorder killed before close: no index
    bag.close()
    os.remove(p)
    res = export([str(tmp_path / 'copy.bag')], str(tmp_path / 'ds'), jobs=1, progress=False)
    msg = _expect_fail(res, 'copy.bag')
    assert 'unindexed' in msg or 'reindex' in msg or 'index' in msg, msg


def test_not_a_bag_and_missing_path(tmp_path):
    p = tmp_path / 'junk.bag'
    p.write_bytes(b'not a bag at all')
    res = export([str(p)], str(tmp_path / 'ds'), jobs=1, progress=False)
    _expect_fail(res, 'junk.bag', 'cannot open')
    with pytest.raises(FileNotFoundError):
        find_bags([str(tmp_path / 'nope.bag')])


@pytest.mark.parametrize('kw,expect', [
    ({'encoding': 'rgb8'}, [62, 63, 64]),
    ({'encoding': 'bgr8'}, [62, 63, 64]),
    ({'encoding': 'rgba8'}, [62, 63, 64]),
    ({'encoding': 'mono8'}, [62, 62, 62]),   # grey = the red channel value, replicated
    ({'compressed': True}, [62, 63, 64]),    # PNG in sensor_msgs/CompressedImage (lossless)
    ({'encoding': 'rgb8', 'width': 64, 'height': 48}, [62, 63, 64]),  # upscaled
])
def test_image_encodings(tmp_path, msgs, kw, expect):
    # image i (at 0.1 i + 0.01 s) has (R, G, B) = (20 + i, 21 + i, 22 + i). Step k is at
    # t_k = 0.01 + 0.25 k: step 17 (4.26 s) takes image 42 (4.21 s) -> 62; step 1 (0.26 s) image 2 -> 22.
    bag = _bag(tmp_path, duration_s=6.0, **kw)
    out = str(tmp_path / 'ds')
    res = export([bag], out, jobs=1, progress=False)
    assert not res['failed'], res['failed']
    with h5py.File(os.path.join(out, 'a.h5'), 'r') as f:
        img = f['image'][:]
        assert img.shape[1:] == (96, 128, 3)
        assert img[17, 40, 40].tolist() == expect
        assert img[1, 0, 0, 0] == 22


def test_namespaced_topics(tmp_path, msgs):
    bag = _bag(tmp_path, duration_s=4.0, namespace='robot1')
    res = export([bag], str(tmp_path / 'ds'), jobs=1, progress=False)
    assert not res['failed'], res['failed']
    with h5py.File(str(tmp_path / 'ds' / 'a.h5'), 'r') as f:
        assert json.loads(f.attrs['source_topics'])['image'] == '/robot1/camera/image_raw'


def test_gap_breaks_episode(tmp_path, msgs):
    import rosbag
    bag = _bag(tmp_path, 'full', duration_s=8.0)
    # drop every camera image between 3 s and 5 s: steps whose newest image is > 0.5 s old are gaps
    cut = str(tmp_path / 'bags' / 'gap.bag')
    with rosbag.Bag(bag) as src, rosbag.Bag(cut, 'w') as dst:
        for topic, m, t in src.read_messages(raw=True):
            if topic == '/camera/image_raw' and 3.0 <= t.to_sec() - T0 < 5.0:
                continue
            dst.write(topic, m, t, raw=True)
    os.remove(bag)
    res = export([cut], str(tmp_path / 'ds'), jobs=1, progress=False)
    assert not res['failed'], res['failed']
    with h5py.File(str(tmp_path / 'ds' / 'gap.h5'), 'r') as f:
        stats = json.loads(f.attrs['stats'])
        # newest image before 3 s is 2.91 s; t_k = 3.51 .. 4.76 see it > 0.5 s old (3.51 - 2.91 = 0.6):
        # t_k = 3.51, 3.76, 4.01, 4.26, 4.51, 4.76 -> 6 gap steps; 5.01 has image 5.01 again
        assert stats['dropped_gap'] == 6
        assert stats['episodes'] == 2
        assert not f['collision'][:].any()


def test_bad_settings_are_errors():
    with pytest.raises(ValueError):
        ExportSettings(rate_hz=0).validate()
    with pytest.raises(ValueError):
        ExportSettings(time_source='wall').validate()
    with pytest.raises(ValueError):
        ExportSettings.from_dict({'rate': 4})


def test_cli_exit_codes(tmp_path, msgs):
    import subprocess
    import sys
    node = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nodes', 'export')
    bag = _bag(tmp_path, duration_s=3.0)
    out = str(tmp_path / 'ds')
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    r = subprocess.run([sys.executable, node, bag, '--out', out, '--no-progress'], capture_output=True,
                       text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    assert '1 exported' in r.stdout and os.path.exists(os.path.join(out, 'a.h5'))
    (tmp_path / 'bags' / 'junk.bag').write_bytes(b'junk')
    r = subprocess.run([sys.executable, node, str(tmp_path / 'bags'), '--out', out, '--no-progress'],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 1
    assert 'FAILED: junk.bag' in r.stderr and '1 skipped' in r.stdout
    r = subprocess.run([sys.executable, node, str(tmp_path / 'nope'), '--out', out], capture_output=True,
                       text=True, env=env, timeout=120)
    assert r.returncode == 2 and 'no such bag' in r.stderr


def test_stuck_labels_move_to_the_stall_onset(tmp_path, msgs):
    # the bag of test_round_trip_labels_by_hand with its 4.0-4.4 s collision reported as an IMU "stuck":
    # at stuck_onset_s 0 the label is the step holding 4.0 s (3.76); at 0.7 the messages from 3.3 s on
    # count, so the label moves to the step holding 3.3 s (3.26, covering [3.26, 3.51)) and the episode ends
    # there. An impact (kind IMPACT) is not moved.
    kw = dict(duration_s=10.0, collisions=[(4.0, 4.5)], resets=[(4.6, 6.0)])
    stuck = _bag(tmp_path, 'stuck', collision_kind=msgs.Collision.KIND_STUCK, **kw)
    impact = _bag(tmp_path, 'impact', collision_kind=msgs.Collision.KIND_IMPACT, **kw)

    def labels(bag, onset):
        out = str(tmp_path / ('ds_%s_%g' % (os.path.basename(bag), onset)))
        res = export([bag], out, settings=ExportSettings(stuck_onset_s=onset), jobs=1, progress=False)
        assert not res['failed']
        with h5py.File(os.path.join(out, os.path.basename(bag)[:-4] + '.h5'), 'r') as f:
            stamp = f['stamp'][:] - T0
            return stamp[f['collision'][:]], np.bincount(f['episode'][:])

    coll, eps = labels(stuck, 0.0)
    np.testing.assert_allclose(coll, [3.76], atol=1e-9)
    assert eps[0] == 16
    coll, eps = labels(stuck, 0.7)
    np.testing.assert_allclose(coll, [3.26], atol=1e-9)
    assert eps[0] == 14          # 0.01 .. 3.26: two steps fewer, the label where the robot stopped
    coll, eps = labels(impact, 0.7)
    np.testing.assert_allclose(coll, [3.76], atol=1e-9)
    assert eps[0] == 16


def test_stuck_onset_setting_is_checked():
    with pytest.raises(ValueError, match='stuck_onset_s'):
        ExportSettings(stuck_onset_s=-0.1).validate()
    with pytest.raises(ValueError, match='stuck_onset_s'):
        ExportSettings(stuck_onset_s=11.0).validate()
