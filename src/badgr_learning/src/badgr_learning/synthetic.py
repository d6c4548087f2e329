"""Synthetic bags with controlled stamps, for export's tests and bench/export.py.

The robot drives along +x at `speed` m/s from x = 0 at t = t0 (yaw 0), so the pose at any time is known
by hand. Image i (10 Hz, stamped t0 + 0.1 i + image_offset) is a uniform image of value (i % 200) + 20 in
every channel (with a per-channel offset for colour checks), so which image a step used can be read back.
Collisions, bumpy terrain and reset manoeuvres happen in the given [start, end) intervals (seconds after
t0). Needs the ROS Python message modules (sensor_msgs, nav_msgs, badgr_msgs) but no roscore.
"""

import math

import numpy as np


def image_value(i):
    """Grey level of synthetic image i (red channel; green +1, blue +2)."""
    return (i % 200) + 20


def _in(t, intervals):
    return any(a <= t < b for a, b in intervals)


def write_synthetic_bag(path, duration_s=10.0, t0=1000.0, speed=1.0, width=160, height=120,
                        encoding='rgb8', compressed=False, collisions=(), bumpy=(), resets=(),
                        collision_kind=None,
                        omit=(), namespace='', sensors=False, textured=False, camera_hz=10.0,
                        image_offset=0.01, compression='lz4', chunk_threshold=768 * 1024, header_offset_s=0.0,
                        compressed_format='png'):
    """Write a bag; returns its duration in seconds.

    collisions / bumpy / resets: lists of (start_s, end_s) relative to t0. During a reset the collector
    status is BACKING_UP and cmd_vel reverses. collision_kind: the Collision.kind of the collision messages
    (default KIND_CLOSE, a LIDAR detector's). sensors: also scan (10 Hz, 360 rays) and IMU (100 Hz), the
    bulk of a real bag. textured: images with noise (compress like camera images) instead of uniform ones.
    """
    import genpy
    import rosbag
    from badgr_msgs.msg import Bumpiness, Collision, CollectorStatus, Heading
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import CompressedImage, Image, Imu, LaserScan, NavSatFix

    ns = namespace.strip('/')
    pre = '/' + ns + '/' if ns else '/'
    rng = np.random.default_rng(0)
    noise = rng.integers(0, 60, size=(height, width, 3), dtype=np.uint8) if textured else None
    events = []  # (t, topic, msg)

    def stamp(msg, t):
        msg.header.stamp = genpy.Time.from_sec(t + header_offset_s)

    def add(t, topic, msg):
        if topic.split('/')[0] not in omit and topic not in omit:
            events.append((t, pre + topic, msg))

    n_img = int(round(duration_s * camera_hz))
    for i in range(n_img):
        t = t0 + i / camera_hz + image_offset
        v = image_value(i)
        base = np.empty((height, width, 3), np.uint8)
        base[:, :, 0], base[:, :, 1], base[:, :, 2] = v, v + 1, v + 2
        if noise is not None:
            base = base + noise
        if compressed:
            import cv2
            m = CompressedImage(format='jpeg')
            stamp(m, t)
            ok, buf = cv2.imencode('.png', base[:, :, ::-1])
            m.format = compressed_format
            m.data = buf.tobytes()
            add(t, 'camera/image_raw/compressed', m)
            continue
        m = Image(height=height, width=width, encoding=encoding)
        stamp(m, t)
        if encoding == 'rgb8':
            px = base
        elif encoding == 'bgr8':
            px = base[:, :, ::-1]
        elif encoding == 'mono8':
            px = base[:, :, :1]
        elif encoding == 'rgba8':
            px = np.concatenate([base, np.full((height, width, 1), 255, np.uint8)], axis=2)
        else:
            px = base
        px = np.ascontiguousarray(px)
        m.step = width * px.shape[2]
        m.data = px.tobytes()
        add(t, 'camera/image_raw', m)

    for i in range(int(round(duration_s * 10))):
        t = t0 + i * 0.1
        tw = Twist()
        if _in(t - t0, resets):
            tw.linear.x = -0.5
        else:
            tw.linear.x = speed
            tw.angular.z = 0.1 * math.sin(0.1 * i)
        add(t, 'cmd_vel', tw)
        c = Collision(collision=_in(t - t0, collisions), source=Collision.SOURCE_LIDAR,
                      kind=(Collision.KIND_CLOSE if collision_kind is None else collision_kind)
                      if _in(t - t0, collisions) else Collision.KIND_NONE)
        stamp(c, t)
        add(t, 'events/collision', c)
        b_on = _in(t - t0, bumpy)
        b = Bumpiness(angular_speed_radps=0.5 if b_on else 0.05, threshold_radps=0.3, bumpy=b_on,
                      window_s=1.0, samples=100)
        stamp(b, t)
        add(t, 'events/bumpiness', b)
        st = CollectorStatus(state=CollectorStatus.STATE_BACKING_UP if _in(t - t0, resets)
                             else CollectorStatus.STATE_DRIVING)
        stamp(st, t)
        add(t, 'collector/status', st)
        h = Heading(heading_rad=0.0)
        stamp(h, t)
        add(t, 'compass/heading', h)
        if i % 2 == 0:
            g = NavSatFix(latitude=37.9 + 1e-6 * i, longitude=-122.3, altitude=10.0)
            stamp(g, t)
            add(t, 'navsat/fix', g)
        if sensors:
            sc = LaserScan(angle_min=-math.pi, angle_max=math.pi, angle_increment=2 * math.pi / 360,
                           range_min=0.1, range_max=30.0)
            stamp(sc, t)
            sc.ranges = (5.0 + rng.random(360)).astype(np.float32).tolist()
            add(t, 'scan', sc)
    for i in range(int(round(duration_s * 50))):
        t = t0 + i * 0.02
        o = Odometry()
        stamp(o, t)
        o.header.frame_id = 'odom'
        o.child_frame_id = 'base_link'
        o.pose.pose.position.x = speed * (t - t0)
        o.pose.pose.orientation.w = 1.0
        o.twist.twist.linear.x = speed
        add(t, 'odometry/filtered', o)
    if sensors:
        for i in range(int(round(duration_s * 100))):
            t = t0 + i * 0.01
            m = Imu()
            stamp(m, t)
            m.orientation.w = 1.0
            m.linear_acceleration.z = 9.81
            add(t, 'imu/data', m)
    events.sort(key=lambda e: e[0])
    with rosbag.Bag(path, 'w', compression=compression, chunk_threshold=chunk_threshold) as bag:
        for t, topic, msg in events:
            bag.write(topic, msg, genpy.Time.from_sec(t))
    return duration_s
