"""Reading bags (no rospy; the rosbag Python API only): `BagReader`, the one way the stack's export and
`export --check` open a bag and iterate its messages, and `read_streams`, the streams export needs.

Every stream is read in one pass over the bag. Images are kept as raw serialised bytes and only the ones
export actually uses (at most one per 4 Hz step) are deserialised and resized: that is most of export's
speed on 10 Hz camera bags.
"""

import bz2
import math
import os
import struct

import cv2
import numpy as np

from badgr_learning.collector.state_machine import KIND_FLIP, KIND_STUCK
from badgr_learning.orientation import yaw_of

# Logical stream name -> message types accepted.
STREAM_TYPES = {
    'image': ('sensor_msgs/Image', 'sensor_msgs/CompressedImage'),
    'cmd_vel': ('geometry_msgs/Twist', 'geometry_msgs/TwistStamped'),
    'odometry': ('nav_msgs/Odometry',),
    'gps': ('sensor_msgs/NavSatFix',),
    'heading': ('badgr_msgs/Heading',),
    'collision': ('badgr_msgs/Collision',),
    'bumpiness': ('badgr_msgs/Bumpiness',),
    'status': ('badgr_msgs/CollectorStatus',),
}


class BagError(Exception):
    """A bag export cannot use: the message names the bag and, where one is at fault, the topic."""


def _match_topic(bag_topics, name):
    """Bag topics that are `name` in any namespace ('/camera/image_raw', '/robot1/camera/image_raw')."""
    name = name.strip('/')
    return sorted(t for t in bag_topics if t.strip('/') == name or t.endswith('/' + name))


def resolve_topics(bag_name, topic_info, topics, required, counts=None):
    """Map logical streams to the bag's topics.

    topic_info: {topic: msg_type} of the bag. topics: {stream: relative topic name}. required: streams that
    must be present. counts: {topic: message count}, to refuse required streams without messages.
    Returns {stream: bag topic}; absent optional streams are left out. Every problem is collected and
    raised at once (one BagError naming each stream), so a user fixes them in one go.
    """
    resolved, problems = resolve_topics_all(topic_info, topics, required, counts)
    if problems:
        raise BagError('%s: %s (the bag has: %s)' % (
            bag_name, '; '.join(problems), ', '.join(sorted(topic_info)) or 'no topics'))
    return resolved


def resolve_topics_all(topic_info, topics, required, counts=None):
    """({stream: bag topic}, [problem, ...]): resolve_topics without raising."""
    resolved, problems = {}, []
    for stream, name in topics.items():
        cands = _match_topic(topic_info, name)
        if stream == 'image' and not cands:
            cands = _match_topic(topic_info, name.rstrip('/') + '/compressed')
        if len(cands) > 1:
            problems.append('topic %r (%s) matches several topics %s; record one robot per bag or set the '
                            'full name' % (name, stream, cands))
            continue
        if not cands:
            if stream in required:
                problems.append('required topic %r (%s) is missing' % (name, stream))
            continue
        t = cands[0]
        if topic_info[t] not in STREAM_TYPES[stream]:
            problems.append('topic %s (%s) has type %s, expected %s'
                            % (t, stream, topic_info[t], ' or '.join(STREAM_TYPES[stream])))
            continue
        if counts is not None and stream in required and counts.get(t, 0) == 0:
            problems.append('required topic %s (%s) has no messages' % (t, stream))
            continue
        resolved[stream] = t
    return resolved, problems


# Image encodings export refuses by name: depth and other non-colour data that would pass as a picture.
DEPTH_ENCODINGS = ('16uc1', '16sc1', '32fc1', '32sc1', '64fc1', 'mono16', 'type_16uc1', 'type_32fc1')


