/**
 * @file detector_shell.hpp
 * @brief What the three detector shells share around their cores: the live-threshold server (all three)
 *        and the handling of a core's stamp verdict on an IMU sample (the two IMU detectors).
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_

#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "badgr_drivers/core/publish_grid.hpp"
#include "badgr_drivers/core/stamp_guard.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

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
 * @brief An IMU detector shell's reaction to its core's verdict on one sample: dropped samples (out of
 *        order, NaN/inf) are warned about once per cause; a jump back is warned about (jump_effect: what the
 *        core reset) and restarts the publish grid.
 * @return true if the sample entered the core (ACCEPT, JUMP_BACK).
 */
inline bool admitImuSample(StampVerdict v, const char* jump_effect, WarnOnce* warn, PublishGrid* grid) {
  switch (v) {
    case StampVerdict::ACCEPT:
      return true;
    case StampVerdict::OUT_OF_ORDER:
      warn->warn("imu_order", "IMU stamps not monotonic: the older sample is dropped");
      return false;
    case StampVerdict::JUMP_BACK:
      warn->warn("imu_jump", std::string("IMU stamps jumped back (clock reset?): ") + jump_effect);
      grid->reset();
      return true;
    case StampVerdict::NOT_FINITE:
      warn->warn("imu_nan", "IMU sample with NaN/inf values or stamp: dropped");
      return false;
  }
  return false;
}

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_DETECTOR_SHELL_HPP_
