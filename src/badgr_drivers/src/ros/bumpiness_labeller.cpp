#include "badgr_drivers/bumpiness_labeller.hpp"

#include <badgr_msgs/Bumpiness.h>

#include <boost/make_shared.hpp>
#include <cmath>
#include <cstdio>

namespace badgr_drivers {

BumpinessConfig BumpinessLabeller::readConfig(const ros::NodeHandle& pnh) {
  return readParams<BumpinessConfig>(pnh);
}

BumpinessLabeller::BumpinessLabeller(ros::NodeHandle nh, ros::NodeHandle pnh)
    : core_(readConfig(pnh)),
      warn_(pnh.getNamespace()),
      imu_(std::make_unique<ImuFeed>(pnh, &warn_, "window cleared")) {
  ROS_INFO("[%s] bumpiness at %.1f Hz: mean |(wx, wy)| over %.3f s > %.3f rad/s (>= %d samples)",
           pnh.getNamespace().c_str(), imu_->rateHz(), core_.config().window_s,
           core_.config().threshold_radps, core_.config().min_samples);
  ROS_INFO("[%s] input %s; %s", pnh.getNamespace().c_str(), nh.resolveName(imu_->topic()).c_str(),
           imu_->describe().c_str());
  live_.serve(pnh, &mutex_, &core_, [](BumpinessLiveConfig& live, BumpinessConfig& c, auto copy) {
    copy(live.threshold_radps, c.threshold_radps);
    copy(live.window_s, c.window_s);
  });
  pub_ = nh.advertise<badgr_msgs::Bumpiness>("events/bumpiness", 100);
  // Roll and pitch rates of base_link: the mounting is applied first, after the gravity check.
  imu_->subscribe(nh, &mutex_, [this](const ImuSample& s) { addSample(s); });
}

void BumpinessLabeller::addSample(const ImuSample& s) {
  if (imu_->admit(core_.addSample(s.t_s, s.gyro_radps.x(), s.gyro_radps.y())) && imu_->due(s.t_s)) publish();
}

void BumpinessLabeller::publish() {
  const BumpinessResult r = core_.result();
  if (r.samples == 0) return;  // no IMU yet
  if (r.rate_limited) {
    char buf[240];
    std::snprintf(buf, sizeof(buf),
                  "IMU at %.1f Hz: a %.3f s window holds at most %zu samples, below min_samples %d; windows "
                  "are sized by time, so %zu samples label a window",
                  r.rate_hz, core_.config().window_s, r.required_samples, core_.config().min_samples,
                  r.required_samples);
    warn_.warn("imu_rate", buf);
  }
  badgr_msgs::BumpinessPtr msg = boost::make_shared<badgr_msgs::Bumpiness>();
  msg->header.stamp.fromSec(r.newest_stamp_s);  // when the IMU stops, these messages stop (staleness)
  msg->header.frame_id = imu_->frameId();
  msg->angular_speed_radps = static_cast<float>(r.angular_speed_radps);
  msg->threshold_radps = static_cast<float>(core_.config().threshold_radps);
  msg->bumpy = r.bumpy;
  msg->window_s = static_cast<float>(core_.config().window_s);
  msg->samples = static_cast<uint32_t>(r.samples);
  pub_.publish(msg);
}

}  // namespace badgr_drivers