def image_encoding_problem(pytype, raw):
    """None, or why the image message (serialised) is not a colour picture (depth, 16-bit, float)."""
    msg = pytype()
    msg.deserialize(raw)
    # CompressedImage formats: "png", "rgb8; jpeg compressed bgr8", "16UC1; compressedDepth png"
    if hasattr(msg, 'format'):
        fmt = msg.format.lower()
        tokens = fmt.replace(';', ' ').split()
        if 'compresseddepth' in tokens or any(t in DEPTH_ENCODINGS for t in tokens):
            return 'compressed image format %r is depth / non-colour, not a camera picture' % msg.format
        return None
    enc = msg.encoding.lower()
    if enc in DEPTH_ENCODINGS or enc.startswith(('16', '32', '64')) or enc.endswith(('16', 'fc1', 'fc3')):
        return 'image encoding %r is depth / non-colour, not a camera picture' % msg.encoding
    return None


def header_stamp(raw):
    """Header stamp [s] of a serialised message that starts with a std_msgs/Header, read without
    deserialising it: uint32 seq, then time (uint32 secs, uint32 nsecs), little endian."""
    _, secs, nsecs = struct.unpack_from('<3I', raw, 0)
    return secs + 1e-9 * nsecs


def _stamp(msg):
    s = msg.header.stamp
    return s.secs + 1e-9 * s.nsecs


class Streams:
    """The columns read from one bag. Times are in seconds of the chosen time base."""

    def __init__(self):
        self.topics = {}
        self.image_t, self.image_raw, self.image_type = [], [], None
        self.image_pytype = None
        self.image_header_t, self.image_bag_t = [], []   # header stamp and record time of each image
        self.cmd_t, self.cmd = [], []              # [linear m/s, angular rad/s]
        self.odom_t, self.odom = [], []            # [x m, y m, yaw rad]
        self.gps_t, self.gps = [], []              # [lat deg, lon deg, alt m] (NaN without a fix)
        self.heading_t, self.heading = [], []      # [rad]
        self.coll_t, self.coll = [], []            # [collision, flip, stuck]
        self.bump_t, self.bump = [], []            # [angular_speed_radps, bumpy]
        self.status_t, self.status = [], []        # [state]
        self.offsets = {}                          # stream -> [header stamp - record time] [s]
        self.headerless = set()                    # streams whose messages have no header (Twist cmd_vel)
        self.camera_info = None                    # the first CameraInfo beside the image topic, or None

    def finish(self):
        """Lists -> sorted numpy arrays (bag order is by record time; header order may differ)."""
        def arr(t, v, width):
            t = np.asarray(t, np.float64)
            v = np.asarray(v, np.float64).reshape(len(t), width)
            order = np.argsort(t, kind='stable')
            return t[order], v[order]
        self.cmd_t, self.cmd = arr(self.cmd_t, self.cmd, 2)
        self.odom_t, self.odom = arr(self.odom_t, self.odom, 3)
        self.gps_t, self.gps = arr(self.gps_t, self.gps, 3)
        self.heading_t, self.heading = arr(self.heading_t, self.heading, 1)
        self.coll_t, self.coll = arr(self.coll_t, self.coll, 3)
        self.bump_t, self.bump = arr(self.bump_t, self.bump, 2)
        self.status_t, self.status = arr(self.status_t, self.status, 1)
        t = np.asarray(self.image_t, np.float64)
        order = np.argsort(t, kind='stable')
        self.image_t = t[order]
        self.image_raw = [self.image_raw[i] for i in order]
        self.image_header_t = np.asarray(self.image_header_t, np.float64)[order]
        self.image_bag_t = np.asarray(self.image_bag_t, np.float64)[order]


def collision_row(collision, kind):
    """A Streams.coll row of one events/collision message: (collision, flip, stuck) as 0/1 floats."""
    return (float(collision), float(collision and kind == KIND_FLIP), float(collision and kind == KIND_STUCK))


