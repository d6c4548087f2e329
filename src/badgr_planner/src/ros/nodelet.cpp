#include "badgr_planner/planner_ros.hpp"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace badgr_planner {

class PlannerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      planner_ = std::make_unique<PlannerRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      // Refuse to start: no timer, no cmd_vel. The manager reports the failed load.
      NODELET_FATAL("planner refuses to start: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<PlannerRos> planner_;
};

}  // namespace badgr_planner

PLUGINLIB_EXPORT_CLASS(badgr_planner::PlannerNodelet, nodelet::Nodelet)
