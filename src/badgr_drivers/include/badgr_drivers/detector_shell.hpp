/**
 * @file detector_shell.hpp
 * @brief What the three detector shells share around their cores: the live-threshold server (all three)
 *        and the IMU input with its stamp-verdict handling (the two IMU detectors).
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "badgr_drivers/core/publish_grid.hpp"
#include "badgr_drivers/core/stamp_guard.hpp"
#include "badgr_drivers/imu_input.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

/** @brief Reads ~publish_rate_hz (default 20 Hz); throws std::invalid_argument naming the node outside
 *         [0.1, 1000] Hz. */
inline double readPublishRate(const ros::NodeHandle& pnh) {
  double rate = 20.0;
  loadParam(pnh, "publish_rate_hz", &rate);
  const std::string err = PublishGrid::rateError(rate);
  if (!err.empty()) throw std::invalid_argument(pnh.getNamespace() + ": " + err);
  return rate;
}

/**
 * @brief A detector's live thresholds: a dynamic_reconfigure server of Live (the YAML parameters' names, so
 *        it starts from the values just read). Each change is copied into the core's config and applied
 *        under the shell's mutex; a config the core rejects is logged and the live values are set back to
 *        the config in force.
 */
template <typename Live>
class LiveConfig {
 public:
  /**
   * @brief Start serving pnh's live parameters for core (Core::config(), Core::setConfig() throwing
   *        std::invalid_argument). fields(Live&, Config&, copy) calls copy(live.x, config.x) once per
   *        live field; copy goes either way.
   */
  template <typename Core, typename Fields>
  void serve(const ros::NodeHandle& pnh, std::mutex* mutex, Core* core, Fields fields) {
    ns_ = pnh.getNamespace();
    server_ = std::make_unique<dynamic_reconfigure::Server<Live>>(server_mutex_, pnh);
    server_->setCallback([this, mutex, core, fields](Live& live, std::uint32_t) {
      std::lock_guard<std::mutex> lock(*mutex);
      auto wanted = core->config();
      fields(live, wanted, [](const auto& live_v, auto& config_v) { config_v = live_v; });
      try {
        core->setConfig(wanted);
      } catch (const std::invalid_argument& e) {
        ROS_ERROR("[%s] reconfigure rejected, keeping the previous thresholds: %s", ns_.c_str(), e.what());
        auto kept = core->config();
        fields(live, kept, [](auto& live_v, const auto& config_v) { live_v = config_v; });
      }
    });
  }

 private:
  std::string ns_;
  boost::recursive_mutex server_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<Live>> server_;
};

/**
 * @brief The IMU input of an IMU detector shell: the subscription to the robot profile's topics/imu, the
 *        conditioning (ImuInput), the reaction to the core's stamp verdict, the frame id of the newest
 *        admitted sample and the publish grid (publish_rate_hz of IMU time).
 */
class ImuFeed {
 public:
  /**
   * @param jump_effect what the core resets on a clock jump back (for the warning)
   * @throws std::invalid_argument on a bad publish_rate_hz, imu parameter or topic name (in that order)
   */
  ImuFeed(const ros::NodeHandle& pnh, WarnOnce* warn, std::string jump_effect)
      : grid_(readPublishRate(pnh)),
        input_(pnh, warn),
        warn_(warn),
        jump_effect_(std::move(jump_effect)),
        topic_(topicParam(pnh, "topics/imu", "imu/data")) {}

  /**
   * @brief Subscribe topics/imu on nh (deep queue: a short stall under load must not drop the samples of an
   *        impact); on_sample(sample) is called for each conditioned sample with *mutex held.
   */
  void subscribe(ros::NodeHandle nh, std::mutex* mutex, std::function<void(const ImuSample&)> on_sample) {
    mutex_ = mutex;
    on_sample_ = std::move(on_sample);
    sub_ = nh.subscribe(topic_, 500, &ImuFeed::callback, this, ros::TransportHints().tcpNoDelay());
  }

  /**
   * @brief The shell's reaction to its core's verdict on the sample just handed over: dropped samples (out
   *        of order, NaN/inf) are warned about once per cause; a jump back is warned about and restarts the
   *        publish grid.
   * @return true if the sample entered the core (ACCEPT, JUMP_BACK); frameId() is then its frame.
   */
  bool admit(StampVerdict v) {
    switch (v) {
      case StampVerdict::ACCEPT:
        break;
      case StampVerdict::OUT_OF_ORDER:
        warn_->warn("imu_order", "IMU stamps not monotonic: the older sample is dropped");
        return false;
      case StampVerdict::JUMP_BACK:
        warn_->warn("imu_jump", "IMU stamps jumped back (clock reset?): " + jump_effect_);
        grid_.reset();
        break;
      case StampVerdict::NOT_FINITE:
        warn_->warn("imu_nan", "IMU sample with NaN/inf values or stamp: dropped");
        return false;
    }
    frame_id_ = msg_frame_id_;
    return true;
  }

  /** @brief publish_rate_hz [Hz]. */
  double rateHz() const { return 1.0 / grid_.period(); }
  /** @brief True if a message is due at the admitted sample stamped t [s]. */
  bool due(double t_s) { return grid_.due(t_s); }
  /** @brief frame_id of the newest admitted sample's message. */
  const std::string& frameId() const { return frame_id_; }
  /** @brief The topic as given (resolve it with the node handle). */
  const std::string& topic() const { return topic_; }
  /** @brief The mounting, for the start-up log. */
  std::string describe() const { return input_.describe(); }

 private:
  void callback(const sensor_msgs::Imu::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(*mutex_);
    // Mounting and units first (base_link, m/s^2); nothing reaches the core before the gravity check passes.
    msg_frame_id_ = msg->header.frame_id;
    for (const ImuSample& s : input_.add(*msg)) on_sample_(s);
  }

  PublishGrid grid_;
  ImuInput input_;
  WarnOnce* warn_;
  std::string jump_effect_, topic_, frame_id_, msg_frame_id_;
  std::mutex* mutex_ = nullptr;
  std::function<void(const ImuSample&)> on_sample_;
  ros::Subscriber sub_;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_
