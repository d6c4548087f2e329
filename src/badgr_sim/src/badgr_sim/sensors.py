"""The simulated Jackal's sensors and the samples they produce.

Each sensor reads the MuJoCo state it needs and adds its own noise, drawn from its own random stream (the
simulator spawns one per sensor from the noise seed, ``simulator.NOISE_STREAMS``), so a sensor that is off,
or read more or less often, never changes another's noise. Per-run errors (gyro bias, wheel calibration,
compass bias, the GPS's wandering bias) are drawn when the sensor is made. No ROS here.
"""
import contextlib
import math
from dataclasses import dataclass, field
from typing import List

import mujoco
import numpy as np

from . import model as M


@dataclass
class ImuSample:
    stamp: float
    orientation_wxyz: np.ndarray         # imu_link in the world ENU frame
    angular_velocity: np.ndarray         # imu_link frame [rad/s]
    linear_acceleration: np.ndarray      # specific force in imu_link, +9.81 z at rest [m/s^2]


@dataclass
class OdomSample:
    stamp: float
    x: float                             # odom frame [m]
    y: float
    yaw: float                           # [rad]
    v: float                             # body forward speed from the wheels [m/s]
    w: float                             # yaw rate from the IMU gyro [rad/s]


@dataclass
class ScanSample:
    stamp: float
    ranges: np.ndarray                   # float32 [beams]; +inf where nothing within range_max


@dataclass
class ImageSample:
    stamp: float
    rgb: np.ndarray                      # uint8 [height, width, 3]


@dataclass
class GpsSample:
    stamp: float
    latitude_deg: float
    longitude_deg: float
    altitude_m: float
    variance_m2: float


@dataclass
class CompassSample:
    stamp: float
    heading_rad: float                   # ENU yaw in (-pi, pi]
    variance_rad2: float


@dataclass
class GroundTruth:
    stamp: float
    position: np.ndarray                 # world [m]
    orientation_wxyz: np.ndarray
    linear_velocity_body: np.ndarray     # [m/s]
    angular_velocity_body: np.ndarray    # [rad/s]
    in_contact: bool                     # touched a solid obstacle since the previous sample
    contact_geom: str
    contact_force_n: float
    terrain: int
    flipped: bool
    wheel_speed_mps: float               # mean true wheel rim speed [m/s]


@dataclass
class Readings:
    """What fell due during one control period (lists are empty when nothing was due)."""
    time: float
    imu: List[ImuSample] = field(default_factory=list)
    odom: List[OdomSample] = field(default_factory=list)
    scan: List[ScanSample] = field(default_factory=list)
    image: List[ImageSample] = field(default_factory=list)
    gps: List[GpsSample] = field(default_factory=list)
    compass: List[CompassSample] = field(default_factory=list)
    ground_truth: List[GroundTruth] = field(default_factory=list)


def wrap_angle(a):
    """Wrap to (-pi, pi]."""
    a = math.fmod(a + math.pi, 2 * math.pi)
    if a <= 0:
        a += 2 * math.pi
    return a - math.pi


