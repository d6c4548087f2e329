#include "badgr_drivers/imu_collision_detector.hpp"

#include <badgr_msgs/Collision.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

namespace badgr_drivers {

ImuCollisionConfig ImuCollisionDetector::readConfig(const ros::NodeHandle& pnh) {
  return readParams<ImuCollisionConfig>(pnh);
}

ImuCollisionDetector::ImuCollisionDetector(ros::NodeHandle nh, ros::NodeHandle pnh)
    : core_(readConfig(pnh)),
      warn_(pnh.getNamespace()),
      imu_(std::make_unique<ImuFeed>(pnh, &warn_, "detector state reset")) {
  // Inputs: the robot profile's topics (loaded into this namespace), remappable as usual.
  const std::string odom_topic = topicParam(pnh, "topics/odometry", "odometry/filtered");
  const std::string cmd_topic = topicParam(pnh, "topics/cmd_executed", "cmd_vel");
  const ImuCollisionConfig& c = core_.config();
  char quiet[160] = "quiet rule off";
  if (c.quiet_gyro_radps > 0.0) {
    char accel[48] = "";
    char drop[64] = "";
    if (c.quiet_accel_mps2 > 0.0)
      std::snprintf(accel, sizeof(accel), " & |a| < %.2f m/s^2", c.quiet_accel_mps2);
    if (c.moving_gyro_radps > 0.0)
      std::snprintf(drop, sizeof(drop), " after |w| > %.3f", c.moving_gyro_radps);
    std::snprintf(quiet, sizeof(quiet), "quiet |w| < %.3f rad/s%s over %.2f s%s", c.quiet_gyro_radps, accel,
                  c.quiet_window_s, drop);
  }
  ROS_INFO(
      "[%s] IMU collision at %.1f Hz: impact: speed drop > %.2f m/s in %.2f s, %s, stall < %.2f x cmd "
      "for %.2f s, flip > %.3f rad",
      pnh.getNamespace().c_str(), imu_->rateHz(), c.impact_speed_drop_mps, c.impact_window_s, quiet,
      c.stall_speed_ratio, c.stall_time_s, c.flip_tilt_rad);
  ROS_INFO("[%s] inputs %s, %s, %s; %s", pnh.getNamespace().c_str(), nh.resolveName(imu_->topic()).c_str(),
           nh.resolveName(odom_topic).c_str(), nh.resolveName(cmd_topic).c_str(), imu_->describe().c_str());
  live_.serve(pnh, &mutex_, &core_, [](ImuCollisionLiveConfig& live, ImuCollisionConfig& k, auto copy) {
    copy(live.impact_speed_drop_mps, k.impact_speed_drop_mps);
    copy(live.impact_window_s, k.impact_window_s);
    copy(live.impact_hold_s, k.impact_hold_s);
    copy(live.min_cmd_speed_mps, k.min_cmd_speed_mps);
    copy(live.stall_speed_ratio, k.stall_speed_ratio);
    copy(live.stall_time_s, k.stall_time_s);
    copy(live.quiet_window_s, k.quiet_window_s);
    copy(live.quiet_gyro_radps, k.quiet_gyro_radps);
    copy(live.quiet_accel_mps2, k.quiet_accel_mps2);
    copy(live.moving_gyro_radps, k.moving_gyro_radps);
    copy(live.flip_tilt_rad, k.flip_tilt_rad);
  });
  pub_ = nh.advertise<badgr_msgs::Collision>("events/collision", 100);
  // Deep queues: under load (or a fast bag replay) a short stall must not drop the IMU samples of an impact.
  imu_->subscribe(nh, &mutex_, [this](const ImuSample& s) { addSample(s); });
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  odom_sub_ = nh.subscribe(odom_topic, 100, &ImuCollisionDetector::odomCallback, this, hints);
  cmd_sub_ = nh.subscribe(cmd_topic, 100, &ImuCollisionDetector::cmdCallback, this, hints);
}

void ImuCollisionDetector::addSample(const ImuSample& s) {
  const StampVerdict v = core_.addImu(s.t_s, s.accel_mps2, s.gyro_radps);
  if (!imu_->admit(v)) return;
  if (v == StampVerdict::JUMP_BACK) severest_.reset();
  const ImuCollisionResult& r = core_.result();
  if (r.rate_hz > 0.0 && r.impact_window_s > core_.config().impact_window_s + 1e-9) {
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "IMU at %.1f Hz: impact_window_s %.3f s holds fewer than two samples; the impact window is "
                  "sized by time to two sample periods, %.3f s",
                  r.rate_hz, core_.config().impact_window_s, r.impact_window_s);
    warn_.warn("imu_rate", buf);
  }
  severest_.offer(r);
  if (imu_->due(r.stamp_s)) publish(severest_.take(r));
}

void ImuCollisionDetector::odomCallback(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!core_.addOdometry(msg->header.stamp.toSec(), msg->twist.twist.linear.x))
    warn_.warn("odom_nan", "odometry with NaN/inf forward speed: dropped");
}

void ImuCollisionDetector::cmdCallback(const geometry_msgs::Twist::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Twist has no stamp: the receive time dates the command, on the IMU's time line. ROS time alone is not
  // enough: on a loaded machine /clock (sim time) can trail the IMU stamps by more than the command
  // timeout, which made fresh commands look stale in bag replays; a command is at least as new as the
  // newest IMU sample seen when it arrives.
  const double newest_imu = core_.result().valid ? core_.result().stamp_s : 0.0;
  if (!core_.addCommand(std::max(ros::Time::now().toSec(), newest_imu), msg->linear.x))
    warn_.warn("cmd_nan", "cmd_vel with NaN/inf linear.x: dropped");
}

void ImuCollisionDetector::publish(const ImuCollisionResult& r) {
  badgr_msgs::CollisionPtr msg = boost::make_shared<badgr_msgs::Collision>();
  // Stamped with the newest IMU sample; when the IMU stops, these messages stop (consumers see staleness).
  msg->header.stamp.fromSec(r.stamp_s);
  msg->header.frame_id = imu_->frameId();
  msg->collision = r.collision;
  msg->source = badgr_msgs::Collision::SOURCE_IMU;
  msg->kind = static_cast<uint8_t>(r.kind);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  msg->nearest_range_m = nan;
  msg->nearest_bearing_rad = nan;
  msg->footprint_clearance_m = nan;
  msg->linear_accel_mps2 = static_cast<float>(r.linear_accel_mps2);
  msg->angular_speed_radps = static_cast<float>(r.angular_speed_radps);
  msg->body_speed_mps = static_cast<float>(r.body_speed_mps);
  msg->commanded_speed_mps = static_cast<float>(r.commanded_speed_mps);
  msg->tilt_rad = static_cast<float>(r.tilt_rad);
  pub_.publish(msg);
}

}  // namespace badgr_drivers
