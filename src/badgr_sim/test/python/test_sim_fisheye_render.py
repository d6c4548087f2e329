"""The fisheye's renderer (sensors.FisheyeLayout, FisheyeRenderer, SceneGeoms) against the way it was first
drawn: five whole 90-degree cube faces, each from its own mujoco.Renderer pass, stacked into one atlas and
remapped with float maps (fisheye_maps). The fast path draws only the sampled part of each face, hands each
face only the geoms that can reach it, reads one buffer and remaps it in fixed point: the same picture up
to a grey level at a few edge pixels. The published intrinsics stay those of r = f theta. Both cameras'
renderers start without uploading the heightfield they never draw."""
import contextlib
import math

import cv2
import mujoco
import numpy as np
import pytest

from badgr_sim import model as M
from badgr_sim import sensors as S
from badgr_sim import world as W
from badgr_sim.sensors import FisheyeLayout, FisheyeRenderer, SceneGeoms, fisheye_maps
from badgr_sim.simulator import SimConfig, Simulator


class WholeFaces:
    """The first fisheye path: every face whole, every geom in every face, one atlas, float maps."""

    def __init__(self, sim):
        c = sim.config
        self.maps, size = fisheye_maps(c.camera_width, c.camera_height, c.camera_fisheye_fov_deg)
        self.faces = np.zeros((len(M.FISHEYE_FACES), size, size, 3), np.uint8)
        sim.model.vis.global_.offwidth = max(sim.model.vis.global_.offwidth, size)
        sim.model.vis.global_.offheight = max(sim.model.vis.global_.offheight, size)
        self.renderer = mujoco.Renderer(sim.model, size, size)
        self.option = mujoco.MjvOption()                    # what the camera draws
        self.option.geomgroup[:] = 0
        for g in (M.GROUP_OBSTACLE, M.GROUP_TALL_GRASS, M.GROUP_ROBOT, M.GROUP_VISUAL_GROUND):
            self.option.geomgroup[g] = 1
        self.option.sitegroup[:] = 0

    def render(self, data):
        for k, (name, _, _) in enumerate(M.FISHEYE_FACES):
            self.renderer.update_scene(data, camera="front_" + name, scene_option=self.option)
            self.renderer.render(out=self.faces[k])
        atlas = self.faces.reshape(-1, self.faces.shape[2], 3)
        return cv2.remap(atlas, self.maps[0], self.maps[1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT,
                         borderValue=0)

    def close(self):
        self.renderer.close()


def drive(sim, steps=15, cmd=(1.0, 0.5)):
    for _ in range(steps):
        sim.step(cmd)


@pytest.mark.parametrize('world,cfg', [
    ('urban', {}),
    ('offroad', {}),                                    # hundreds of grass geoms: most faces draw a few
    ('offroad_forest', {'camera_fisheye_fov_deg': 120.0}),
    ('urban', {'camera_width': 128, 'camera_height': 128, 'camera_fisheye_fov_deg': 180.0}),
])
def test_the_fisheye_is_the_five_whole_faces_remapped(world, cfg):
    sim = Simulator(W.generate(world, 2), SimConfig(camera_model='fisheye', **cfg))
    ref = WholeFaces(sim)
    try:
        sim.render()
        for _ in range(4):
            drive(sim)
            new, old = sim.render(), ref.render(sim.data)
            assert new.shape == old.shape == (sim.config.camera_height, sim.config.camera_width, 3)
            d = np.abs(new.astype(int) - old.astype(int))
            # measured: mean <= 0.006, a few pixels 1 grey level off (the narrowed frustum's rounding), at
            # most one edge pixel further
            assert d.mean() < 0.05
            assert (d > 1).sum() <= 0.001 * d.size
            assert old.mean() > 20                    # a lit picture, not two black ones
    finally:
        ref.close()
        sim.close()


def test_face_selection_draws_the_same_picture_as_every_geom_in_every_face():
    sim = Simulator(W.generate('offroad', 1), SimConfig(camera_model='fisheye'))
    try:
        sim.render()
        fish = sim.camera._fish
        every = FisheyeRenderer(sim.model, fish.layout, sim.camera._scene_option, cull=False)
        try:
            for _ in range(4):
                drive(sim, 25)
                assert np.array_equal(sim.render(), every.render(sim.data))
        finally:
            every.close()
    finally:
        sim.close()


def test_faces_keep_every_geom_seen_through_them_and_leave_out_others():
    """SceneGeoms.reaching against an independent check: a geom whose centre projects into a face's crop
    (MuJoCo's camera pose, pinhole projection of the face) is kept for that face; the side and up/down
    faces leave out most of an offroad world's geoms."""
    sim = Simulator(W.generate('offroad', 1), SimConfig(camera_model='fisheye'))
    try:
        drive(sim, 30)
        sim.render()
        fish = sim.camera._fish
        m, d = sim.model, sim.data
        mujoco.mjv_updateScene(m, d, fish.scene_option, None, fish._faces[0][1],
                               mujoco.mjtCatBit.mjCAT_ALL.value, fish._scene)
        n = fish._scene.ngeom
        pos = np.array([g.pos for g in fish._scene.geoms[:n]], float)
        reach = fish._geoms.load().reaching(*fish.face_planes(d))
        assert reach.shape == (n, len(fish._faces))
        size = fish.layout.face_size
        for i, (k, cam, _) in enumerate(fish._faces):
            R = d.cam_xmat[cam.fixedcamid].reshape(3, 3)
            p = (pos - d.cam_xpos[cam.fixedcamid]) @ R         # camera axes: x right, y up, z backward
            z = -p[:, 2]
            x0, y0, w, h = fish.layout.crops[k]
            with np.errstate(divide='ignore', invalid='ignore'):
                u = 0.5 * size * (1.0 + p[:, 0] / z)            # face pixel coordinates (edges at integers)
                v = 0.5 * size * (1.0 - p[:, 1] / z)
            seen = (z > 0.2) & (u >= x0) & (u <= x0 + w) & (v >= y0) & (v <= y0 + h)
            assert not (seen & ~reach[:, i]).any(), 'face %s left out a geom it sees' % M.FISHEYE_FACES[k][0]
            if k != 0:
                assert reach[:, i].sum() < 0.25 * n
    finally:
        sim.close()


@pytest.mark.parametrize('size', [(160, 120, 170.0), (160, 120, 120.0), (128, 128, 180.0), (320, 240, 170.0),
                                  (640, 120, 90.0)])
def test_every_sample_lies_in_its_faces_crop_in_the_buffer(size):
    """Each fisheye pixel's bilinear sample (the fixed-point maps) and every neighbour it weighs lie in the
    buffer rectangle its face's crop was drawn into, at the face pixel the whole-face maps sample; crops do
    not overlap and keep their pixel parity."""
    width, height, fov = size
    L = FisheyeLayout(width, height, fov)
    (mx, my), fsize = fisheye_maps(width, height, fov)
    assert fsize == L.face_size
    bw, bh = L.buffer_size
    assert bw % 4 == 0
    owner = np.full((bh, bw), -1)
    rects = {}
    for k, crop in enumerate(L.crops):
        if crop is None:
            continue
        x0, y0, w, h = crop
        ox, oy = L.origins[k]
        assert 0 <= x0 and x0 + w <= fsize and 0 <= y0 and y0 + h <= fsize
        assert (ox - x0) % 2 == 0 and (oy - (fsize - y0 - h)) % 2 == 0
        assert ox + w <= bw and oy + h <= bh
        assert (owner[oy:oy + h, ox:ox + w] < 0).all(), 'crops overlap'
        owner[oy:oy + h, ox:ox + w] = k
        rects[k] = (ox, oy, w, h)
    inside = mx >= 0
    assert L.crops[0] is not None
    T = L.TAB
    bx = L.map1[..., 0].astype(int) * T + (L.map2 & (T - 1))
    by = L.map1[..., 1].astype(int) * T + (L.map2 // T)
    ix = np.rint(mx.astype(np.float64) * T).astype(int)
    iy = np.rint(my.astype(np.float64) * T).astype(int)
    assert (L.map1[~inside] < 0).all()
    for k, (ox, oy, w, h) in rects.items():
        sel = inside & (iy // (T * fsize) == k)
        x0, y0 = L.crops[k][:2]
        # the same 1/32 px sample: columns shifted, rows flipped (glReadPixels' bottom row first)
        assert np.array_equal(bx[sel], ix[sel] + T * (ox - x0))
        assert np.array_equal(by[sel], T * (oy + y0 + h - 1) - (iy[sel] - T * k * fsize))
        cx, cy = bx[sel] // T, by[sel] // T
        fx, fy = bx[sel] % T, by[sel] % T
        assert (cx >= ox).all() and (cy >= oy).all()
        assert (cx + (fx > 0) < ox + w).all() and (cy + (fy > 0) < oy + h).all()
    assert sum(inside & (iy // (T * fsize) == k) for k in rects).sum() == inside.sum()


def test_the_default_fisheye_draws_a_bit_more_than_half_the_faces_pixels():
    L = FisheyeLayout(160, 120, 170.0)
    assert L.face_size == 108                              # 2 ceil(f), f = 80 / (85 deg in rad) = 53.9
    drawn = sum(c[2] * c[3] for c in L.crops if c is not None)
    assert drawn < 0.6 * 5 * 108 * 108
    assert L.crops[0] == (0, 0, 108, 108)
    # right and left: the 45 to 85 degrees beside the front face; up and down: to the image's top and bottom
    assert L.crops[1][2] == L.crops[2][2] == 50 and L.crops[3][3] == L.crops[4][3] == 49


def test_the_published_intrinsics_are_the_equidistant_models():
    for width, height, fov in ((160, 120, 170.0), (128, 128, 120.0)):
        sim = Simulator(W.from_spec('empty', 0),
                        SimConfig(camera_model='fisheye', camera_width=width, camera_height=height,
                                  camera_fisheye_fov_deg=fov))
        try:
            f = 0.5 * width / math.radians(0.5 * fov)
            assert sim.camera_intrinsics() == (f, f, 0.5 * width, 0.5 * height)
            assert sim.camera_distortion() == ('equidistant', [0.0, 0.0, 0.0, 0.0])
            assert sim.render().shape == (height, width, 3)
            assert sim.camera_intrinsics() == (f, f, 0.5 * width, 0.5 * height)   # drawing changes nothing
        finally:
            sim.close()


def test_scene_geoms_reads_mujocos_geom_buffer():
    sim = Simulator(W.generate('urban', 0), SimConfig(camera_model='fisheye'))
    try:
        sim.render()
        scene = mujoco.MjvScene(sim.model, maxgeom=500)
        cam = mujoco.MjvCamera()
        mujoco.mjv_updateScene(sim.model, sim.data, sim.camera._scene_option, None, cam,
                               mujoco.mjtCatBit.mjCAT_ALL.value, scene)
        geoms = SceneGeoms(scene).load()
        n = scene.ngeom
        assert n > 10
        wrappers = scene.geoms
        assert np.array_equal(geoms._pos, np.array([wrappers[i].pos for i in range(n)], np.float64))
        keep = np.zeros(n, bool)
        keep[::3] = True
        objids = [wrappers[i].objid for i in range(n)]
        assert geoms.keep(keep) == keep.sum() == scene.ngeom
        assert [wrappers[i].objid for i in range(scene.ngeom)] == [o for o, k in zip(objids, keep) if k]
    finally:
        sim.close()


@pytest.mark.parametrize('camera_model', ['pinhole', 'fisheye'])
def test_the_renderers_start_without_the_hidden_heightfield_and_draw_the_same(camera_model):
    """The camera never draws the physics heightfield (its group is hidden): the renderer's context is made
    with it at 2 x 2 samples (hidden_hfields_small), and its pictures are those of a context made with the
    whole heightfield; the model gets its sizes back."""
    world = W.generate('offroad', 0)
    sim = Simulator(world, SimConfig(camera_model=camera_model))
    full = Simulator(world, SimConfig(camera_model=camera_model))
    try:
        sizes = (sim.model.hfield_nrow.copy(), sim.model.hfield_ncol.copy())
        assert sizes[0].min() > 100
        made = []
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(S, 'hidden_hfields_small',
                       lambda model, option: made.append(1) or contextlib.nullcontext())
            full.render()                                   # its context: the whole heightfield
        assert made == [1]
        real, small = S.hidden_hfields_small, []

        @contextlib.contextmanager
        def recorded(model, option):
            with real(model, option):
                small.append(model.hfield_nrow.copy())
                yield
        with pytest.MonkeyPatch.context() as mp:
            mp.setattr(S, 'hidden_hfields_small', recorded)
            sim.render()
        assert len(small) == 1 and (small[0] == 2).all()
        assert np.array_equal(sim.model.hfield_nrow, sizes[0])
        assert np.array_equal(sim.model.hfield_ncol, sizes[1])
        for _ in range(3):
            drive(sim, 10)
            drive(full, 10)
            assert np.array_equal(sim.render(), full.render())
        # a heightfield in a group the camera shows stays whole while a context is made
        opt = mujoco.MjvOption()
        opt.geomgroup[:] = 1
        with S.hidden_hfields_small(sim.model, opt):
            assert np.array_equal(sim.model.hfield_nrow, sizes[0])
        assert np.array_equal(sim.model.hfield_nrow, sizes[0])
    finally:
        sim.close()
        full.close()