def quat_yaw(q):
    w, x, y, z = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def _quat_mul_floats(a, b):
    """quat_mul on lists of floats: the same operations in the same order."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


class Imu:
    """MuJoCo's accelerometer, gyro and orientation at the imu site, with white noise and a constant gyro
    bias."""

    def __init__(self, config, model, rng):
        self.config = config
        self.rng = rng
        self._adr = {n: model.sensor_adr[model.sensor(n).id] for n in ("accel", "gyro", "quat")}
        self.gyro_bias = rng.normal(0.0, config.gyro_bias_radps, 3)
        self.last_gyro = np.zeros(3)     # the latest gyro reading: odometry's yaw rate

    def read(self, data, t):
        c = self.config
        sd = data.sensordata
        a0, g0, q0 = self._adr["accel"], self._adr["gyro"], self._adr["quat"]
        gyro = sd[g0:g0 + 3] + self.gyro_bias + self.rng.normal(0.0, c.gyro_noise_radps, 3)
        accel = sd[a0:a0 + 3] + self.rng.normal(0.0, c.accel_noise_mps2, 3)
        q = sd[q0:q0 + 4].copy()
        if c.orientation_noise_rad > 0:
            e = self.rng.normal(0.0, c.orientation_noise_rad, 3) * 0.5
            dq = np.array([1.0, e[0], e[1], e[2]])
            # = quat_mul(q, dq / np.linalg.norm(dq)) bit for bit (the norm is sqrt(dq . dq) there too), in
            # Python floats: a fifth of the time of numpy's scalar arithmetic
            dq = (dq / math.sqrt(dq.dot(dq))).tolist()
            q = np.array(_quat_mul_floats(q.tolist(), dq))
        self.last_gyro = gyro
        return ImuSample(t, q, gyro, accel)


class WheelOdometry:
    """Wheel speeds (with a per-run calibration error and noise) for the forward speed, the gyro for yaw,
    integrated at the midpoint heading over its period."""

    def __init__(self, config, rng, period_s):
        self.config = config
        self.rng = rng
        self.period_s = period_s
        self.wheel_scale = 1.0 + rng.normal(0.0, config.wheel_scale_error)
        self.pose = np.zeros(3)          # x, y, yaw in the odom frame

    def read(self, wheel_qvel, yaw_rate, t):
        v = M.WHEEL_R * self.wheel_scale * float(wheel_qvel.mean())
        v *= 1.0 + self.rng.normal(0.0, self.config.wheel_speed_noise)
        w = float(yaw_rate)
        dt = self.period_s
        x, y, yaw = self.pose
        yaw_mid = yaw + 0.5 * w * dt
        self.pose = np.array([x + v * dt * math.cos(yaw_mid), y + v * dt * math.sin(yaw_mid),
                              wrap_angle(yaw + w * dt)])
        return OdomSample(t, float(self.pose[0]), float(self.pose[1]), float(self.pose[2]), v, w)


class Lidar:
    """A planar 360 degree scan by ray casting against obstacles and tall grass (what a real LIDAR sees),
    angle_min = -pi, increment 2 pi / beams, in the laser frame (= base_link's orientation)."""

    def __init__(self, config, model, rng):
        self.config = config
        self.rng = rng
        self._site = model.site("laser").id
        n = config.lidar_beams
        self.angle_min = -math.pi
        self.angle_increment = 2 * math.pi / n
        ang = self.angle_min + self.angle_increment * np.arange(n)
        self._ray_local = np.stack([np.cos(ang), np.sin(ang), np.zeros(n)], axis=1)
        self._ray_vec = np.zeros(3 * n)
        self._ray_geom = np.zeros(n, np.int32)
        self._ray_dist = np.zeros(n)
        self._ray_group = np.zeros(6, np.uint8)
        self._ray_group[M.GROUP_OBSTACLE] = 1
        self._ray_group[M.GROUP_TALL_GRASS] = 1

    def read(self, model, data):
        """Ranges [beams] (float32), +inf where no return; noisy, clipped to range_min."""
        c = self.config
        R = data.site_xmat[self._site].reshape(3, 3)
        np.matmul(self._ray_local, R.T, out=self._ray_vec.reshape(-1, 3))
        mujoco.mj_multiRay(model, data, data.site_xpos[self._site], self._ray_vec, self._ray_group,
                           1, -1, self._ray_geom, self._ray_dist, None, c.lidar_beams, c.lidar_range_max_m)
        r = self._ray_dist.copy()
        miss = self._ray_geom < 0
        if c.lidar_noise_m > 0:
            r += self.rng.normal(0.0, c.lidar_noise_m, r.size)
        r = np.clip(r, c.lidar_range_min_m, c.lidar_range_max_m)
        r[miss] = np.inf
        return r.astype(np.float32)


class Gps:
    """The body's position through the local tangent plane, with white noise and a bias that wanders as a
    first-order Gauss-Markov process (correlation time gps_bias_tau_s; constant when it is 0)."""

    def __init__(self, config, ltp, rng, period_s):
        self.config = config
        self.ltp = ltp
        self.rng = rng
        self.period_s = period_s
        self.bias = rng.normal(0.0, config.gps_bias_m, 2)

    def read(self, position, t):
        c = self.config
        if c.gps_bias_tau_s > 0:
            a = math.exp(-self.period_s / c.gps_bias_tau_s)
            self.bias = a * self.bias + math.sqrt(1 - a * a) * self.rng.normal(0.0, c.gps_bias_m, 2)
        e = position[0] + self.bias[0] + self.rng.normal(0.0, c.gps_noise_m)
        n = position[1] + self.bias[1] + self.rng.normal(0.0, c.gps_noise_m)
        lat, lon, alt = self.ltp.to_geodetic(e, n, position[2] + self.rng.normal(0.0, 2 * c.gps_noise_m))
        return GpsSample(t, lat, lon, alt, c.gps_noise_m ** 2 + c.gps_bias_m ** 2)


class Compass:
    """The body's ENU yaw with white noise and a constant per-run bias."""

    def __init__(self, config, rng):
        self.config = config
        self.rng = rng
        self.bias = rng.normal(0.0, config.compass_bias_rad)

    def read(self, quat_wxyz, t):
        c = self.config
        h = wrap_angle(quat_yaw(quat_wxyz) + self.bias + self.rng.normal(0.0, c.compass_noise_rad))
        return CompassSample(t, h, c.compass_noise_rad ** 2 + c.compass_bias_rad ** 2)


class Camera:
    """The front camera, rendered offscreen on first use (obstacles, tall grass, robot, ground).

    pinhole: camera "front" (camera_fovy_deg). fisheye: the equidistant model r = f theta (theta: angle from
    the optical axis; f = half the width / half of camera_fisheye_fov_deg), resampled with OpenCV from five
    90-degree cube faces ("front_<face>", model.FISHEYE_FACES) at the same pose; pixels beyond half the field
    of view are black, as outside a lens's image circle. The fisheye draws each face's part that the image
    samples (FisheyeLayout) into its own viewport of one offscreen buffer, reads the buffer once and remaps
    it with fixed-point maps: the picture of rendering the five whole faces and remapping them (see
    FisheyeLayout)."""

    def __init__(self, config, model):
        self.config = config
        self.model = model
        self.fisheye = config.camera_model == "fisheye"
        self.renderer = None
        self._scene_option = None
        self._rgb = None
        self._fish = None

    def _ensure_renderer(self):
        if self.renderer is None:
            c = self.config
            opt = mujoco.MjvOption()
            opt.geomgroup[:] = 0
            for g in (M.GROUP_OBSTACLE, M.GROUP_TALL_GRASS, M.GROUP_ROBOT, M.GROUP_VISUAL_GROUND):
                opt.geomgroup[g] = 1
            opt.sitegroup[:] = 0
            self._scene_option = opt
            if self.fisheye:
                self._fish = FisheyeRenderer(self.model, FisheyeLayout(
                    c.camera_width, c.camera_height, c.camera_fisheye_fov_deg), opt)
                self.renderer = self._fish
                return
            h, w = c.camera_height, c.camera_width
            self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, w)
            self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, h)
            with hidden_hfields_small(self.model, opt):
                self.renderer = mujoco.Renderer(self.model, h, w)
            self._rgb = np.zeros((h, w, 3), np.uint8)

    def render(self, data):
        """uint8 [height, width, 3]."""
        self._ensure_renderer()
        if self.fisheye:
            return self._fish.render(data)
        self.renderer.update_scene(data, camera="front", scene_option=self._scene_option)
        return self.renderer.render(out=self._rgb).copy()

    def intrinsics(self):
        """(fx, fy, cx, cy) [px]; fisheye: f of r = f theta."""
        c = self.config
        if self.fisheye:
            f = fisheye_focal(c.camera_width, c.camera_fisheye_fov_deg)
            return f, f, 0.5 * c.camera_width, 0.5 * c.camera_height
        fy = 0.5 * c.camera_height / math.tan(math.radians(c.camera_fovy_deg) / 2)
        return fy, fy, 0.5 * c.camera_width, 0.5 * c.camera_height

    def distortion(self):
        """(ROS CameraInfo distortion_model, D)."""
        return ("equidistant", [0.0] * 4) if self.fisheye else ("plumb_bob", [0.0] * 5)

    def close(self):
        if self.renderer is not None:
            self.renderer.close()
            self.renderer = None
            self._fish = None


