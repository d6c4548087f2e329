"""MJCF for a world plus the Jackal-like robot.

Geom groups (MuJoCo visual/ray groups):
    0  solid obstacles        camera + LIDAR + contact
    1  tall-grass tufts       camera + LIDAR, no contact (contype = conaffinity = 0)
    2  robot                  camera only (own body never hit by its LIDAR)
    3  physics heightfield    contact only: hidden from camera and LIDAR (drawing it is slow)
    4  visual ground          a flat textured plane showing the terrain classes, no contact
"""
import io
import math

import numpy as np

from . import world as W

GROUP_OBSTACLE, GROUP_TALL_GRASS, GROUP_ROBOT, GROUP_PHYSICS_GROUND, GROUP_VISUAL_GROUND = 0, 1, 2, 3, 4

# Robot geometry (Clearpath Jackal: 508 x 430 x 250 mm, 17 kg, wheel radius 98 mm, track 370 mm,
# wheelbase 262 mm, ground clearance ~65 mm).
CHASSIS_L, CHASSIS_W, CHASSIS_TOP = 0.508, 0.430, 0.250
GROUND_CLEARANCE = 0.065
WHEEL_R, WHEEL_HALF_W = 0.098, 0.02
TRACK, WHEELBASE = 0.37, 0.262
MASS_CHASSIS, MASS_WHEEL = 15.0, 0.5
WHEEL_ARMATURE = 0.04      # motor + gearbox inertia reflected to a wheel joint [kg m^2]
# Sensor mounts relative to base_link (chassis centre at axle height) [m]
IMU_POS = (0.0, 0.0, 0.02)
LASER_POS = (0.12, 0.0, 0.20)
CAMERA_POS = (0.25, 0.0, 0.14)
HEADLIGHT_DIFFUSE = "0.6 0.6 0.6"
CAMERA_PITCH_DEG = 8.0     # camera looks down by this much

# Terrain texture colours (RGB 0..1) and speckle amplitude, so classes look different to the camera.
TERRAIN_COLORS = {
    W.CONCRETE: ((0.62, 0.61, 0.58), 0.04),
    W.GRASS: ((0.25, 0.50, 0.16), 0.12),
    W.TALL_GRASS: ((0.42, 0.55, 0.22), 0.10),
    W.THICK_GRASS: ((0.14, 0.30, 0.10), 0.10),
    W.DIRT: ((0.50, 0.40, 0.28), 0.08),
}


def terrain_texture(world, terrain, px_per_m=16, max_px=1024):
    """RGB uint8 texture of the ground (row 0 = north edge, as images are drawn)."""
    sx, sy = world["size_m"]
    scale = min(px_per_m, max_px / max(sx, sy))
    w, h = max(8, int(sx * scale)), max(8, int(sy * scale))
    ny, nx = terrain.shape
    jj = np.clip((np.arange(w) + 0.5) / w * (nx - 1), 0, nx - 1).round().astype(int)
    ii = np.clip((np.arange(h) + 0.5) / h * (ny - 1), 0, ny - 1).round().astype(int)
    cls = terrain[ii[:, None], jj[None, :]]
    rng = np.random.default_rng([int(world["seed"]), 3])
    speck = rng.standard_normal((h, w))
    img = np.zeros((h, w, 3))
    for cid, (rgb, amp) in TERRAIN_COLORS.items():
        m = cls == cid
        if not m.any():
            continue
        img[m] = np.asarray(rgb) * (1.0 + amp * speck[m])[:, None]
        if cid in (W.GRASS, W.THICK_GRASS, W.TALL_GRASS):
            # blade-like streaks: brighten a sparse random subset
            streak = rng.random(m.sum()) < 0.15
            img[np.nonzero(m)[0][streak], np.nonzero(m)[1][streak]] *= 1.35
    # concrete slab joints every 1.5 m
    xs = (np.arange(w) + 0.5) / w * sx - sx / 2
    ys = (np.arange(h) + 0.5) / h * sy - sy / 2
    joint = (np.abs((xs[None, :] % 1.5) - 0.75) > 0.72) | (np.abs((ys[:, None] % 1.5) - 0.75) > 0.72)
    img[(cls == W.CONCRETE) & joint] *= 0.75
    img = np.clip(img * 255, 0, 255).astype(np.uint8)
    return img[::-1]   # row 0 of an image is north (+y); the texture maps it to +y


def _png(img):
    import cv2
    ok, buf = cv2.imencode(".png", img[:, :, ::-1])
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def _f(v):
    return " ".join("%.6g" % x for x in v)


