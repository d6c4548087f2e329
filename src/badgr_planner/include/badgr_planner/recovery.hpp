/**
 * @brief The LIDAR baseline's recovery (paper, off-road results): when no sampled path is free, rotate in
 * place to look for one; after a full rotation without a free path the robot is trapped and stops.
 * Before every rotation step the footprint swept by the rotation is checked against the scan, so the
 * chassis corner never swings into what the robot stopped next to: blocked one way, it turns the other
 * way; blocked both ways, it backs up straight (its rear checked the same way) a little at a time, up to
 * max_backup_m, and tries the rotation again; blocked then too, it is trapped. The paper's LIDAR policy
 * only rotates: the back-up is for the case it does not describe, a robot that stopped (coasting into its
 * planning margin) too close to turn its corner, and max_backup_m 0 turns it off.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_

#include "badgr_planner/lidar_model.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace badgr_planner {

enum class RecoveryState { kNone, kRotating, kTrapped };

/// The LIDAR policy's recovery as configured (the ROS parameters lidar_rotate_in_place and recovery_*).
struct RecoverySettings {
  bool rotate_in_place = true;  ///< no sampled path free: rotate in place (the paper's LIDAR policy)
  double sweep_s = 0.5;         ///< the swept-footprint check covers max(period, this) of rotation [s]
  double margin_m = 0.1;        ///< clearance the turning footprint must keep from scan points [m]
  double backup_m = 0.3;        ///< both turns blocked: back up at most this far (0 = never) [m]
  double backup_mps = 0.2;      ///< reversing speed of that back-up [m/s]
  /// Throws std::invalid_argument naming every value out of range (by its parameter name).
  void validate() const;
};

/**
 * @brief The robot's rectangle (LidarModelSettings: length, width, offset ahead of base_link) turned in
 * place about base_link, against scan points in base_link.
 */
class RotationSweep {
 public:
  /// footprint: the LIDAR model's (its own margin is not used); margin_m: the clearance a rotation must
  /// keep from the bare footprint (>= 0) [m]; max_step_rad: the largest yaw step between the checked poses
  /// (<= 10 deg).
  explicit RotationSweep(const LidarModelSettings& footprint, double margin_m = 0.1,
                         double max_step_rad = 0.17453292519943295);

  /// Signed distance [m] of q from the bare (un-inflated) footprint at yaw: > 0 outside, < 0 inside (minus
  /// the depth), 0 on the edge.
  double signedDistance(const Eigen::Vector2f& q, double yaw) const;

  /**
   * @brief True if turning by rotation_rad (signed, counter-clockwise > 0) from the current yaw 0 brings
   * the footprint closer than the margin to a scan point, checked at yaw steps <= max_step_rad up to and
   * including rotation_rad. A point already within the margin blocks only if the rotation brings the
   * footprint closer to it (by more than 1 mm): a robot stopped near a wall may still turn away from it.
   * why (optional): the first blocking point and its clearance.
   */
  bool blocked(double rotation_rad, const std::vector<Eigen::Vector2f>& points,
               std::string* why = nullptr) const;

  /**
   * @brief As blocked() for driving straight back by distance_m (>= 0) from the current pose, checked at
   * steps <= 2 cm up to and including distance_m.
   */
  bool blockedReversing(double distance_m, const std::vector<Eigen::Vector2f>& points,
                        std::string* why = nullptr) const;

 private:
  /// True if, at any pose(k, &x, &yaw) for k = 1..steps, the footprint comes within the margin of a scan
  /// point within reach of base_link and closer to it than now (the rule of blocked()); why names the first
  /// such point and the motion (a turn, or backing up when x != 0).
  template <typename Pose>
  bool blockedAlong(int steps, Pose pose, double reach, const std::vector<Eigen::Vector2f>& points,
                    std::string* why) const;

  LidarModelSettings fp_;
  double margin_m_;
  double max_step_rad_;
};

class RotateInPlaceRecovery {
 public:
  /**
   * @param angular_radps rotation speed (> 0) [rad/s]
   * @param max_rotation_rad rotation after which, still without a free path, the robot is trapped [rad]
   * @param footprint the robot's footprint and margin for the swept check (the LIDAR model's)
   * @param sweep_time_s each step checks the rotation of max(control period, sweep_time_s) ahead: the next
   *        period plus the time the chassis takes to stop turning [s]
   * @param sweep_margin_m clearance the turning footprint must keep from scan points [m]; smaller than the
   *        planning margin (0.2), which the robot is often already inside when every sample collides
   * @param backup_speed_mps reversing speed (> 0) when the rotation is blocked both ways [m/s]
   * @param max_backup_m the most the robot backs up in one recovery (>= 0; 0: never, the paper's policy)
   *        [m]; each step checks max(control period, sweep_time_s) of reversing ahead
   */
  explicit RotateInPlaceRecovery(double angular_radps = 1.0, double max_rotation_rad = 6.283185307179586,
                                 const LidarModelSettings& footprint = LidarModelSettings(),
                                 double sweep_time_s = 0.5, double sweep_margin_m = 0.1,
                                 double backup_speed_mps = 0.2, double max_backup_m = 0.3);

  /**
   * @brief One control period.
   * @param path_free the best sample predicts no collision over the horizon
   * @param goal_bearing_rad goal bearing in the robot frame (counter-clockwise); picks the turn direction
   * @param period_s control period [s]
   * @param scan_points the latest scan in base_link [m]: the swept footprint is checked against them
   * @return true when the recovery overrides the plan; the command is then action()
   */
  bool update(bool path_free, double goal_bearing_rad, double period_s,
              const std::vector<Eigen::Vector2f>& scan_points);
  /// As above with no scan points (nothing blocks the rotation).
  bool update(bool path_free, double goal_bearing_rad, double period_s);
  /// (linear m/s, angular rad/s): (0, +-angular_radps) while rotating, (-backup_speed_mps, 0) while backing
  /// up, (0, 0) when trapped.
  Eigen::Vector2f action() const { return action_; }
  RecoveryState state() const { return state_; }
  /// Why the robot is trapped (empty otherwise), or why the rotation changed direction.
  const std::string& reason() const { return reason_; }
  /// Rotation commanded since the recovery started [rad].
  double rotated_rad() const { return rotated_rad_; }
  /// Times the rotation reversed because the swept footprint was blocked (0 or 1 per try; a back-up
  /// starts a new try).
  int reversals() const { return reversals_; }
  /// Distance backed up since the recovery started [m].
  double backed_up_m() const { return backed_up_m_; }
  /// True while the last update() backed up.
  bool backing_up() const { return backing_up_; }
  void reset();

 private:
  void trap(const std::string& why);
  /// Rotating is blocked both ways (why): back up one period if allowed and free, else trapped.
  void backUpOrTrap(const std::string& why, double period_s, const std::vector<Eigen::Vector2f>& points);

  double angular_radps_;
  double max_rotation_rad_;
  double sweep_time_s_;
  double backup_speed_mps_;
  double max_backup_m_;
  RotationSweep sweep_;
  RecoveryState state_ = RecoveryState::kNone;
  double direction_ = 1.0;
  double rotated_rad_ = 0.0;
  int reversals_ = 0;
  double backed_up_m_ = 0.0;
  bool backing_up_ = false;
  std::string reason_;
  Eigen::Vector2f action_ = Eigen::Vector2f::Zero();
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RECOVERY_HPP_