@contextlib.contextmanager
def hidden_hfields_small(model, scene_option):
    """While an MjrContext is made: heightfields that no geom shown with ``scene_option`` draws (the
    physics ground, model.GROUP_PHYSICS_GROUND, is hidden from the camera) at 2 x 2 samples, then their
    sizes back. mjr_makeContext turns every heightfield into a display list of its triangles (0.65-0.97 s
    CPU at 401 x 401 samples, nearly all of a renderer's start) that such a camera never calls."""
    shown = np.asarray(scene_option.geomgroup, bool)
    hf = model.geom_type == mujoco.mjtGeom.mjGEOM_HFIELD
    drawn = set(model.geom_dataid[hf & shown[np.clip(model.geom_group, 0, shown.size - 1)]].tolist())
    hide = np.array([i for i in range(model.nhfield) if i not in drawn], int)
    nrow, ncol = model.hfield_nrow[hide].copy(), model.hfield_ncol[hide].copy()
    try:
        model.hfield_nrow[hide] = np.minimum(nrow, 2)
        model.hfield_ncol[hide] = np.minimum(ncol, 2)
        yield
    finally:
        model.hfield_nrow[hide] = nrow
        model.hfield_ncol[hide] = ncol


def fisheye_focal(width, fov_deg):
    """f [px] of an equidistant fisheye whose width spans fov_deg."""
    return 0.5 * width / math.radians(0.5 * fov_deg)