def _yaw_quat(yaw):
    return (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))


#: Wheel-ground friction. MuJoCo's friction reference is a damper, a_ref = -b v_slip with
#: b = 2 / (dmax * timeconst), and its convex (Anitescu-type) contact model adds a normal acceleration of
#: about mu * b * |v_slip| to a sliding contact: a wheel that slips is pushed off the ground. A skid-steer
#: turn slips every wheel by tenths of a m/s, and with the default timeconst (0.02 s, b ~ 100 1/s) the
#: chassis hopped from wheel pair to wheel pair at 20-30 Hz (roll/pitch rate 0.26-0.30 rad/s turning at
#: 1 rad/s on flat concrete, more than driving straight on grass). 0.5 s (b ~ 4 1/s) brings that to
#: ~0.03 rad/s. Static friction still holds (the constraint still cancels the applied tangential
#: acceleration; only an existing slip decays more slowly).
WHEEL_FRICTION_TIMECONST_S = 0.5


def camera_axes():
    """(x, y, z) axes of the MuJoCo camera "front" in the body frame: x right, y up (pitched), looking along
    -z (forward, CAMERA_PITCH_DEG down)."""
    pitch = math.radians(CAMERA_PITCH_DEG)
    x = np.array([0.0, -1.0, 0.0])
    y = np.array([math.sin(pitch), 0.0, math.cos(pitch)])
    return x, y, np.cross(x, y)


# Cube faces of the fisheye camera: name -> (x axis, y axis) in the axes (X, Y, Z) of camera "front", each
# face a 90-degree square pinhole camera at the same position (front, right, left, up, down).
FISHEYE_FACES = (("f", (1, 0, 0), (0, 1, 0)), ("r", (0, 0, 1), (0, 1, 0)), ("l", (0, 0, -1), (0, 1, 0)),
                 ("u", (1, 0, 0), (0, 0, 1)), ("d", (1, 0, 0), (0, 0, -1)))