def _iter_messages(bag, topics):
    """(topic, serialised bytes, message class, record time [s]) of the topics, chunk by chunk.

    Bag format 2.0 chunks are decompressed once and their records parsed here: about 5x less Python work
    per message than rosbag's indexed read_messages (which also builds genpy times and seeks per
    message). Order is chunk order (record order for `rosbag record`); Streams.finish() sorts by time.
    Other bag versions go through rosbag's reader.
    """
    chunks = getattr(bag, '_chunks', None)
    headers = getattr(bag, '_chunk_headers', None)
    if getattr(bag, 'version', None) != 200 or chunks is None or headers is None:
        for topic, raw, t in bag.read_messages(topics=topics, raw=True):
            yield topic, raw[1], raw[4], t.secs + 1e-9 * t.nsecs
        return
    from rosbag.bag import _get_message_type  # rosbag's own (cached) class from the recorded definition
    want = {cid: c.topic for cid, c in bag._connections.items() if c.topic in topics}
    pytype = {cid: _get_message_type(bag._connections[cid]) for cid in want}
    unpack_from = struct.unpack_from
    f = bag._file
    for ci in chunks:
        if not any(cid in want for cid in ci.connection_counts):
            continue
        ch = headers[ci.pos]
        f.seek(ch.data_pos)
        raw = f.read(ch.compressed_size)
        if len(raw) != ch.compressed_size:
            raise IOError('chunk at byte %d truncated (%d of %d bytes)'
                          % (ci.pos, len(raw), ch.compressed_size))
        raw = bag._encryptor.decrypt_chunk(raw)
        if ch.compression == 'lz4':
            import roslz4
            buf = roslz4.decompress(raw)
        elif ch.compression == 'bz2':
            buf = bz2.decompress(raw)
        elif ch.compression == 'none':
            buf = raw
        else:
            raise IOError('unsupported chunk compression %r' % ch.compression)
        if len(buf) != ch.uncompressed_size:
            raise IOError('chunk at byte %d: %d bytes after decompression, header says %d'
                          % (ci.pos, len(buf), ch.uncompressed_size))
        pos, n = 0, len(buf)
        while pos < n:
            hlen, = unpack_from('<I', buf, pos)
            p = pos + 4
            hend = p + hlen
            op = conn = None
            secs = nsecs = 0
            while p < hend:
                flen, = unpack_from('<I', buf, p)
                p += 4
                eq = buf.index(b'=', p, p + flen)
                name = buf[p:eq]
                if name == b'op':
                    op = buf[eq + 1]
                elif name == b'conn':
                    conn, = unpack_from('<I', buf, eq + 1)
                elif name == b'time':
                    secs, nsecs = unpack_from('<II', buf, eq + 1)
                p += flen
            if hend > n:
                raise IOError('record header runs past the chunk at byte %d' % ci.pos)
            dlen, = unpack_from('<I', buf, hend)
            d0 = hend + 4
            if d0 + dlen > n:
                raise IOError('record data runs past the chunk at byte %d' % ci.pos)
            if op == 2 and conn in want:
                yield want[conn], buf[d0:d0 + dlen], pytype[conn], secs + 1e-9 * nsecs
            pos = d0 + dlen


def _bag_summary(bag):
    """({topic: type}, {topic: message count}, start [s], end [s]) from the chunk infos (no index)."""
    topic_info = {c.topic: c.datatype for c in bag._connections.values()}
    counts = {}
    chunks = getattr(bag, '_chunks', None)
    if chunks:
        for ci in chunks:
            for cid, n in ci.connection_counts.items():
                t = bag._connections[cid].topic
                counts[t] = counts.get(t, 0) + n
        return (topic_info, counts, min(c.start_time.to_sec() for c in chunks),
                max(c.end_time.to_sec() for c in chunks))
    info = bag.get_type_and_topic_info().topics
    counts = {t: v.message_count for t, v in info.items()}
    if not sum(counts.values()):
        return topic_info, counts, 0.0, 0.0
    return topic_info, counts, bag.get_start_time(), bag.get_end_time()


