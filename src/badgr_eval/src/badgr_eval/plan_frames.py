"""plan_frames: camera frames with the planned path drawn in (paper Fig. 10), from a bag of a navigation run.

    rosrun badgr_eval plan_frames BAG --out DIR [--every-s 2.0] [--cols 4] [--profile YAML] [--ground-z-m Z]

The bag needs camera/image_raw (rgb8 | bgr8), camera/camera_info and planner/plan (in any namespace), e.g.
`rosbag record -O run.bag camera/image_raw camera/camera_info planner/plan` beside navigate.launch. Writes
DIR/frame_<stamp>.png for one plan every --every-s seconds (the image planned on, matched by
Plan.header.stamp) and DIR/montage.png (a grid of them, --cols wide, scaled 3x).
"""
import argparse
import os
import sys

import numpy as np

from badgr_eval import path_overlay as P
from badgr_eval import plan_bag


def frames(bag_path, every_s=2.0, camera=None, ground_z_m=P.SIM_GROUND_Z_M):
    """[(stamp_s, annotated RGB image)] for one plan every every_s seconds of the plan stamps."""
    import rosbag
    out = []
    with rosbag.Bag(bag_path) as bag:
        t_img, t_info, t_plan = (plan_bag.topic(bag, s, "plan_frames")
                                 for s in ("camera/image_raw", "camera/camera_info", "planner/plan"))
        info = next((m for _, m, _ in bag.read_messages([t_info])), None)
        if info is None:
            raise SystemExit("plan_frames: %s: no CameraInfo" % bag_path)
        images = {m.header.stamp.to_nsec(): m for _, m, _ in bag.read_messages([t_img])
                  if m.encoding in plan_bag.COLOUR_ENCODINGS}
        last = None
        for _, plan, _ in bag.read_messages([t_plan]):
            t = plan.header.stamp.to_sec()
            im = images.get(plan.header.stamp.to_nsec())
            if im is None or not plan.position_x_m or (last is not None and t - last < every_s):
                continue
            last = t
            out.append((t, P.draw_plan_msg(plan_bag.rgb(im), plan, info, camera, ground_z_m)))
    return out


def montage(images, cols=4, scale=3):
    import cv2
    h, w = images[0].shape[:2]
    rows = (len(images) + cols - 1) // cols
    grid = np.full((rows * h, cols * w, 3), 255, np.uint8)
    for i, im in enumerate(images):
        r, c = divmod(i, cols)
        grid[r * h:(r + 1) * h, c * w:(c + 1) * w] = im
    return cv2.resize(grid, (grid.shape[1] * scale, grid.shape[0] * scale), interpolation=cv2.INTER_NEAREST)


def main(argv=None):
    import cv2
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag")
    ap.add_argument("--out", required=True)
    ap.add_argument("--every-s", type=float, default=2.0, help="one frame per this many seconds of plans")
    ap.add_argument("--cols", type=int, default=4, help="montage columns")
    ap.add_argument("--profile", default=None, help="robot profile YAML (its camera block; default: the sim)")
    ap.add_argument("--ground-z-m", type=float, default=P.SIM_GROUND_Z_M, help="ground below base_link [m]")
    args = ap.parse_args(argv)
    camera = plan_bag.profile_camera(args.profile) if args.profile else None
    got = frames(args.bag, args.every_s, camera, args.ground_z_m)
    if not got:
        print("plan_frames: no plan in %s matched a camera image" % args.bag, file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    for t, im in got:
        cv2.imwrite(os.path.join(args.out, "frame_%010.2f.png" % t), im[:, :, ::-1])
    cv2.imwrite(os.path.join(args.out, "montage.png"), montage([im for _, im in got], args.cols)[:, :, ::-1])
    print("plan_frames: %d frames and montage.png in %s" % (len(got), args.out))
    return 0
