/**
 * @brief The LIDAR baseline's recovery (paper, off-road results): when no sampled path is free, rotate in
 * place to look for one; after a full rotation without a free path the robot is trapped and stops.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_

#include <Eigen/Core>

namespace badgr_planner {

enum class RecoveryState { kNone, kRotating, kTrapped };

class RotateInPlaceRecovery {
 public:
  /**
   * @param angular_radps rotation speed (> 0) [rad/s]
   * @param max_rotation_rad rotation after which, still without a free path, the robot is trapped [rad]
   */
  explicit RotateInPlaceRecovery(double angular_radps = 1.0, double max_rotation_rad = 6.283185307179586);

  /**
   * @brief One control period.
   * @param path_free the best sample predicts no collision over the horizon
   * @param goal_bearing_rad goal bearing in the robot frame (counter-clockwise); picks the turn direction
   * @param period_s control period [s]
   * @return true when the recovery overrides the plan; the command is then action()
   */
  bool update(bool path_free, double goal_bearing_rad, double period_s);
  /// (linear m/s, angular rad/s): (0, +-angular_radps) while rotating, (0, 0) when trapped.
  Eigen::Vector2f action() const { return action_; }
  RecoveryState state() const { return state_; }
  /// Rotation commanded since the recovery started [rad].
  double rotated_rad() const { return rotated_rad_; }
  void reset();

 private:
  double angular_radps_;
  double max_rotation_rad_;
  RecoveryState state_ = RecoveryState::kNone;
  double direction_ = 1.0;
  double rotated_rad_ = 0.0;
  Eigen::Vector2f action_ = Eigen::Vector2f::Zero();
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_