class BagReader:
    """One bag, open for reading: its summary (topic_info {topic: type}, counts {topic: messages}, t_start,
    t_end [s] of record time) and `messages(topics)`. Opening failures raise BagError naming the bag.

    Bags are opened without the per-message connection index (the chunk reader does not need it: that saves
    a third of the time of a small-message-heavy bag); bag versions other than 2.0 are reopened with it."""

    def __init__(self, path):
        import rosbag  # imported here so the rest of the library (model, training) works without ROS
        self.path = path
        self.name = os.path.basename(path)
        try:
            bag = rosbag.Bag(path, 'r', skip_index=True)
            if bag.version != 200:
                bag.close()
                bag = rosbag.Bag(path, 'r')
        except rosbag.ROSBagUnindexedException:
            raise BagError('%s: bag is unindexed or its index is damaged (recording interrupted, or a '
                           'truncated / corrupt file); try `rosbag reindex %s`' % (self.name, self.name))
        except Exception as e:  # truncated header, not a bag, unreadable
            raise BagError('%s: cannot open bag: %s: %s' % (self.name, type(e).__name__, e))
        self._bag = bag
        try:
            self.topic_info, self.counts, self.t_start, self.t_end = _bag_summary(bag)
        except Exception:
            bag.close()
            raise

    def messages(self, topics):
        """(topic, serialised bytes, message class, record time [s]) of the topics, in chunk order."""
        return _iter_messages(self._bag, topics)

    def close(self):
        self._bag.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def camera_info_topic(topic_info, image_topic):
    """The sensor_msgs/CameraInfo topic of an image topic: `camera_info` beside it (image_transport's
    convention: /camera/image_raw -> /camera/camera_info, /camera/image_raw/compressed too); None if the
    bag has none."""
    ns = image_topic.rstrip('/')
    for _ in range(2):
        ns = ns.rsplit('/', 1)[0]
        t = ns + '/camera_info'
        if topic_info.get(t) == 'sensor_msgs/CameraInfo':
            return t
    return None


def read_streams(path, topics, required, time_source='bag'):
    """Read one bag into Streams. Raises BagError with the bag and topic named on any problem."""
    with BagReader(path) as bag:
        name = bag.name
        topic_info, counts = bag.topic_info, bag.counts
        resolved = resolve_topics(name, topic_info, topics, required, counts)
        s = Streams()
        s.topics = resolved
        s.image_type = topic_info[resolved['image']] if 'image' in resolved else None
        by_topic = {t: k for k, t in resolved.items()}
        info_topic = camera_info_topic(topic_info, resolved['image']) if 'image' in resolved else None
        if info_topic:
            by_topic[info_topic] = 'camera_info'
        current = None
        try:
            for topic, data, pytype, tb in bag.messages(list(by_topic)):
                current = topic
                stream = by_topic[topic]
                if stream == 'image':
                    if not s.image_raw:
                        why = image_encoding_problem(pytype, data)
                        if why:
                            raise BagError('%s: %s: %s (depth and non-colour images are refused; set '
                                           'topics: image: to the colour camera)' % (name, topic, why))
                    s.image_raw.append(data)
                    s.image_pytype = pytype
                    th = header_stamp(data)  # without deserialising the pixels
                    s.image_header_t.append(th)
                    s.image_bag_t.append(tb)
                    s.image_t.append(th if time_source == 'header' else tb)
                    s.offsets.setdefault(stream, []).append(th - tb)
                    continue
                if stream == 'camera_info':
                    if s.camera_info is None:   # the first one: the lens does not change within a bag
                        msg = pytype()
                        msg.deserialize(data)
                        s.camera_info = {'topic': topic, 'distortion_model': msg.distortion_model,
                                         'width': int(msg.width), 'fx': float(msg.K[0])}
                    continue
                msg = pytype()
                msg.deserialize(data)
                t = tb
                if hasattr(msg, 'header'):
                    th = _stamp(msg)
                    s.offsets.setdefault(stream, []).append(th - tb)
                    if time_source == 'header':
                        t = th
                else:
                    s.headerless.add(stream)
                if stream == 'cmd_vel':
                    tw = msg.twist if hasattr(msg, 'twist') else msg
                    s.cmd_t.append(t)
                    s.cmd.append((tw.linear.x, tw.angular.z))
                elif stream == 'odometry':
                    p = msg.pose.pose
                    s.odom_t.append(t)
                    s.odom.append((p.position.x, p.position.y, yaw_of(p.orientation)))
                elif stream == 'gps':
                    s.gps_t.append(t)
                    if msg.status.status < 0:
                        s.gps.append((math.nan, math.nan, math.nan))
                    else:
                        s.gps.append((msg.latitude, msg.longitude, msg.altitude))
                elif stream == 'heading':
                    s.heading_t.append(t)
                    s.heading.append(msg.heading_rad)
                elif stream == 'collision':
                    s.coll_t.append(t)
                    s.coll.append(collision_row(msg.collision, msg.kind))
                elif stream == 'bumpiness':
                    s.bump_t.append(t)
                    s.bump.append((msg.angular_speed_radps, float(msg.bumpy)))
                elif stream == 'status':
                    s.status_t.append(t)
                    s.status.append(msg.state)
        except BagError:
            raise
        except Exception as e:  # corrupt chunk, bad compression, truncated data
            raise BagError('%s: corrupt or truncated bag (last good message on %s): %s: %s'
                           % (name, current or 'none', type(e).__name__, e))
        s.duration_s = bag.t_end - bag.t_start
        s.message_count = sum(counts.values())
    s.finish()
    return s