def fisheye_rays(width, height, fov_deg):
    """Unit rays [h, w, 3] of the equidistant fisheye's pixels in the optical frame (x right, y down, z
    forward; pixel (u, v) at (u - cx, v - cy) from the principal point, cx = width / 2 as the CameraInfo), and
    the mask of pixels within half the field of view."""
    f = fisheye_focal(width, fov_deg)
    u, v = np.meshgrid(np.arange(width, dtype=np.float64) - 0.5 * width,
                       np.arange(height, dtype=np.float64) - 0.5 * height)
    theta = np.hypot(u, v) / f
    phi = np.arctan2(v, u)
    rays = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)
    return rays, theta <= math.radians(0.5 * fov_deg) + 1e-9


def fisheye_maps(width, height, fov_deg):
    """((map_x, map_y) float32 [h, w] into the atlas of cube faces stacked top to bottom, face size [px]).
    Pixels outside the field of view map outside the atlas (black with BORDER_CONSTANT)."""
    f = fisheye_focal(width, fov_deg)
    size = int(2 * math.ceil(f))          # face resolution at its centre >= the fisheye's at its centre
    rays, inside = fisheye_rays(width, height, fov_deg)
    d = rays * np.array([1.0, -1.0, -1.0])  # optical -> camera "front" axes (x right, y up, looking along -z)
    best = np.full(rays.shape[:2], -np.inf)
    mx = np.full(rays.shape[:2], -10.0)
    my = np.full(rays.shape[:2], -10.0)
    for k, (_, fx, fy) in enumerate(M.FISHEYE_FACES):
        fx, fy = np.asarray(fx, float), np.asarray(fy, float)
        fz = np.cross(fx, fy)
        a, b, c = d @ fx, d @ fy, -(d @ fz)   # right, up, forward components in the face's camera
        take = inside & (c > best) & (c > 1e-6)
        cs = np.where(c > 1e-6, c, 1.0)
        # pixel centres at integer + 0.5 in the face image (row 0 at the top), kept inside the face
        fu = np.clip(0.5 * size * (1.0 + a / cs) - 0.5, 0.0, size - 1.0)
        fv = np.clip(0.5 * size * (1.0 - b / cs) - 0.5, 0.0, size - 1.0)
        mx = np.where(take, fu, mx)
        my = np.where(take, k * size + fv, my)
        best = np.where(take, c, best)
    return (mx.astype(np.float32), my.astype(np.float32)), size


