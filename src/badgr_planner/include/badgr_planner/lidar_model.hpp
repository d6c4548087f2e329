/**
 * @brief The paper's LIDAR baseline as an EventModel: roll out unicycle kinematics with dt, a step
 * collides when the (inflated) robot footprint contains a point of the latest scan; no bumpiness.
 * A robot already closer than the margin to something (it stopped or was pushed there) would see every
 * sample collide and could never leave: then a step collides only if it brings the bare footprint closer
 * to a scan point than the robot's current clearance (driving along or away from a wall is free, turning
 * into it is not).
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LIDAR_MODEL_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LIDAR_MODEL_HPP_

#include "badgr_planner/event_model.hpp"

namespace badgr_planner {

struct LidarModelSettings;

/// Signed distance [m] of point q (base_link frame) from the bare (un-inflated) footprint of a robot at
/// pose (x, y, yaw): > 0 outside, < 0 inside (minus the depth to the nearest edge), 0 on the edge.
double footprintSignedDistance(const LidarModelSettings& fp, const Eigen::Vector2f& q, double x, double y,
                               double yaw);

struct LidarModelSettings {
  double dt_s = 0.25;                ///< step length [s]
  double footprint_length_m = 0.51;  ///< robot length along x (Jackal 0.508 m) [m]
  double footprint_width_m = 0.43;   ///< robot width along y (Jackal 0.430 m) [m]
  double footprint_margin_m = 0.2;   ///< inflation on every side [m] (= the LIDAR detector's trip distance)
  double base_offset_x_m = 0.0;      ///< footprint centre ahead of base_link [m]
  /// Inside the margin, a step collides if it comes this much closer than the current clearance [m]
  /// (scan noise tolerance).
  double closer_tolerance_m = 0.01;
  void validate() const;
};

/**
 * @brief Unicycle rollout: theta_{h+1} = theta_h + w_h dt; (x, y) advance by v_h dt along the midpoint
 * heading theta_h + w_h dt / 2. Collision probability is 1 from the first colliding step on (sticky:
 * the robot stays collided), else 0. Bumpiness is always 0 (LIDAR cannot see it).
 */
class LidarModel : public EventModel {
 public:
  explicit LidarModel(const LidarModelSettings& settings);
  std::string name() const override { return "lidar"; }
  bool needsImage() const override { return false; }
  bool needsScan() const override { return true; }
  void predict(const Observation& obs, const ActionBatch& actions, Predictions& out) override;

  /// The shared kinematics: positions N x 2H and yaws N x H after each step.
  static void rollout(const ActionBatch& actions, double dt_s, RowMatrixXf& position, RowMatrixXf& yaw);
  /// True if any point lies inside the inflated footprint at pose (x, y, yaw).
  bool footprintHits(float x, float y, float yaw, const std::vector<Eigen::Vector2f>& points) const;
  /// The robot's clearance at the last predict(): the least signed distance of a scan point from the bare
  /// footprint at the current pose (+inf without points) [m].
  double clearance() const { return clearance_; }

 private:
  bool closerThan(float x, float y, float yaw, double limit_m) const;

  LidarModelSettings settings_;
  RowMatrixXf yaw_;
  std::vector<Eigen::Vector2f> near_;
  double clearance_ = 0.0;
};

/**
 * @brief The naive baseline: drive straight at the goal; angular = clip(gain * bearing), linear fixed.
 */
struct NaivePolicy {
  double gain_per_s = 1.0;         ///< angular command per radian of goal bearing [1/s]
  double linear_mps = 0.8;         ///< linear command [m/s]
  double angular_max_radps = 1.0;  ///< clip of the angular command [rad/s]
  /// (linear, angular) for a goal at (x, y) in the robot frame.
  Eigen::Vector2f action(const Eigen::Vector2f& goal) const;
  /// Throws std::invalid_argument unless the gain is > 0 and the clip >= 0 (all finite).
  void validate() const;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LIDAR_MODEL_HPP_
