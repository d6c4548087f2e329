/**
 * @brief The ROS shell of the planner: inputs, watchdog, GPS goal, control timer (or the lockstep ticks of
 * a simulator), outputs.
 * Shared by the nodelet badgr_planner/PlannerNodelet and the node planner_node.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_ROS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_ROS_HPP_

#include "badgr_planner/conversions.hpp"
#include "badgr_planner/geodesy.hpp"
#include "badgr_planner/lidar_model.hpp"
#include "badgr_planner/lockstep_gate.hpp"
#include "badgr_planner/mppi_planner.hpp"
#include "badgr_planner/planner_settings.hpp"
#include "badgr_planner/rate_monitor.hpp"
#include "badgr_planner/recovery.hpp"
#include "badgr_planner/watchdog.hpp"

#include <badgr_msgs/Heading.h>
#include <badgr_msgs/LockstepTick.h>
#include <badgr_msgs/Plan.h>
#include <badgr_msgs/SetGoal.h>
#include <badgr_planner/PlannerConfig.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace badgr_planner {

/// Reads the settings from the private namespace and validates them (PlannerSettings::validate), loading
/// model.json (policy badgr) through ModelMetadata::forModel; throws std::runtime_error naming the parameter.
PlannerSettings readPlannerSettings(const ros::NodeHandle& pnh);

/// The recovery's notion of a free path: the chosen sample's collision probability stays below this at every
/// step (the LIDAR model's are 0 or 1; a learned model's are calibrated probabilities).
constexpr float kFreePathCollisionProb = 0.5f;

class PlannerRos {
 public:
  /// Reads parameters, loads the model (throws std::runtime_error: refuse to start), starts the timer.
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void imageCallback(const sensor_msgs::ImageConstPtr& msg);
  /// Policy badgr: the first CameraInfo's distortion_model against the model's camera (cameraMismatch):
  /// a mismatch is logged once as an error and every later step stops with it (no motion, ever).
  void cameraInfoCallback(const sensor_msgs::CameraInfoConstPtr& msg);
  /// Under input_mutex_: a camera_info publisher is connected but its first message is not checked yet.
  bool cameraInfoPending() const;
  void scanCallback(const sensor_msgs::LaserScanConstPtr& msg);
  void odomCallback(const nav_msgs::OdometryConstPtr& msg);
  void fixCallback(const sensor_msgs::NavSatFixConstPtr& msg);
  void headingCallback(const badgr_msgs::HeadingConstPtr& msg);
  bool setGoal(badgr_msgs::SetGoal::Request& req, badgr_msgs::SetGoal::Response& res);
  void reconfigure(badgr_planner::PlannerConfig& config, uint32_t level);
  /// The timer of real-time mode: one control step at the ROS time now.
  void control(const ros::TimerEvent& event);
  /// Lockstep: a simulator's tick (its period ends; the newest stamp of each input published in it).
  void tickCallback(const badgr_msgs::LockstepTickConstPtr& msg);
  /// Lockstep: an input message arrived (under input_mutex_; before any validity filter).
  void lockstepReceived(const std::string& input, const ros::Time& stamp);
  /// Lockstep: runs the step of the pending tick once its inputs are in and every connection is up.
  void lockstepPoll();
  /// Lockstep: the input subscriptions and the simulator's cmd_vel_stamped subscription are connected.
  bool lockstepConnected() const;
  /// One control step at ROS time now (timer) or at the tick's time (lockstep): inputs -> goal test -> plan
  /// (or the naive action) -> cmd_vel + Plan (+ cmd_vel_stamped in lockstep).
  void step(const ros::Time& now);
  /// cmd_vel, and in lockstep cmd_vel_stamped stamped with the step's time: the answer the sim waits for.
  void publishCommand(double linear_mps, double angular_radps);
  /// The inputs of one step, copied under the input lock.
  struct StepInputs {
    GeoPoint fix, goal;
    double heading = 0.0;
    sensor_msgs::ImageConstPtr image;
    sensor_msgs::LaserScanConstPtr scan;
    bool reset = false;  ///< a new goal: restart the running plan and the recovery
  };
  /// Copies the inputs; false (after stop() with the reason) without a goal, at the goal, on stale inputs
  /// or a refused goal.
  bool takeInputs(const ros::Time& now, StepInputs* in);
  /// Zero cmd_vel and the Plan with goal_reached; no further planning until a new goal.
  void stopAtGoal(double distance_m, const badgr_msgs::PlanPtr& plan);
  /// The action of this step and the Plan's plan fields: the naive policy, or an MPPI step (warm start
  /// shifted by the elapsed ROS time) followed by the LIDAR policy's recovery. Throws on a model error.
  Eigen::Vector2f planStep(const StepInputs& in, const GoalInRobotFrame& g, const ros::Time& now,
                           badgr_msgs::Plan* plan);
  /// The rotate-in-place recovery given whether the chosen path is free: may replace the action and set
  /// the Plan's state (RECOVERING, TRAPPED) and reason.
  void recover(bool free, const GoalInRobotFrame& g, Eigen::Vector2f* action, badgr_msgs::Plan* plan);
  /// Zero cmd_vel and a Plan with the state and reason (default STATE_STOPPED); logs throttled.
  void stop(const std::string& why, bool error, uint8_t state = badgr_msgs::Plan::STATE_STOPPED);
  /// A Plan with the common fields (policy, dt, achieved rate, last goal distance and bearing) filled.
  badgr_msgs::PlanPtr newPlan(const ros::Time& stamp) const;
  /// Throttled warning when the achieved rate (ROS time) is below 0.9 x the configured rate.
  void checkRate(double step_wall_ms);
  /// Empty if the goal is acceptable given the latest fix, else the reason.
  std::string checkGoal(const GeoPoint& goal) const;

  ros::NodeHandle nh_, pnh_;
  PlannerSettings settings_;
  std::unique_ptr<MppiPlanner> planner_;  ///< null for the naive policy
  std::optional<RotateInPlaceRecovery> recovery_;  ///< LIDAR policy only
  Watchdog watchdog_;

  ros::Subscriber image_sub_, scan_sub_, odom_sub_, fix_sub_, heading_sub_;
  ros::Subscriber camera_info_sub_;  ///< policy badgr only: the camera's lens against the model's
  std::optional<ModelMetadata> model_meta_;  ///< policy badgr: model.json (its camera)
  bool camera_checked_ = false;      ///< the first CameraInfo was checked (guarded by input_mutex_)
  std::string camera_refusal_;       ///< non-empty: the camera is not the model's (guarded by input_mutex_)
  ros::Publisher cmd_pub_, plan_pub_, markers_pub_;
  ros::Subscriber tick_sub_;         ///< lockstep only
  ros::Publisher cmd_stamped_pub_;   ///< lockstep only
  std::optional<LockstepGate> gate_;  ///< lockstep only (guarded by input_mutex_)
  geometry_msgs::TwistStampedConstPtr last_answer_;  ///< lockstep: sent again for a repeated tick
  ros::Time step_time_;              ///< ROS time of the running step (stamps its stop Plans)
  ros::ServiceServer goal_srv_;
  ros::Timer timer_;
  std::unique_ptr<dynamic_reconfigure::Server<badgr_planner::PlannerConfig>> reconfigure_;

  mutable std::mutex input_mutex_;  ///< guards the latest inputs and the goal
  std::mutex plan_mutex_;           ///< guards the planner (timer vs dynamic_reconfigure)
  sensor_msgs::ImageConstPtr image_;
  sensor_msgs::LaserScanConstPtr scan_;
  std::optional<GeoPoint> fix_;
  double heading_rad_ = 0.0;
  std::optional<GeoPoint> goal_;
  bool goal_reached_ = false;
  bool goal_new_ = false;
  ros::Time last_plan_time_;  ///< ROS time of the last planning step (warm-start shift); zero: none
  RateMonitor rate_;          ///< control steps in ROS time (rate_hz in Plan, the rate warning)
  double last_step_wall_ms_ = 0.0;
  double last_goal_distance_m_ = 0.0;  ///< of the last step with a fix (carried by stopped Plans)
  double last_goal_bearing_rad_ = 0.0;
  std::vector<std::uint8_t> rgb_;
  Observation obs_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_PLANNER_ROS_HPP_