class FisheyeLayout:
    """Where the fisheye samples its cube faces, and one offscreen buffer holding only those parts.

    fisheye_maps gives, per fisheye pixel, its bilinear sample in the atlas of whole faces (size x size px
    each, stacked top to bottom). Face k is drawn only over ``crops[k] = (x0, y0, w, h)``: the pixel
    rectangle (in the face image, row 0 at the top) that its samples and their bilinear neighbours fall in
    (None: no sample falls in that face, which is not drawn). The crops sit in rows in a buffer of
    ``buffer_size`` (width, height) px, at ``origins[k]`` (left, bottom) in OpenGL's window coordinates;
    ``map1, map2`` (cv2.convertMaps' CV_16SC2 pair: the 1/32 px fixed point cv2.remap makes of float maps
    itself) sample that buffer as glReadPixels returns it, bottom row first. A crop drawn with the face's
    frustum narrowed to it (``frustum``) has its pixel centres where the whole face has them, so the image
    is the one remapped from the five whole faces."""

    TAB = 32                   # cv2.remap's INTER_TAB_SIZE: samples at 1/32 px

    def __init__(self, width, height, fov_deg):
        (mx, my), size = fisheye_maps(width, height, fov_deg)
        self.width, self.height, self.face_size = width, height, size
        T = self.TAB
        # the samples in cv2.remap's fixed point (it rounds float maps so itself: cv2.convertMaps)
        ix = np.rint(mx.astype(np.float64) * T).astype(np.int64)
        iy = np.rint(my.astype(np.float64) * T).astype(np.int64)
        face = np.where(mx >= 0, iy // (T * size), -1)
        fy = iy - face * (T * size)
        n = len(M.FISHEYE_FACES)
        self.crops, self.origins = [None] * n, [None] * n
        for k in range(n):
            sel = face == k
            if not sel.any():
                continue
            # the samples' pixels and, where their weight is not 0, their right and lower neighbours
            x0, y0 = int((ix[sel] // T).min()), int((fy[sel] // T).min())
            x1 = min(size - 1, int((-(-ix[sel] // T)).max()))     # ceil
            y1 = min(size - 1, int((-(-fy[sel] // T)).max()))
            self.crops[k] = (x0, y0, x1 - x0 + 1, y1 - y0 + 1)
        # shelves, left to right: a new row once a row would pass 3 face widths (so at most 3 x 2 faces).
        # A crop keeps the parity of its place in the whole face, in x and in OpenGL's y (up from the
        # face's bottom row: size - y0 - h): the rasterizer shades 2 x 2 pixel quads, and a quad shifted by
        # one pixel takes other texture derivatives (a ground texel's level differs then, up to 13 grey).
        row_w = row_h = bottom = buf_w = 0
        for k in range(n):
            if self.crops[k] is None:
                continue
            x0, y0, w, h = self.crops[k]
            left = row_w + (row_w - x0) % 2
            if row_w and left + w > 3 * size:
                bottom, row_w, row_h = bottom + row_h, 0, 0
                left = x0 % 2
            low = bottom + (bottom - (size - y0 - h)) % 2
            self.origins[k] = (left, low)
            row_w, row_h = left + w, max(row_h, low + h - bottom)
            buf_w = max(buf_w, row_w)
        # rows of whole 4-byte words, glReadPixels' default packing
        self.buffer_size = (-(-buf_w // 4) * 4, bottom + row_h)
        bx = np.full(mx.shape, -10 * T)
        by = np.full(mx.shape, -10 * T)
        for k in range(n):
            if self.crops[k] is None:
                continue
            x0, y0, w, h = self.crops[k]
            ox, oy = self.origins[k]
            sel = face == k
            # face pixel (u, v), v down from the face's top row, is buffer pixel (ox + u - x0, row
            # oy + y0 + h - 1 - v from the bottom): in fixed point the same samples with the same weights
            bx[sel] = ix[sel] + T * (ox - x0)
            by[sel] = T * (oy + y0 + h - 1) - fy[sel]
        # cv2.convertMaps' CV_16SC2 pair: whole pixels, and the index of the 1/32 fractions' weights
        self.map1 = np.stack([bx // T, by // T], axis=-1).astype(np.int16)
        self.map2 = ((by & (T - 1)) * T + (bx & (T - 1))).astype(np.uint16)

    def frustum(self, k, near):
        """(center, halfwidth, bottom, top) at distance ``near`` of face k's 90-degree frustum narrowed to its
        crop (MuJoCo's mjvGLCamera frustum fields)."""
        x0, y0, w, h = self.crops[k]
        s = float(self.face_size)
        left, right = near * (2.0 * x0 / s - 1.0), near * (2.0 * (x0 + w) / s - 1.0)
        top, bottom = near * (1.0 - 2.0 * y0 / s), near * (1.0 - 2.0 * (y0 + h) / s)
        return 0.5 * (left + right), 0.5 * (right - left), bottom, top


class FisheyeRenderer:
    """The fisheye's offscreen renderer (MuJoCo's low-level mjv/mjr API): one mjv_updateScene per frame (the
    geoms do not depend on the camera), then per face its camera and lights (mjv_updateCamera,
    mjv_makeLights: what mjv_updateScene does for that camera), its frustum narrowed to its crop, the geoms
    whose bounding spheres reach into that frustum (SceneGeoms; the others draw no pixel there: ``cull``
    False draws every geom in every face, the same picture) and mjr_render into the crop's viewport; one
    mjr_readPixels of the buffer and one cv2.remap."""

    def __init__(self, model, layout, scene_option, max_geom=10000, cull=True):
        self.model, self.layout, self.scene_option = model, layout, scene_option
        bw, bh = layout.buffer_size
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, bw)
        model.vis.global_.offheight = max(model.vis.global_.offheight, bh)
        self._gl = mujoco.GLContext(bw, bh)
        self._gl.make_current()
        with hidden_hfields_small(model, scene_option):
            self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100.value)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        self._scene = mujoco.MjvScene(model=model, maxgeom=max_geom)
        self._geoms = SceneGeoms(self._scene) if cull else None
        near = model.vis.map.znear * model.stat.extent
        far = model.vis.map.zfar * model.stat.extent
        self._faces, planes, ids = [], [], []
        for k, (name, _, _) in enumerate(M.FISHEYE_FACES):
            if layout.crops[k] is None:
                continue
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
            cam.fixedcamid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "front_" + name)
            if cam.fixedcamid < 0:
                raise ValueError('the model has no fisheye face camera "front_%s" (camera_faces)' % name)
            ox, oy = layout.origins[k]
            self._faces.append((k, cam, mujoco.MjrRect(ox, oy, *layout.crops[k][2:])))
            planes.append(_frustum_planes(layout.frustum(k, 1.0), near, far))
            ids.append(cam.fixedcamid)
        self._planes = np.stack(planes)           # [faces, 6, 4] in each face camera's axes
        self._cam_ids = np.array(ids)
        self._frustum = {}
        self._buffer = np.zeros((bh, bw, 3), np.uint8)
        self._read_rect = mujoco.MjrRect(0, 0, bw, bh)

    def face_planes(self, data):
        """(normals [faces, 6, 3], offsets [faces, 6]) of the faces' frustums in the world frame."""
        # camera axes: x right, y up, z backward (cam_xmat's columns); the planes' z is forward
        R = data.cam_xmat[self._cam_ids].reshape(-1, 3, 3) * np.array([1.0, 1.0, -1.0])
        normals = np.einsum("fpj,fij->fpi", self._planes[:, :, :3], R)
        offsets = self._planes[:, :, 3] - np.einsum("fpi,fi->fp", normals, data.cam_xpos[self._cam_ids])
        return normals, offsets

    def render(self, data):
        import cv2
        m, scn, con, geoms = self.model, self._scene, self._con, self._geoms
        self._gl.make_current()
        mujoco.mjv_updateScene(m, data, self.scene_option, None, self._faces[0][1],
                               mujoco.mjtCatBit.mjCAT_ALL.value, scn)
        if geoms is not None:
            reach = geoms.load().reaching(*self.face_planes(data))
        for i, (k, cam, rect) in enumerate(self._faces):
            if i:
                mujoco.mjv_updateCamera(m, data, cam, scn)
                mujoco.mjv_makeLights(m, data, scn)
            for eye in scn.camera:
                fr = self._frustum.get((k, eye.frustum_near))
                if fr is None:
                    fr = self._frustum[(k, eye.frustum_near)] = self.layout.frustum(k, eye.frustum_near)
                eye.frustum_center, eye.frustum_width, eye.frustum_bottom, eye.frustum_top = fr
            if geoms is not None:
                geoms.keep(reach[:, i])
            mujoco.mjr_render(rect, scn, con)
        mujoco.mjr_readPixels(self._buffer, None, self._read_rect, con)
        return cv2.remap(self._buffer, self.layout.map1, self.layout.map2, cv2.INTER_LINEAR,
                         borderMode=cv2.BORDER_CONSTANT, borderValue=0)

    def close(self):
        if self._con is not None:
            self._gl.make_current()
            self._con.free()
            self._con = None
            self._gl.free()
            self._gl = None
            self._geoms = None


def _frustum_planes(frustum, near, far):
    """[6, 4] planes (n, d) of a frustum given at distance 1 as (center, halfwidth, bottom, top), in camera
    axes x right, y up, z forward: a point p is inside where n . p + d >= 0 for every row (|n| = 1)."""
    c, hw, b, t = frustum
    left, right = c - hw, c + hw
    rows = [(1.0, 0.0, -left, 0.0), (-1.0, 0.0, right, 0.0), (0.0, 1.0, -b, 0.0), (0.0, -1.0, t, 0.0),
            (0.0, 0.0, 1.0, -near), (0.0, 0.0, -1.0, far)]
    planes = np.array(rows)
    planes /= np.linalg.norm(planes[:, :3], axis=1, keepdims=True)
    return planes


class SceneGeoms:
    """The geoms of an mjvScene as one numpy record array over MuJoCo's own buffer (mjvGeom as in MuJoCo's
    mjvisualize.h, checked against the bindings' fields before use), so that a face hands mjr_render only
    the geoms that can reach it: ``load`` copies the scene's geoms after mjv_updateScene, ``reaching``
    tells which of them have a bounding sphere (modelrbound) not wholly outside a frustum's planes, and
    ``keep`` writes back, in their order, a subset of them as the scene's geoms. Geoms without a bounding
    sphere (planes, decor: modelrbound 0) always reach. mjr_render draws the scene's geoms in order, so
    those drawn keep their order and their pixels."""

    DTYPE = np.dtype({"names": ["type", "objid", "size", "pos", "modelrbound"],
                      "formats": [np.int32, np.int32, (np.float32, 3), (np.float32, 3), np.float32],
                      "offsets": [0, 12, 40, 52, 248], "itemsize": 256})
    MARGIN_M = 1e-3            # beyond float32 rounding of positions and planes

    def __init__(self, scene):
        import ctypes
        self.scene = scene
        g = scene.geoms
        stride = g[1].pos.ctypes.data - g[0].pos.ctypes.data
        base = g[0].pos.ctypes.data - self.DTYPE.fields["pos"][1]
        if stride != self.DTYPE.itemsize or g[0].size.ctypes.data != base + self.DTYPE.fields["size"][1]:
            raise RuntimeError("mjvGeom's layout (MuJoCo %s) is not the one SceneGeoms knows (stride %d): "
                               "FisheyeRenderer(cull=False) works without it" % (mujoco.__version__, stride))
        buf = (ctypes.c_char * (stride * scene.maxgeom)).from_address(base)
        self._raw = np.frombuffer(buf, np.uint8).reshape(scene.maxgeom, stride)
        self._rec = self._raw.view(self.DTYPE).reshape(scene.maxgeom)
        self._wrappers = g
        self._checked = -1
        self._all = None

    def _check(self, n):
        """The record view agrees with the bindings' fields for the first n geoms (once per scene size)."""
        rec = self._rec[:n]
        for i in range(n):
            w = self._wrappers[i]
            same = (rec["type"][i] == w.type and rec["objid"][i] == w.objid
                    and rec["modelrbound"][i] == w.modelrbound
                    and np.array_equal(rec["pos"][i], w.pos) and np.array_equal(rec["size"][i], w.size))
            if not same:
                raise RuntimeError("mjvGeom's layout (MuJoCo %s) is not the one SceneGeoms knows (geom %d): "
                                   "FisheyeRenderer(cull=False) works without it" % (mujoco.__version__, i))
        self._checked = n

    def load(self):
        """Take the scene's geoms as they are now (after mjv_updateScene); returns self."""
        n = self.scene.ngeom
        if n != self._checked:
            self._check(n)
        self._all = self._raw[:n].copy()
        rec = self._all.view(self.DTYPE).reshape(n)
        self._pos = rec["pos"].astype(np.float64)
        r = rec["modelrbound"].astype(np.float64)
        self._always = r <= 0
        self._reach = r * (1.0 + 1e-6) + self.MARGIN_M
        return self

    def reaching(self, normals, offsets):
        """[geoms, frustums] bool: the loaded geom's sphere is not wholly outside any plane of the frustum
        (normals [frustums, planes, 3] of unit length, offsets [frustums, planes]: inside where
        normal . p + offset >= 0)."""
        d = np.einsum("gi,fpi->gfp", self._pos, normals) + offsets
        return self._always[:, None] | (d >= -self._reach[:, None, None]).all(axis=2)

    def keep(self, mask):
        """The scene's geoms := the loaded geoms where mask, in their order; returns how many."""
        keep = np.flatnonzero(mask)
        self._raw[:keep.size] = self._all[keep]
        self.scene.ngeom = keep.size
        return keep.size
