"""Horizon windows (done masks, sticky collision, random actions after done), the 50/50 samplers, splits."""

import numpy as np
import pytest
import torch

from learning_fixtures import LIMITS, write_h5

from badgr_learning.dataset import (BUMPY_STREAM, COLLISION_STREAM, BalancedCollisionSampler,
                                    HeadBalancedSampler, WindowDataset, mirror, split_by_bag)


@pytest.fixture
def ds(tmp_path):
    # episode 0: 5 steps, the last (index 4) a collision; episode 1: 4 steps ending without collision
    # (a reset); H = 8 so every window runs past its episode's end.
    p = write_h5(str(tmp_path / 'a.h5'), [
        {'collision': [0, 0, 0, 0, 1], 'linear': [1.0, 0.9, 0.8, 1.1, 1.2],
         'angular': [0.1, 0.2, 0.3, 0.4, 0.5]},
        {'collision': [0, 0, 0, 0], 'bumpy': [0, 1, 1, 0]},
    ])
    return WindowDataset([p], horizon=8, **LIMITS)


def test_window_inside_then_done_after_collision(ds):
    w = ds.window(2, rand_actions=np.full((8, 2), 0.5))
    # steps 2, 3, 4 are inside episode 0 (last = 4); h = 3..7 are past it
    np.testing.assert_array_equal(w['done'], [0, 0, 0, 1, 1, 1, 1, 1])
    np.testing.assert_allclose(w['actions'][:3], [[0.8, 0.3], [1.1, 0.4], [1.2, 0.5]], atol=1e-6)
    # after done: uniform random in the limits; rand 0.5 -> the middle (1.0 m/s, 0.0 rad/s)
    np.testing.assert_allclose(w['actions'][3:], [[1.0, 0.0]] * 5, atol=1e-6)
    # collision at h = 2 (step 4) stays on (sticky) and is trained on after done: the episode collided
    np.testing.assert_array_equal(w['collision'], [0, 0, 1, 1, 1, 1, 1, 1])
    np.testing.assert_array_equal(w['collision_mask'], [1] * 8)
    # bumpy masked after done
    np.testing.assert_array_equal(w['bumpy_mask'], [1, 1, 1, 0, 0, 0, 0, 0])
    # position h is the pose of step 2 + h + 1: steps 3, 4 exist (x = 0.75, 1.0 -> 0.25, 0.5 ahead)
    np.testing.assert_array_equal(w['position_mask'], [1, 1, 0, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(w['position'][:2], [[0.25, 0.0], [0.5, 0.0]], atol=1e-6)


def test_window_after_reset_masks_collision(ds):
    # episode 1 = global steps 5..8, no collision: after done the collision label is unknown -> masked
    w = ds.window(6, rand_actions=np.zeros((8, 2)))
    np.testing.assert_array_equal(w['done'], [0, 0, 0, 1, 1, 1, 1, 1])
    np.testing.assert_array_equal(w['collision'], [0] * 8)
    np.testing.assert_array_equal(w['collision_mask'], [1, 1, 1, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(w['bumpy'], [1, 1, 0, 0, 0, 0, 0, 0])
    # rand 0 -> the lower limits
    np.testing.assert_allclose(w['actions'][3:], [[0.75, -1.0]] * 5)


def test_random_fill_stays_in_limits(ds):
    item = [ds[0] for _ in range(50)]
    a = torch.stack([i['actions'] for i in item])[:, 5:]   # window 0: steps 0..4 inside, 5..7 random
    assert (a[..., 0] >= 0.75).all() and (a[..., 0] <= 1.25).all()
    assert (a[..., 1] >= -1.0).all() and (a[..., 1] <= 1.0).all()
    assert a.std(0).min() > 0.05   # really random across draws
    assert item[0]['image'].dtype == torch.uint8 and item[0]['image'].shape == (96, 128, 3)


def test_position_in_start_frame(tmp_path):
    # start at (1, 2) facing +y (yaw pi/2); next pose (1, 3): 1 m ahead -> (x 1, y 0) in the start frame;
    # then (0, 3): also 1 m to the left -> (1, 1)
    p = write_h5(str(tmp_path / 'r.h5'), [{'collision': [0, 0, 0], 'x': [1, 1, 0], 'y': [2, 3, 3],
                                           'yaw': [np.pi / 2] * 3}])
    w = WindowDataset([p], horizon=2, **LIMITS).window(0)
    np.testing.assert_allclose(w['position'], [[1, 0], [1, 1]], atol=1e-6)


def test_has_collision_flags(ds):
    # episode 0 collided: every window of it holds the collision (in the horizon); episode 1 never does
    np.testing.assert_array_equal(ds.has_collision, [1, 1, 1, 1, 1, 0, 0, 0, 0])


def test_balanced_sampler_is_50_50():
    has = np.zeros(1000, bool)
    has[:10] = True          # 1 % positives
    s = BalancedCollisionSampler(has, 20000, seed=3)
    idx = np.asarray(list(s))
    frac = has[idx].mean()
    # binomial: std = sqrt(0.25 / 20000) = 0.0035; 0.5 +- 0.02 is > 5 std
    assert abs(frac - 0.5) < 0.02
    assert len(set(idx[has[idx]])) == 10      # every positive is drawn
    s.set_epoch(1)
    assert list(s)[:50] != idx[:50].tolist()   # a new epoch draws anew
    s.set_epoch(0)
    assert list(s) == idx.tolist()             # and the same epoch repeats exactly
    # a resumed epoch continues where it stopped
    s.set_epoch(0, start=5000)
    assert len(s) == 15000 and list(s) == idx[5000:].tolist()
    s.set_epoch(0)
    # one class empty: draws all come from the other
    assert set(BalancedCollisionSampler(np.zeros(5, bool), 100)) <= set(range(5))
    # distinct ranks draw different streams
    assert list(BalancedCollisionSampler(has, 100, seed=3, rank=1)) != list(s)[:100]


def test_all_bumpy_flags_by_hand(tmp_path):
    # H 3. episode 0: bumpy 1 1 1 1 0 -> windows 0, 1 are bumpy at all 3 steps; 2 holds the smooth step
    # 4; 3, 4 run past the end. episode 1: 1 1 1 (exactly H) -> only window 5; later ones run past the end.
    p = write_h5(str(tmp_path / 'b.h5'), [{'collision': [0] * 5, 'bumpy': [1, 1, 1, 1, 0]},
                                          {'collision': [0] * 3, 'bumpy': [1, 1, 1]}])
    d = WindowDataset([p], horizon=3, **LIMITS)
    np.testing.assert_array_equal(d.all_bumpy, [1, 1, 0, 0, 0, 1, 0, 0])


def test_head_balanced_sampler_streams_are_50_50_on_their_own_labels():
    n = 2000
    has = np.zeros(n, bool)
    has[:20] = True           # 1 % collision windows
    allb = np.zeros(n, bool)
    allb[1000:1100] = True    # 5 % all-bumpy windows
    s = HeadBalancedSampler(has, allb, 40000, seed=3)
    draws = list(s)
    idx = np.asarray([i for i, _ in draws])
    stream = np.asarray([k for _, k in draws])
    # binomial std for 40000 draws: 0.0025; for each stream's 20000: 0.0035; 0.02 is > 5 std
    assert set(stream.tolist()) == {COLLISION_STREAM, BUMPY_STREAM}
    assert abs((stream == BUMPY_STREAM).mean() - 0.5) < 0.02
    assert abs(has[idx[stream == COLLISION_STREAM]].mean() - 0.5) < 0.02
    assert abs(allb[idx[stream == BUMPY_STREAM]].mean() - 0.5) < 0.02
    # each stream balances only its own label: the bumpy stream draws collisions at their base rate
    assert has[idx[stream == BUMPY_STREAM]].mean() < 0.03
    s.set_epoch(0, start=1000)
    assert list(s) == draws[1000:]
    with pytest.raises(ValueError, match='all_bumpy'):
        HeadBalancedSampler(has, allb[:10], 10)
    # one class empty: the stream draws from the other
    drawn = {i for i, k in HeadBalancedSampler(has, np.zeros(n, bool), 200) if k == BUMPY_STREAM}
    assert drawn and drawn <= set(range(n))


def test_stream_masks_the_other_heads(ds):
    plain = ds[(0, COLLISION_STREAM)]
    np.testing.assert_array_equal(plain['bumpy_mask'].numpy(), [0] * 8)
    np.testing.assert_array_equal(plain['collision_mask'].numpy(), [1] * 8)   # window 0 of episode 0: sticky
    assert plain['position_mask'].sum() == 4
    b = ds[(6, BUMPY_STREAM)]
    np.testing.assert_array_equal(b['bumpy_mask'].numpy(), [1, 1, 1, 0, 0, 0, 0, 0])
    assert b['collision_mask'].sum() == 0 and b['position_mask'].sum() == 0
    np.testing.assert_array_equal(b['bumpy'].numpy(), [1, 1, 0, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match='stream'):
        ds[(0, 7)]


def test_split_by_bag(tmp_path):
    files = ['%s/b%d.h5' % (tmp_path, i) for i in range(10)]
    train, hold = split_by_bag(files, 0.2, seed=1)
    assert len(hold) == 2 and len(train) == 8 and not set(train) & set(hold)
    assert split_by_bag(files, 0.2, seed=1) == (train, hold)    # deterministic
    train, hold = split_by_bag(files, 0.2, holdout_bags=['b3'])
    assert hold == [files[3]]
    # Patterns: every split of a world, whatever the date in its name.
    named = ['%s/urban_s%d_2026-12-1%d_0.h5' % (tmp_path, w, d) for w in (1, 6, 16) for d in (6, 7)]
    train, hold = split_by_bag(named, 0.5, holdout_bags=['urban_s6_*', 'urban_s1_2026-12-17_0.bag'])
    assert [f.split('/')[-1] for f in hold] == [
        'urban_s1_2026-12-17_0.h5', 'urban_s6_2026-12-16_0.h5', 'urban_s6_2026-12-17_0.h5']
    assert [f.split('/')[-1] for f in train] == [
        'urban_s16_2026-12-16_0.h5', 'urban_s16_2026-12-17_0.h5', 'urban_s1_2026-12-16_0.h5']
    with pytest.raises(ValueError, match=r"urban_s7_\*"):
        split_by_bag(named, holdout_bags=['urban_s6_*', 'urban_s7_*'])
    assert split_by_bag(files[:1], 0.5) == (files[:1], [])      # one bag: nothing to hold out
    with pytest.raises(ValueError):
        split_by_bag(files, holdout_bags=['nope'])


def test_windows_across_files_keep_episodes_apart(tmp_path):
    a = write_h5(str(tmp_path / 'a.h5'), [{'collision': [0, 0]}])
    b = write_h5(str(tmp_path / 'b.h5'), [{'collision': [0, 1]}])
    d = WindowDataset([a, b], horizon=3, **LIMITS)
    np.testing.assert_array_equal(d.episode, [0, 0, 1, 1])
    w = d.window(1, rand_actions=np.zeros((3, 2)))
    np.testing.assert_array_equal(w['done'], [0, 1, 1])          # file a's episode ends at its step 1
    np.testing.assert_array_equal(w['collision_mask'], [1, 0, 0])  # ... without a collision


def test_lazy_images_match_preloaded_in_worker_processes(tmp_path):
    p = write_h5(str(tmp_path / 'a.h5'), [{'collision': [0] * 6 + [1]}], image_fill=lambda i: 7 * i + 3)
    lazy = WindowDataset([p], horizon=4, **LIMITS, preload_images=False)
    eager = WindowDataset([p], horizon=4, **LIMITS)
    loader = torch.utils.data.DataLoader(lazy, batch_size=7, num_workers=2)
    batch = next(iter(loader))
    # image of step i is filled with 7 i + 3 (fork-safe: each worker opens its own HDF5 handle)
    assert batch['image'][:, 0, 0, 0].tolist() == [7 * i + 3 for i in range(7)]
    np.testing.assert_array_equal(batch['image'][3].numpy(), eager[3]['image'].numpy())


def test_preloaded_images_of_several_files_are_each_steps_own(tmp_path):
    from badgr_learning.dataset import image_bytes
    a = write_h5(str(tmp_path / 'a.h5'), [{'collision': [0] * 4 + [1]}], image_fill=lambda i: 10 + i)
    b = write_h5(str(tmp_path / 'b.h5'), [{'collision': [0, 0, 1]}], image_fill=lambda i: 100 + i)
    d = WindowDataset([a, b], horizon=2, **LIMITS)
    assert d.images.shape[0] == 8 and d.images.dtype == np.uint8
    assert d.images[:, 0, 0, 0].tolist() == [10, 11, 12, 13, 14, 100, 101, 102]
    lazy = WindowDataset([a, b], horizon=2, **LIMITS, preload_images=False)
    for t in (0, 4, 5, 7):
        np.testing.assert_array_equal(d[t]['image'].numpy(), lazy[t]['image'].numpy())
    assert image_bytes([a, b]) == d.images.nbytes
    import h5py
    for h in lazy._h5.values():                  # the lazy reader's handles, before writing to b
        h.close()
    with h5py.File(b, 'a') as f:                 # a damaged file: an image short of its steps
        img = f['image'][:-1]
        del f['image']
        f['image'] = img
    for preload in (True, False):
        with pytest.raises(ValueError, match=r'b\.h5: 2 images for 3 steps'):
            WindowDataset([a, b], horizon=2, **LIMITS, preload_images=preload)


def test_lazy_images_keep_at_most_the_open_file_budget_open(tmp_path):
    files = [write_h5(str(tmp_path / ('f%d.h5' % k)), [{'collision': [0, 0, 1]}],
                      image_fill=lambda i, k=k: 10 * k + i) for k in range(3)]
    d = WindowDataset(files, horizon=2, **LIMITS, preload_images=False)
    assert d._max_open == 3                  # the test process's limit holds every file open
    d._max_open = 2                          # as under a low open-files limit
    seen = []
    for t in (0, 3, 6, 1, 4, 7, 2):          # the three files in turn: every draw past two opens one
        seen.append(int(d[t]['image'][0, 0, 0]))
        assert len(d._h5) <= 2
    assert seen == [0, 10, 20, 1, 11, 21, 2]
    assert list(d._h5) == [2, 0]             # least recently drawn first


def test_the_open_file_budget_raises_the_soft_limit_or_stays_under_it():
    import resource
    import subprocess
    import sys
    if resource.getrlimit(resource.RLIMIT_NOFILE)[1] < 400:
        pytest.skip('the hard open-files limit is under the 400 this test sets soft limits below')
    code = '''
import resource, sys
from badgr_learning.dataset import open_file_budget
soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
resource.setrlimit(resource.RLIMIT_NOFILE, (64, hard))
print(open_file_budget(100), resource.getrlimit(resource.RLIMIT_NOFILE)[0])
resource.setrlimit(resource.RLIMIT_NOFILE, (64, 300))      # a hard limit under 100 + 256
print(open_file_budget(100), resource.getrlimit(resource.RLIMIT_NOFILE)[0])
'''
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out[:2] == ['100', '356']          # raised to what 100 files and the reserve need
    assert out[2:] == ['44', '300']           # raised to the hard limit; 300 - 256 files open at once


def test_preloading_more_than_the_memory_is_refused(tmp_path):
    from badgr_learning.dataset import check_preload, image_bytes
    a = write_h5(str(tmp_path / 'a.h5'), [{'collision': [0] * 9 + [1]}])
    need = image_bytes([a])                       # 10 images of 96 x 128 x 3 bytes
    assert need == 10 * 96 * 128 * 3
    check_preload([a], available=need / 0.79)      # fits in 80 % of what is available
    with pytest.raises(ValueError, match=r'the images of 1 files take 0\.4 MB uncompressed, more than 80 % '
                                         r'of the 0\.4 MB of memory available: set preload_images: false'):
        check_preload([a], available=need)
    with pytest.raises(ValueError, match=r'x 3 processes'):
        check_preload([a], processes=3, available=2 * need)   # three processes side by side need 3 x
    check_preload([a], processes=3, available=4 * need)


def _left_arc(tmp_path, name='arc.h5'):
    # a left arc (+0.4 rad/s) drifting to +y, ending in a collision; the image's left half bright, the
    # right half dark, so a flip shows
    def left_bright(i):
        img = np.zeros((96, 128, 3), np.uint8)
        img[:, :64] = 200
        img[:, 64:, 1] = 30
        return img
    return write_h5(str(tmp_path / name), [{'collision': [0, 0, 0, 1], 'angular': [0.4] * 4,
                                            'linear': [1.0, 1.1, 0.9, 1.0], 'x': [0, 0.25, 0.5, 0.7],
                                            'y': [0, 0.05, 0.15, 0.3], 'bumpy': [0, 1, 0, 0]}],
                    image_fill=left_bright)


def test_mirror_flips_image_yaw_rate_and_lateral_position_only(tmp_path):
    ds = WindowDataset([_left_arc(tmp_path)], horizon=3, **LIMITS)
    w = ds.window(0, rand_actions=np.full((3, 2), 0.5))
    img, m = mirror(ds._image(0), w)
    # left <-> right in the picture: the bright half is on the right now
    assert img[:, 64:].mean() > 150 and img[:, :64].mean() < 20
    np.testing.assert_array_equal(img, ds._image(0)[:, ::-1])
    np.testing.assert_allclose(m['actions'][:, 0], w['actions'][:, 0])        # speeds kept
    np.testing.assert_allclose(m['actions'][:, 1], -w['actions'][:, 1])       # a right arc now
    np.testing.assert_allclose(m['position'][:, 0], w['position'][:, 0])
    np.testing.assert_allclose(m['position'][:, 1], -w['position'][:, 1])     # drifting to -y
    assert (w['position'][:2, 1] > 0).all() and (m['position'][:2, 1] < 0).all()
    for k in ('collision', 'collision_mask', 'bumpy', 'bumpy_mask', 'position_mask', 'done'):
        np.testing.assert_array_equal(m[k], w[k])
    # the window itself is left as it was, and mirroring twice gives it back
    assert w['actions'][0, 1] == pytest.approx(0.4)
    img2, m2 = mirror(img, m)
    np.testing.assert_array_equal(img2, ds._image(0))
    for k in w:
        np.testing.assert_array_equal(m2[k], w[k])


def test_mirror_prob_in_training_items(tmp_path):
    p = _left_arc(tmp_path)
    torch.manual_seed(0)
    never = [WindowDataset([p], horizon=3, **LIMITS)[0] for _ in range(5)]
    assert all(float(i['actions'][0, 1]) == pytest.approx(0.4) for i in never)
    always = WindowDataset([p], horizon=3, **LIMITS, mirror_prob=1.0)
    for _ in range(5):
        i = always[0]
        assert float(i['actions'][0, 1]) == pytest.approx(-0.4)
        assert float(i['position'][0, 1]) < 0 and i['image'][:, 64:].float().mean() > 150
    half = WindowDataset([p], horizon=3, **LIMITS, mirror_prob=0.5)
    signs = [float(half[0]['actions'][0, 1]) > 0 for _ in range(400)]
    assert 0.4 < np.mean(signs) < 0.6
    # the holdout is never mirrored: window() is what evaluation reads
    assert half.window(0)['actions'][0, 1] == pytest.approx(0.4)


def test_mirror_refuses_an_asymmetric_yaw_range(tmp_path):
    p = _left_arc(tmp_path)
    with pytest.raises(ValueError, match='symmetric'):
        WindowDataset([p], horizon=3, action_low=(0.75, -0.5), action_high=(1.25, 1.0), mirror_prob=0.5)
    with pytest.raises(ValueError, match='mirror_prob'):
        WindowDataset([p], horizon=3, **LIMITS, mirror_prob=1.5)
    WindowDataset([p], horizon=3, action_low=(0.75, -0.5), action_high=(1.25, 1.0))   # no mirror: fine
