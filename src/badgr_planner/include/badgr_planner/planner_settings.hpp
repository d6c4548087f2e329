/**
 * @brief The planner's settings as one struct (ROS-free): each part validates itself, validate() checks
 * them all; the ROS shell (planner_ros.cpp) only fills them from the parameter server.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_SETTINGS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_SETTINGS_HPP_

#include "badgr_planner/critics.hpp"
#include "badgr_planner/lidar_model.hpp"
#include "badgr_planner/model_metadata.hpp"
#include "badgr_planner/optimizer.hpp"
#include "badgr_planner/precision.hpp"
#include "badgr_planner/recovery.hpp"

#include <string>

namespace badgr_planner {

/// H of the lidar and naive policies when ~horizon is 0 (2 s at dt 0.25 s, the released code's H); policy
/// badgr then plans over the model's H (model.json).
constexpr int kDefaultHorizon = 8;

/// Pose of the laser in base_link (planar).
struct LaserPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  /// Throws std::invalid_argument unless every value is finite.
  void validate() const;
};

/// Everything the planner is configured with; defaults as documented in the README.
struct PlannerSettings {
  std::string policy = "badgr";          ///< badgr | lidar | naive
  std::string model_path;                ///< model.pt (policy badgr)
  std::string goal;                      ///< "lat,lon" or empty (then planner/set_goal)
  double rate_hz = 4.0;                  ///< control rate [Hz]
  /// false: plan on a timer at rate_hz of ROS time; true: plan once per tick of a simulator in lockstep
  /// (sim/lockstep), on the inputs the tick names, and answer on cmd_vel_stamped (lockstep_gate.hpp)
  bool lockstep = false;
  double goal_radius_m = 2.0;            ///< reached within this distance [m]
  double max_goal_distance_m = 10000.0;  ///< farther goals are refused [m]
  double max_age_camera_s = 0.5;         ///< [s]
  double max_age_scan_s = 0.5;           ///< [s]
  double max_age_odom_s = 0.5;           ///< [s]
  double max_age_gps_s = 1.5;            ///< [s]
  double max_age_heading_s = 1.0;        ///< [s]
  int horizon = 0;        ///< as set: 0 = the model's H (policy badgr) or kDefaultHorizon [-]
  double dt_s = 0.25;     ///< model step [s]
  int model_horizon = 0;  ///< the model's H (model.json, set by takeModel; 0: no model) [-]
  int image_height = 0;   ///< the model's image height (model.json, set by takeModel) [px]
  int image_width = 0;    ///< the model's image width [px]
  OptimizerSettings optimizer;  ///< its horizon and dt_s are set by resolve()
  RewardSettings reward;
  int seed = -1;        ///< -1: random seed
  int num_threads = 2;  ///< threads of the model forward (model.pt's operator; TorchModelSettings)
  bool profiling_executor = false;
  Precision precision = Precision::kAuto;  ///< the learned model's forward (precision.hpp)
  LidarModelSettings lidar;                ///< its dt_s is set by resolve()
  RecoverySettings recovery;
  LaserPose laser;
  NaivePolicy naive;           ///< its linear and angular limit are set by resolve()
  int marker_candidates = 64;  ///< candidates drawn in planner/candidates (0 = none)

  /// Takes what the planner reads from the model (policy badgr): its image size, and its H when ~horizon
  /// is 0. Whether the rest (dt, action limits, a set horizon) agrees is TorchModel's check (checkMetadata).
  void takeModel(const ModelMetadata& meta);
  /// Sets the values that follow from others: the optimizer's H (~horizon, else the model's, else
  /// kDefaultHorizon) and dt, the LIDAR model's dt, the naive policy's speed and angular clip.
  void resolve();
  /// Throws std::invalid_argument naming the first bad setting: its own, then each part's validate().
  void validate() const;
  /// max(|angular low|, |angular high|) of the optimizer's limits [rad/s].
  double angularMaxRadps() const;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_SETTINGS_HPP_