def build_mjcf(world, timestep=0.005, camera_fovy_deg=90.0, with_camera=True,
               wheel_friction_timeconst_s=WHEEL_FRICTION_TIMECONST_S, camera_faces=False):
    """Return (xml string, assets dict, terrain map, height array) for ``world``. ``camera_faces`` adds the
    fisheye camera's cube-face cameras "front_<face>" (FISHEYE_FACES) beside "front"."""
    W.validate(world)
    terrain = W.terrain_map(world)
    heights = W.heightfield(world, terrain)
    sx, sy = world["size_m"]
    ny, nx = terrain.shape
    zmax = max(float(heights.max()), 1e-3)
    tex = terrain_texture(world, terrain)
    assets = {"ground.png": _png(tex)}
    st = world["start"]
    z0 = WHEEL_R + 0.03 + float(heights.max())
    out = io.StringIO()
    p = out.write
    p('<mujoco model="badgr_%s">\n' % world["name"])
    p('  <compiler angle="radian" autolimits="true"/>\n')
    # Euler (semi-implicit), not implicitfast: implicitfast integrates the wheel servos' damping (kv) with
    # an effective wheel inertia I + h kv that the constraint solver does not see, so every step left a slip
    # that only the friction reference removed: the body outran its wheels (1.5 m/s on 1.0 m/s wheels after
    # a step command) and the servos fell short in turns. The servos are explicit here; WHEEL_ARMATURE keeps
    # them stable (h kv / I = 0.005 * 8 / 0.052 = 0.77 < 1 with the wheel in the air).
    p('  <option timestep="%g" integrator="Euler" cone="elliptic"/>\n' % timestep)
    p('  <size memory="64M"/>\n')
    p('  <statistic extent="10" center="0 0 0"/>\n')
    # coarse tessellation and no shadows/multisampling: llvmpipe renders this at hundreds of frames/s
    p('  <visual><global offwidth="640" offheight="480"/>'
      '<quality shadowsize="0" numslices="10" numstacks="4" numquads="1" offsamples="0"/>'
      '<map znear="0.01" zfar="10"/>'
      '<headlight ambient="0.45 0.45 0.45" diffuse="%s" specular="0 0 0"/>'
      '<rgba haze="0.7 0.8 0.9 1"/></visual>\n'
      # the cube faces keep one shading: the headlight (which turns with each face's camera) lights no
      # diffuse, a lamp fixed along camera "front"'s view direction does (what the headlight does for it)
      % ("0 0 0" if camera_faces else HEADLIGHT_DIFFUSE))
    p('  <asset>\n')
    p('    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.9 0.93 0.97" '
      'width="64" height="64"/>\n')
    p('    <texture name="ground" type="2d" file="ground.png"/>\n')
    p('    <material name="ground" texture="ground" texrepeat="1 1" texuniform="false" specular="0" '
      'shininess="0"/>\n')
    p('    <hfield name="terrain" nrow="%d" ncol="%d" size="%g %g %g 0.1"/>\n'
      % (ny, nx, sx / 2, sy / 2, zmax))
    p('  </asset>\n')
    p('  <default>\n')
    p('    <geom solref="0.02 1" solimp="0.9 0.95 0.001"/>\n')
    # obstacles: low friction (no wall climbing) and a compliant contact (like a bumper)
    p('    <default class="obstacle"><geom group="%d" friction="0.3 0.005 0.0001" condim="3" '
      'solref="0.03 1"/></default>\n' % GROUP_OBSTACLE)
    p('    <default class="grass"><geom group="%d" contype="0" conaffinity="0" rgba="0.55 0.62 0.25 1"/>'
      '</default>\n' % GROUP_TALL_GRASS)
    p('  </default>\n')
    p('  <worldbody>\n')
    p('    <light directional="true" pos="0 0 20" dir="0.3 0.2 -1" diffuse="0.5 0.5 0.5" '
      'castshadow="false"/>\n')
    p('    <geom name="ground_physics" type="hfield" hfield="terrain" group="%d" friction="1.0 0.005 0.0001" '
      'rgba="0.5 0.5 0.5 1"/>\n' % GROUP_PHYSICS_GROUND)
    p('    <geom name="ground_visual" type="plane" size="%g %g 5" pos="0 0 0.004" material="ground" '
      'contype="0" conaffinity="0" group="%d"/>\n' % (sx / 2, sy / 2, GROUP_VISUAL_GROUND))
    p('    <geom name="outside_visual" type="plane" size="%g %g 10" pos="0 0 -0.01" rgba="0.45 0.43 0.38 1" '
      'contype="0" conaffinity="0" group="%d"/>\n' % (sx, sy, GROUP_VISUAL_GROUND))
    for o in world["obstacles"]:
        size = o["size"]
        if o["shape"] == "cylinder":
            size = [size[0], size[1]]
        p('    <geom name="obs_%s" class="obstacle" type="%s" pos="%s" size="%s" quat="%s" rgba="%s"/>\n'
          % (o["name"], o["shape"], _f(o["pos"]), _f(size), _f(_yaw_quat(o.get("yaw", 0.0))), _f(o["rgba"])))
        if o.get("kind") == "tree":
            # canopy: visual only, out of the LIDAR plane
            p('    <geom type="ellipsoid" pos="%s" size="1.2 1.2 0.9" rgba="0.16 0.36 0.12 1" contype="0" '
              'conaffinity="0" group="%d"/>\n' % (_f((o["pos"][0], o["pos"][1], 2.9)), GROUP_VISUAL_GROUND))
    for k, (x, y, r, h) in enumerate(W.tall_grass_tufts(world)):
        p('    <geom name="tall_grass_%d" class="grass" type="box" pos="%s" size="%g %g %g" quat="%s"/>\n'
          % (k, _f((x, y, h / 2)), r, r, h / 2, _f(_yaw_quat(7.0 * k))))
    for k, (x, y, hs, h) in enumerate(W.thick_grass_clumps(world)):
        shade = 0.8 + 0.4 * ((k * 7919) % 100) / 100.0
        rgba = (0.16 * shade, 0.32 * shade, 0.09 * shade, 1.0)
        p('    <geom name="thick_grass_%d" type="box" pos="%s" size="%g %g %g" quat="%s" rgba="%s" '
          'contype="0" conaffinity="0" group="%d"/>\n'
          % (k, _f((x, y, h / 2)), hs, hs, h / 2, _f(_yaw_quat(3.0 * k)), _f(rgba), GROUP_VISUAL_GROUND))
    # The robot. base_link = chassis body frame at axle height.
    chassis_h = (CHASSIS_TOP - GROUND_CLEARANCE) / 2
    chassis_zc = GROUND_CLEARANCE + chassis_h - WHEEL_R
    p('    <body name="base_link" pos="%s" quat="%s">\n'
      % (_f((st["x"], st["y"], z0)), _f(_yaw_quat(st["yaw"]))))
    p('      <freejoint name="root"/>\n')
    p('      <geom name="chassis" type="box" size="%g %g %g" pos="0 0 %g" mass="%g" rgba="0.95 0.75 0.1 1" '
      'solref="0.03 1" '
      'group="%d" friction="0.3 0.005 0.0001"/>\n'
      % (CHASSIS_L / 2, CHASSIS_W / 2, chassis_h, chassis_zc, MASS_CHASSIS, GROUP_ROBOT))
    p('      <geom name="top_plate" type="box" size="%g %g 0.005" pos="0 0 %g" rgba="0.1 0.1 0.1 1" '
      'contype="0" conaffinity="0" mass="0" group="%d"/>\n'
      % (CHASSIS_L / 2 - 0.02, CHASSIS_W / 2 - 0.02, chassis_zc + chassis_h, GROUP_ROBOT))
    p('      <site name="imu" pos="%s"/>\n' % _f(IMU_POS))
    p('      <site name="laser" pos="%s"/>\n' % _f(LASER_POS))
    if with_camera:
        # MuJoCo cameras look along their -z with +y up: rotate so it looks along +x, pitched down.
        axes = np.stack(camera_axes())   # rows X, Y, Z of camera "front" in the body frame
        p('      <camera name="front" pos="%s" xyaxes="%s %s" fovy="%g"/>\n'
          % (_f(CAMERA_POS), _f(axes[0]), _f(axes[1]), camera_fovy_deg))
        if camera_faces:
            for name, fx, fy in FISHEYE_FACES:
                p('      <camera name="front_%s" pos="%s" xyaxes="%s %s" fovy="90"/>\n'
                  % (name, _f(CAMERA_POS), _f(np.asarray(fx, float) @ axes),
                     _f(np.asarray(fy, float) @ axes)))
            p('      <light name="camera_lamp" directional="true" pos="%s" dir="%s" diffuse="%s" '
              'specular="0 0 0" '
              'castshadow="false"/>\n' % (_f(CAMERA_POS), _f(-axes[2]), HEADLIGHT_DIFFUSE))
    for name, x, y in (("front_left", WHEELBASE / 2, TRACK / 2), ("front_right", WHEELBASE / 2, -TRACK / 2),
                       ("rear_left", -WHEELBASE / 2, TRACK / 2), ("rear_right", -WHEELBASE / 2, -TRACK / 2)):
        p('      <body name="wheel_%s" pos="%g %g 0">\n' % (name, x, y))
        p('        <joint name="wheel_%s" type="hinge" axis="0 1 0" damping="0.02" armature="%g"/>\n'
          % (name, WHEEL_ARMATURE))
        p('        <geom name="wheel_%s" type="cylinder" size="%g %g" quat="0.7071068 0.7071068 0 0" '
          'mass="%g" rgba="0.1 0.1 0.1 1" group="%d" friction="1.0 0.005 0.0001" condim="3"/>\n'
          % (name, WHEEL_R, WHEEL_HALF_W, MASS_WHEEL, GROUP_ROBOT))
        p('      </body>\n')
    p('    </body>\n')
    p('  </worldbody>\n')
    # Explicit wheel-ground pairs (they replace the dynamic ones) for their own friction reference; see
    # WHEEL_FRICTION_TIMECONST_S. Friction: 1.0 both tangential directions, spin/roll as the geoms.
    p('  <contact>\n')
    for name in ("front_left", "front_right", "rear_left", "rear_right"):
        p('    <pair geom1="wheel_%s" geom2="ground_physics" condim="3" friction="1 1 0.005 0.0001 0.0001" '
          'solreffriction="%g 1"/>\n' % (name, wheel_friction_timeconst_s))
    p('  </contact>\n')
    p('  <actuator>\n')
    for name in ("front_left", "front_right", "rear_left", "rear_right"):
        p('    <velocity name="%s" joint="wheel_%s" kv="8" forcerange="-6 6"/>\n' % (name, name))
    p('  </actuator>\n')
    p('  <sensor>\n')
    p('    <accelerometer name="accel" site="imu"/>\n')
    p('    <gyro name="gyro" site="imu"/>\n')
    p('    <framequat name="quat" objtype="site" objname="imu"/>\n')
    p('  </sensor>\n')
    p('</mujoco>\n')
    return out.getvalue(), assets, terrain, heights


def compile_model(world, **kw):
    """Compile ``world`` into (MjModel, terrain map, heights)."""
    import mujoco
    xml, assets, terrain, heights = build_mjcf(world, **kw)
    model = mujoco.MjModel.from_xml_string(xml, assets)
    zmax = model.hfield_size[0][2]
    # hfield rows run along +y starting at -sy/2, matching terrain_map.
    model.hfield_data[:] = (heights / zmax).ravel().astype(np.float32)
    return model, terrain, heights