def _raw_image_to_array(msg, bag_name):
    enc = msg.encoding.lower()
    channels = {'rgb8': 3, 'bgr8': 3, 'mono8': 1, '8uc1': 1, '8uc3': 3, 'rgba8': 4, 'bgra8': 4}
    if enc not in channels:
        raise BagError('%s: image encoding %r is not supported (rgb8, bgr8, rgba8, bgra8, mono8)'
                       % (bag_name, msg.encoding))
    c = channels[enc]
    h, w, step = msg.height, msg.width, msg.step
    data = np.frombuffer(msg.data, dtype=np.uint8)
    if h == 0 or w == 0 or step < w * c or data.size < h * step:
        raise BagError('%s: malformed image %dx%d step %d with %d bytes' % (bag_name, w, h, step, data.size))
    img = data[:h * step].reshape(h, step)[:, :w * c].reshape(h, w, c)
    if enc in ('bgr8', '8uc3'):
        img = img[:, :, ::-1]
    elif enc == 'bgra8':
        img = img[:, :, 2::-1]
    elif enc == 'rgba8':
        img = img[:, :, :3]
    elif c == 1:
        img = np.repeat(img, 3, axis=2)
    return img


def decode_image(pytype, raw, height, width, bag_name):
    """Serialised Image / CompressedImage -> uint8 [height, width, 3] RGB (cv2.INTER_AREA resize)."""
    msg = pytype()
    msg.deserialize(raw)
    if hasattr(msg, 'format'):  # CompressedImage
        buf = np.frombuffer(msg.data, dtype=np.uint8)
        img = cv2.imdecode(buf, cv2.IMREAD_COLOR) if buf.size else None
        if img is None:
            raise BagError('%s: cannot decode compressed image (format %r)' % (bag_name, msg.format))
        img = img[:, :, ::-1]
    else:
        img = _raw_image_to_array(msg, bag_name)
    return resize_rgb(img, height, width)


def resize_rgb(img, height, width):
    """uint8 [h, w, 3] -> [height, width, 3] with cv2.INTER_AREA (unchanged at that size): export's resize."""
    if img.shape[0] != height or img.shape[1] != width:
        img = cv2.resize(np.ascontiguousarray(img), (width, height), interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(img)


def sim_terrain_names():
    """{code: name} of badgr_msgs/SimGroundTruth's TERRAIN_* constants (0 concrete, 1 grass, ...): the
    simulator's ground-truth terrain, for the evaluation scripts (never a label)."""
    from badgr_msgs.msg import SimGroundTruth
    return {v: k[len('TERRAIN_'):].lower() for k, v in vars(SimGroundTruth).items()
            if k.startswith('TERRAIN_')}
