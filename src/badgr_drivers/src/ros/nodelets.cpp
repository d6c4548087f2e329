// The three nodelets: each only constructs its ROS class (all work is there and in the core).
#include <nodelet/nodelet.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <stdexcept>

#include "badgr_drivers/bumpiness_labeller.hpp"
#include "badgr_drivers/imu_collision_detector.hpp"
#include "badgr_drivers/lidar_collision_detector.hpp"

namespace badgr_drivers {

/** @brief Nodelet wrapper: T(nh, private nh); bad parameters make the load fail with the reason. */
template <typename T>
class DetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<T>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("refusing to start: %s", e.what());
      // nodelet's loader reports a std::runtime_error as a failed load (and the manager keeps running).
      throw std::runtime_error(e.what());
    }
  }
  std::unique_ptr<T> impl_;
};

class LidarCollisionDetectorNodelet : public DetectorNodelet<LidarCollisionDetector> {};
class ImuCollisionDetectorNodelet : public DetectorNodelet<ImuCollisionDetector> {};
class BumpinessLabellerNodelet : public DetectorNodelet<BumpinessLabeller> {};

}  // namespace badgr_drivers

PLUGINLIB_EXPORT_CLASS(badgr_drivers::LidarCollisionDetectorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(badgr_drivers::ImuCollisionDetectorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(badgr_drivers::BumpinessLabellerNodelet, nodelet::Nodelet)
