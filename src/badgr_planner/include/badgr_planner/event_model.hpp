/**
 * @brief The one interface every planner model implements: predict events for N action sequences.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_EVENT_MODEL_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_EVENT_MODEL_HPP_

#include "badgr_planner/types.hpp"

#include <string>

namespace badgr_planner {

class EventModel {
 public:
  virtual ~EventModel() = default;
  /// Short name ("badgr", "lidar") for logs and the Plan message.
  virtual std::string name() const = 0;
  /// True if predict() reads Observation::image.
  virtual bool needsImage() const = 0;
  /// True if predict() reads Observation::scan_points.
  virtual bool needsScan() const = 0;
  /**
   * @brief Fills out (resized to N x H) for actions (N x 2H, physical units).
   * Throws std::runtime_error on a model failure (the caller stops the robot).
   */
  virtual void predict(const Observation& obs, const ActionBatch& actions, Predictions& out) = 0;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_EVENT_MODEL_HPP_
