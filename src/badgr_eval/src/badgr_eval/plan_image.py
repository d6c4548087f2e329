"""plan_image: the planner's planned path drawn into the onboard camera image, for RViz (paper Fig. 10).

Subscribes camera/image_raw (sensor_msgs/Image rgb8 | bgr8), camera/camera_info (sensor_msgs/CameraInfo),
planner/plan (badgr_msgs/Plan); publishes planner/plan_image (sensor_msgs/Image rgb8, the header of the
camera image planned on). Works only while planner/plan_image has subscribers (images are still buffered).
Private parameters: ~camera (mapping x_m, y_m, z_m, pitch_rad, optional yaw_rad: the camera's pose in
base_link; default: the robot profile's `camera` block in ~profile, else the simulated Jackal's),
~profile (a robot profile YAML, optional), ~ground_z_m (the ground below base_link [m], default -0.098),
~buffer (images kept to match a plan's stamp, default 30).

The node's ROS shell (rospy at import): nodes/plan_image runs main(); the drawing is path_overlay's.
"""
import collections

import numpy as np
import rospy
from badgr_msgs.msg import Plan
from sensor_msgs.msg import CameraInfo, Image

from badgr_eval import path_overlay as P
from badgr_eval import plan_bag


class PlanImage:
    def __init__(self):
        camera = rospy.get_param("~camera", None)
        profile = rospy.get_param("~profile", "")
        if camera is None and profile:
            camera = plan_bag.profile_camera(profile)
        self.camera = dict(camera or P.SIM_CAMERA)
        missing = [k for k in ("x_m", "y_m", "z_m", "pitch_rad") if k not in self.camera]
        if missing:
            rospy.logfatal("plan_image: ~camera lacks %s" % ", ".join(missing))
            raise SystemExit(2)
        self.ground_z_m = float(rospy.get_param("~ground_z_m", P.SIM_GROUND_Z_M))
        self.images = collections.deque(maxlen=int(rospy.get_param("~buffer", 30)))
        self.info = None
        self.pub = rospy.Publisher("planner/plan_image", Image, queue_size=1)
        rospy.Subscriber("camera/image_raw", Image, self.images.append, queue_size=5)
        rospy.Subscriber("camera/camera_info", CameraInfo, self.on_info, queue_size=1)
        rospy.Subscriber("planner/plan", Plan, self.on_plan, queue_size=1)

    def on_info(self, msg):
        self.info = msg

    def image_for(self, stamp):
        """The buffered image with the plan's stamp, else the newest one at or before it."""
        best = None
        for im in self.images:
            if im.header.stamp == stamp:
                return im
            if im.header.stamp <= stamp and (best is None or im.header.stamp > best.header.stamp):
                best = im
        return best or (self.images[-1] if self.images else None)

    def on_plan(self, plan):
        if self.pub.get_num_connections() == 0 or self.info is None or not plan.position_x_m:
            return
        im = self.image_for(plan.header.stamp)
        if im is None:
            return
        try:
            rgb = plan_bag.rgb(im)
        except ValueError as e:
            rospy.logwarn_throttle(10, "plan_image: image not drawn: %s" % e)
            return
        out = P.draw_plan_msg(rgb, plan, self.info, self.camera, self.ground_z_m)
        msg = Image(header=im.header, height=im.height, width=im.width, encoding="rgb8", is_bigendian=0,
                    step=3 * im.width, data=np.ascontiguousarray(out).tobytes())
        self.pub.publish(msg)


def main():
    rospy.init_node("plan_image")
    PlanImage()
    rospy.spin()
