"""The camera and plan messages of a navigation run, as the plan tools read them (`plan_check`,
`plan_frames`, `plan_image`): the one topic of a bag with a given name suffix, the camera frames the model
takes (rgb8, bgr8) as RGB arrays, and a robot profile's camera block."""
import yaml

#: the camera encodings the model was trained on and the tools draw into
COLOUR_ENCODINGS = ("rgb8", "bgr8")


def topic(bag, suffix, prog):
    """The bag's one topic ending in ``suffix`` (in any namespace); SystemExit naming ``prog`` when it has
    none or more than one."""
    names = [t for t in bag.get_type_and_topic_info().topics if t.rstrip("/").endswith(suffix)]
    if len(names) != 1:
        raise SystemExit("%s: %s: %s topic %s in the bag" % (
            prog, bag.filename, "no" if not names else "more than one", suffix))
    return names[0]


def rgb(im):
    """A sensor_msgs/Image in COLOUR_ENCODINGS as uint8 [h, w, 3] RGB (badgr_planner.inputs.rgb_image: row
    padding (step) honoured); ValueError for another encoding or short data."""
    from badgr_planner.inputs import rgb_image
    if im.encoding not in COLOUR_ENCODINGS:
        raise ValueError("camera encoding %r (expected %s)" % (im.encoding, " or ".join(COLOUR_ENCODINGS)))
    return rgb_image(im)


def profile_camera(profile_path):
    """The ``camera`` block (x_m, y_m, z_m, pitch_rad [, yaw_rad]: the camera's pose in base_link) of the
    robot profile YAML at ``profile_path``; None when it has none."""
    with open(profile_path) as f:
        return (yaml.safe_load(f) or {}).get("camera")
