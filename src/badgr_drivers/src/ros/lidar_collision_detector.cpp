#include "badgr_drivers/lidar_collision_detector.hpp"

#include <badgr_msgs/Collision.h>

#include <boost/make_shared.hpp>
#include <limits>

namespace badgr_drivers {

LidarCollisionConfig LidarCollisionDetector::readConfig(const ros::NodeHandle& pnh) {
  // laser_x_m, laser_y_m (the robot profile's) win over the old names: LidarCollisionConfig::forEachParam.
  return readParams<LidarCollisionConfig>(pnh);
}

LidarCollisionDetector::LidarCollisionDetector(ros::NodeHandle nh, ros::NodeHandle pnh)
    : core_(readConfig(pnh)), warn_(pnh.getNamespace()), ns_(pnh.getNamespace()) {
  const LidarCollisionConfig& c = core_.config();
  ROS_INFO(
      "[%s] LIDAR collision: footprint %.3f x %.3f m, laser at (%.3f, %.3f) yaw %.3f, trip %.3f m, "
      "cluster >= %d beams (gaps <= %d)",
      pnh.getNamespace().c_str(), c.footprint_length_m, c.footprint_width_m, c.laser_offset_x_m,
      c.laser_offset_y_m, c.laser_yaw_rad, c.trip_distance_m, c.min_cluster_beams, c.max_gap_beams);
  live_.serve(pnh, &mutex_, &core_, [](LidarCollisionLiveConfig& live, LidarCollisionConfig& k, auto copy) {
    copy(live.trip_distance_m, k.trip_distance_m);
    copy(live.min_cluster_beams, k.min_cluster_beams);
    copy(live.max_gap_beams, k.max_gap_beams);
  });
  pub_ = nh.advertise<badgr_msgs::Collision>("events/collision", 100);
  const std::string scan_topic = topicParam(pnh, "topics/scan", "scan");
  ROS_INFO("[%s] input %s", ns_.c_str(), nh.resolveName(scan_topic).c_str());
  sub_ = nh.subscribe(scan_topic, 50, &LidarCollisionDetector::scanCallback, this,
                      ros::TransportHints().tcpNoDelay());
}

void LidarCollisionDetector::scanCallback(const sensor_msgs::LaserScan::ConstPtr& scan) {
  std::lock_guard<std::mutex> lock(mutex_);
  const LidarScanView view(scan->angle_min, scan->angle_increment, scan->range_min, scan->range_max,
                           scan->ranges.data(), scan->ranges.size());
  const LidarCollisionResult r = core_.process(view);

  if (r.issues & LIDAR_ISSUE_EMPTY)
    warn_.warn("empty", "scan with no ranges: not used, no Collision published for it");
  if (r.issues & LIDAR_ISSUE_BAD_GEOMETRY)
    warn_.warn("geometry", "scan with zero/NaN angle_increment or bad range limits: not used");
  if (r.issues & LIDAR_ISSUE_NO_VALID_BEAM)
    warn_.warn("no_valid", "scan without a single valid beam (all NaN/-inf/zero/below range_min): not used");
  if (r.issues & LIDAR_ISSUE_NAN) warn_.warn("nan", "NaN ranges in a scan: those beams are ignored");
  if (r.issues & LIDAR_ISSUE_NEG_INF) warn_.warn("neg_inf", "-inf ranges in a scan: those beams are ignored");
  if (r.issues & LIDAR_ISSUE_ZERO)
    warn_.warn("zero", "zero/negative ranges in a scan: those beams are ignored");
  if (r.issues & LIDAR_ISSUE_BELOW_MIN)
    warn_.warn("below_min", "ranges below range_min in a scan: those beams are ignored");
  // An unusable scan publishes nothing: consumers see the events stream go stale and stop (safe stop).
  if (!r.usable) return;

  badgr_msgs::CollisionPtr msg = boost::make_shared<badgr_msgs::Collision>();
  msg->header = scan->header;
  msg->collision = r.collision;
  msg->source = badgr_msgs::Collision::SOURCE_LIDAR;
  msg->kind = r.collision ? badgr_msgs::Collision::KIND_CLOSE : badgr_msgs::Collision::KIND_NONE;
  msg->nearest_range_m = r.nearest_range_m;
  msg->nearest_bearing_rad = r.nearest_bearing_rad;
  msg->footprint_clearance_m = r.footprint_clearance_m;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  msg->linear_accel_mps2 = nan;
  msg->angular_speed_radps = nan;
  msg->body_speed_mps = nan;
  msg->commanded_speed_mps = nan;
  msg->tilt_rad = nan;
  pub_.publish(msg);  // never touched after this: zero-copy to nodelets in the same manager
}

}  // namespace badgr_drivers
