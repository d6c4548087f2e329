"""Planner inputs recorded in an episode bag, for replaying planning steps (the precision agreement check).

An episode bag of `badgr_eval run --bags` (or any bag with `camera/image_raw` and `planner/plan`) holds, per
planning step, the camera image it planned on (Plan.header.stamp), the plan it chose and the goal's bearing
and distance. A step's inputs are that image at the model's size (area interpolation, as the planner
resizes), the running estimate before the step (the previous plan), the goal in base_link and the time since
the previous step. The model's size is its model.json's (`model_image_hw`), never a constant here. Saved as
one compressed .npz; `write_raw` lays them out as the raw arrays that `badgr_planner_agreement` reads.
"""
import json
import os

import cv2
import numpy as np

KEYS = ('images', 'means', 'goals', 'elapsed')


def model_image_hw(model_path):
    """(height, width) of the input image of the model.pt at model_path, from the model.json beside it (the
    planner's contract)."""
    with open(os.path.join(os.path.dirname(os.path.abspath(model_path)), 'model.json')) as f:
        meta = json.load(f)
    return int(meta['image_height']), int(meta['image_width'])


def rgb_image(msg):
    """An rgb8 / bgr8 / rgba8 / bgra8 / mono8 sensor_msgs/Image as uint8 [h, w, 3] RGB. Not cv_bridge: its
    Python imgmsg_to_cv2 (Debian 12) ignores `step`, so rows padded past width x channels come out sheared."""
    channels = {'rgb8': 3, 'bgr8': 3, 'rgba8': 4, 'bgra8': 4, 'mono8': 1}
    if msg.encoding not in channels:
        raise ValueError("unsupported image encoding '%s' (%s)" % (msg.encoding, ', '.join(channels)))
    c = channels[msg.encoding]
    rows = np.frombuffer(msg.data, np.uint8)
    if rows.size < msg.step * msg.height:
        raise ValueError('image data shorter than step * height')
    img = rows[:msg.step * msg.height].reshape(msg.height, msg.step)[:, :msg.width * c]
    img = img.reshape(msg.height, msg.width, c)
    conv = {'bgr8': cv2.COLOR_BGR2RGB, 'rgba8': cv2.COLOR_RGBA2RGB, 'bgra8': cv2.COLOR_BGRA2RGB,
            'mono8': cv2.COLOR_GRAY2RGB}.get(msg.encoding)
    return cv2.cvtColor(img, conv) if conv is not None else img


def _model_size(img, image_hw):
    if img.shape[:2] == tuple(image_hw):
        return np.ascontiguousarray(img)
    return cv2.resize(img, (image_hw[1], image_hw[0]), interpolation=cv2.INTER_AREA)


def from_bag(path, image_hw, camera_topic='camera/image_raw', plan_topic='planner/plan', max_steps=0,
             start_s=0.0):
    """The planning steps of the learned policy in the bag at path, from start_s seconds after its first
    plan, at most max_steps (0: all), with images at image_hw (the model's, `model_image_hw`): dict of
    images uint8 [T, height, width, 3], means float32 [T, H, 2],
    goals float32 [T, 2], elapsed float32 [T]. A step counts when it and the step before it planned (a
    non-empty sequence) and its camera image is in the bag. Raises ValueError when no step qualifies."""
    import rosbag
    images, plans = {}, []
    with rosbag.Bag(path) as bag:
        topics = bag.get_type_and_topic_info().topics
        for t in (camera_topic, plan_topic):
            if t not in topics:
                raise ValueError('%s has no topic %s (has: %s)' % (path, t, ', '.join(sorted(topics))))
        for topic, msg, _ in bag.read_messages([camera_topic, plan_topic]):
            stamp = msg.header.stamp.to_nsec()
            if topic == camera_topic:
                images[stamp] = msg
            else:
                plans.append(msg)
    out = {k: [] for k in KEYS}
    t0 = None
    for prev, cur in zip(plans, plans[1:]):
        if not len(prev.angular_radps) or len(cur.angular_radps) != len(prev.angular_radps):
            continue
        t0 = cur.header.stamp.to_sec() if t0 is None else t0
        if cur.header.stamp.to_sec() - t0 < start_s:
            continue
        img = images.get(cur.header.stamp.to_nsec())
        if img is None:
            continue
        out['images'].append(_model_size(rgb_image(img), image_hw))
        out['means'].append(np.stack([prev.linear_mps, prev.angular_radps], -1))
        b, d = cur.goal_bearing_rad, cur.goal_distance_m
        out['goals'].append([d * np.cos(b), d * np.sin(b)])
        out['elapsed'].append((cur.header.stamp - prev.header.stamp).to_sec())
        if max_steps and len(out['images']) >= max_steps:
            break
    if not out['images']:
        raise ValueError('%s: no planning step with its image and a previous plan' % path)
    dtypes = {'images': np.uint8, 'means': np.float32, 'goals': np.float32, 'elapsed': np.float32}
    return {k: np.ascontiguousarray(np.asarray(v, dtypes[k])) for k, v in out.items()}


def save(path, inputs):
    np.savez_compressed(path, **{k: inputs[k] for k in KEYS})


def load(path):
    with np.load(path) as z:
        missing = [k for k in KEYS if k not in z]
        if missing:
            raise ValueError('%s lacks %s' % (path, ', '.join(missing)))
        return {k: z[k] for k in KEYS}


def write_raw(inputs, directory):
    """The raw little-endian arrays badgr_planner_agreement reads; returns the number of steps."""
    os.makedirs(directory, exist_ok=True)
    for key, ext in (('images', 'u8'), ('means', 'f32'), ('goals', 'f32'), ('elapsed', 'f32')):
        little = inputs[key].astype('<' + inputs[key].dtype.str[1:])
        little.tofile(os.path.join(directory, '%s.%s' % (key, ext)))
    return int(inputs['images'].shape[0])
