#include "badgr_planner/planner_ros.hpp"

#include "badgr_planner/torch_model.hpp"

#include <badgr_drivers/ros_util.hpp>
#include <badgr_msgs/Plan.h>
#include <boost/make_shared.hpp>
#include <geometry_msgs/Twist.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace badgr_planner {
namespace {
/// Reads private parameters into values that keep their defaults when a parameter is unset. Strict: a
/// parameter set with the wrong type is an error (std::invalid_argument), never silently the default.
class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& pnh) : pnh_(pnh) {}
  template <typename T>
  void operator()(const std::string& name, T* value) const {
    badgr_drivers::loadParam(pnh_, name, value);
  }
  /// As operator() for a parameter without a default: unset is an error.
  template <typename T>
  void required(const std::string& name, T* value, const std::string& where) const {
    if (!pnh_.hasParam(name))
      throw std::invalid_argument(pnh_.resolveName(name) + " is required (" + where + ")");
    badgr_drivers::loadParam(pnh_, name, value);
  }
  /// A name parsed into an enum by parse (which throws std::invalid_argument on an unknown name).
  template <typename E>
  void operator()(const std::string& name, E* value, E (*parse)(const std::string&),
                  const std::string& current) const {
    std::string text = current;
    badgr_drivers::loadParam(pnh_, name, &text);
    *value = parse(text);
  }

 private:
  const ros::NodeHandle& pnh_;
};

/// "linear" or "sigmoid (center 0.4 = 72 deg, scale 100)", for the log.
std::string goalTermText(const GoalAngleShape& g) {
  if (g.form == GoalAngleForm::kLinearForm) return "linear";
  std::ostringstream out;
  out << "sigmoid (center " << g.sigmoid_center << " = " << g.sigmoid_center * 180.0 << " deg, scale "
      << g.sigmoid_scale << ")";
  return out.str();
}

void readParameters(const ParamReader& p, PlannerSettings* s) {
  p("policy", &s->policy);
  p("model", &s->model_path);
  p("goal", &s->goal);
  p("rate", &s->rate_hz);
  p("lockstep", &s->lockstep);
  p("goal_radius_m", &s->goal_radius_m);
  p("max_goal_distance_m", &s->max_goal_distance_m);
  p("max_age_camera_s", &s->max_age_camera_s);
  p("max_age_scan_s", &s->max_age_scan_s);
  p("max_age_odom_s", &s->max_age_odom_s);
  p("max_age_gps_s", &s->max_age_gps_s);
  p("max_age_heading_s", &s->max_age_heading_s);
  p("horizon", &s->horizon);
  p("dt", &s->dt_s);
  OptimizerSettings& o = s->optimizer;
  p("num_samples", &o.num_samples);
  p("sigma", &o.sigma);
  p("beta", &o.beta);
  p("gamma", &o.gamma);
  // The action limits have one source: config/planner.yaml, overridden by the robot profile (under policy
  // badgr they must equal model.json's); never the core's defaults.
  const std::string limits = "the action limits: config/planner.yaml or the robot profile";
  p.required("linear_min_mps", &o.action_low[kLinear], limits);
  p.required("linear_max_mps", &o.action_high[kLinear], limits);
  p.required("angular_min_radps", &o.action_low[kAngular], limits);
  p.required("angular_max_radps", &o.action_high[kAngular], limits);
  p("plan_linear", &o.planned[kLinear]);
  p("plan_angular", &o.planned[kAngular]);
  p("fixed_linear_mps", &o.fixed_action[kLinear]);
  p("fixed_angular_radps", &o.fixed_action[kAngular]);
  p("filter_init", &o.filter_init, filterInitFromString, "zero");
  p("use_best_sample", &o.use_best_sample);
  p("constant_samples", &o.constant_samples);
  RewardSettings& r = s->reward;
  p("horizon_reduction", &r.horizon_reduction, horizonReductionFromString, "mean");
  p("alpha_pos", &r.alpha_pos);
  p("goal_angle_form", &r.goal_angle.form, goalAngleFormFromString, toString(r.goal_angle.form));
  p("goal_sigmoid_center", &r.goal_angle.sigmoid_center);
  p("goal_sigmoid_scale", &r.goal_angle.sigmoid_scale);
  p("alpha_bumpy", &r.alpha_bumpy);
  p("action_magnitude_weight", &r.action_magnitude_weight);
  p("action_smoothness_weight", &r.action_smoothness_weight);
  p("seed", &s->seed);
  p("num_threads", &s->num_threads);
  p("profiling_executor", &s->profiling_executor);
  p("precision", &s->precision, precisionFromString, toString(s->precision));
  p("footprint_length_m", &s->lidar.footprint_length_m);
  p("footprint_width_m", &s->lidar.footprint_width_m);
  p("footprint_margin_m", &s->lidar.footprint_margin_m);
  p("lidar_rotate_in_place", &s->recovery.rotate_in_place);
  p("recovery_sweep_s", &s->recovery.sweep_s);
  p("recovery_margin_m", &s->recovery.margin_m);
  p("recovery_backup_m", &s->recovery.backup_m);
  p("recovery_backup_mps", &s->recovery.backup_mps);
  p("laser_x_m", &s->laser.x_m);
  p("laser_y_m", &s->laser.y_m);
  p("laser_yaw_rad", &s->laser.yaw_rad);
  p("naive_gain", &s->naive.gain_per_s);
  p("marker_candidates", &s->marker_candidates);
}
}  // namespace

PlannerSettings readPlannerSettings(const ros::NodeHandle& pnh) {
  PlannerSettings s;
  try {
    readParameters(ParamReader(pnh), &s);
  } catch (const std::invalid_argument& e) {  // a wrong type or an unknown enum name
    throw std::runtime_error(std::string("bad parameter: ") + e.what());
  }
  // model.json is the model metadata code's to read; the settings take its result (std::runtime_error
  // naming the missing file or field passes through).
  if (s.policy == "badgr") {
    s.takeModel(ModelMetadata::forModel(s.model_path));
    if (s.horizon == 0)
      ROS_INFO("planner: ~horizon 0: planning over the model's horizon, %d steps (%s)", s.model_horizon,
               ModelMetadata::pathFor(s.model_path).c_str());
  }
  s.resolve();
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("bad parameter: ") + e.what());
  }
  return s;
}

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  settings_ = readPlannerSettings(pnh_);
  const auto& s = settings_;
  if (s.policy != "naive") {
    std::unique_ptr<EventModel> model;
    if (s.policy == "badgr") {
      TorchModelSettings ts;
      ts.model_path = s.model_path;
      ts.num_threads = s.num_threads;
      ts.profiling_executor = s.profiling_executor;
      ts.warmup_samples = s.optimizer.num_samples;
      ts.precision = s.precision;
      ModelExpectation want;  // the planner's settings: a model must match them
      want.image_height = s.image_height;
      want.image_width = s.image_width;
      want.horizon = s.optimizer.horizon;
      want.dt_s = s.dt_s;
      want.action_low = s.optimizer.action_low;
      want.action_high = s.optimizer.action_high;
      // Loading (and warming up) here is fine: no topic waits in onInit.
      auto tm = std::make_unique<TorchModel>(ts, want);
      ROS_INFO("planner: loaded model %s (trained with torch %s, dataset %s)", s.model_path.c_str(),
               tm->metadata().torch_version.c_str(),
               tm->metadata().dataset_manifest_sha256.empty()
                   ? "unknown"
                   : tm->metadata().dataset_manifest_sha256.c_str());
      model_meta_ = tm->metadata();
      if (tm->precision().native)
        ROS_INFO("planner: model precision %s", tm->precision().reason.c_str());
      else  // the reason names the CPU's missing features
        ROS_WARN("planner: model precision %s; precision auto would use fp32",
                 tm->precision().reason.c_str());
      model = std::move(tm);
    } else {
      model = std::make_unique<LidarModel>(s.lidar);
      if (s.recovery.rotate_in_place)
        recovery_.emplace(s.angularMaxRadps(), 6.283185307179586, s.lidar, s.recovery.sweep_s,
                          s.recovery.margin_m, s.recovery.backup_mps, s.recovery.backup_m);
    }
    planner_ = std::make_unique<MppiPlanner>(
        s.optimizer, std::move(model),
        RewardFunction::fromSettings(s.reward, s.angularMaxRadps(),
                                     s.optimizer.action_high[kAngular] - s.optimizer.action_low[kAngular]));
    std::random_device entropy;
    planner_->optimizer().seed(s.seed >= 0 ? static_cast<std::uint64_t>(s.seed) : entropy());
  }

  // From here on the model says what it needs (the policy string was read once, above).
  const bool needs_image = planner_ && planner_->model().needsImage();
  const bool needs_scan = planner_ && planner_->model().needsScan();
  watchdog_.addInput("odometry", s.max_age_odom_s);
  watchdog_.addInput("gps", s.max_age_gps_s);
  watchdog_.addInput("heading", s.max_age_heading_s);
  if (needs_image) watchdog_.addInput("camera", s.max_age_camera_s);
  if (needs_scan) watchdog_.addInput("scan", s.max_age_scan_s);

  if (!s.goal.empty()) {
    goal_ = parseGoal(s.goal);  // throws std::invalid_argument -> refuse to start
    goal_new_ = true;
  }

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  plan_pub_ = nh_.advertise<badgr_msgs::Plan>("planner/plan", 1);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("planner/candidates", 1);
  if (needs_image) image_sub_ = nh_.subscribe("camera/image_raw", 1, &PlannerRos::imageCallback, this);
  // The model's camera against the camera's own description (a fisheye model on a pinhole camera, or the
  // reverse, would drive badly without any other sign): checked on the first CameraInfo.
  if (needs_image && model_meta_)
    camera_info_sub_ = nh_.subscribe("camera/camera_info", 1, &PlannerRos::cameraInfoCallback, this);
  if (needs_scan) scan_sub_ = nh_.subscribe("scan", 1, &PlannerRos::scanCallback, this);
  odom_sub_ = nh_.subscribe("odometry/filtered", 5, &PlannerRos::odomCallback, this);
  fix_sub_ = nh_.subscribe("navsat/fix", 5, &PlannerRos::fixCallback, this);
  heading_sub_ = nh_.subscribe("compass/heading", 5, &PlannerRos::headingCallback, this);
  goal_srv_ = nh_.advertiseService("planner/set_goal", &PlannerRos::setGoal, this);

  if (planner_) {
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<badgr_planner::PlannerConfig>>(pnh_);
    reconfigure_->setCallback(
        [this](badgr_planner::PlannerConfig& c, uint32_t level) { reconfigure(c, level); });
  }
  if (s.lockstep) {
    // No timer: the simulator's tick paces the steps (it waits for cmd_vel_stamped before going on).
    std::vector<std::string> inputs{"odometry", "gps", "heading"};
    if (needs_image) inputs.push_back("camera");
    if (needs_scan) inputs.push_back("scan");
    gate_.emplace(inputs);
    cmd_stamped_pub_ = nh_.advertise<geometry_msgs::TwistStamped>("cmd_vel_stamped", 1);
    tick_sub_ = nh_.subscribe("sim/lockstep", 1, &PlannerRos::tickCallback, this);
  } else {
    timer_ = nh_.createTimer(ros::Duration(1.0 / s.rate_hz), &PlannerRos::control, this);
  }
  ROS_INFO("planner: policy %s, %d samples x %d steps, cost %s over the horizon, goal term %s, gamma %.1f, "
           "%.1f Hz%s, goal %s",
           s.policy.c_str(), s.optimizer.num_samples, s.optimizer.horizon,
           s.reward.horizon_reduction == HorizonReduction::kMean ? "averaged" : "summed",
           goalTermText(s.reward.goal_angle).c_str(), s.optimizer.gamma,
           s.rate_hz, s.lockstep ? " in lockstep with the simulator's ticks" : "",
           s.goal.empty() ? "none (call planner/set_goal)" : s.goal.c_str());
}

void PlannerRos::reconfigure(badgr_planner::PlannerConfig& c, uint32_t /*level*/) {
  std::lock_guard<std::mutex> lock(plan_mutex_);
  RewardFunction& r = planner_->reward();
  r.find("goal_angle")->setWeight(c.alpha_pos);
  r.find("bumpy")->setWeight(c.alpha_bumpy);
  r.find("action_magnitude")->setWeight(c.action_magnitude_weight);
  r.find("action_smoothness")->setWeight(c.action_smoothness_weight);
  GoalAngleCritic* goal = r.goalAngle();
  try {
    GoalAngleShape shape;
    shape.form = goalAngleFormFromString(c.goal_angle_form);
    shape.sigmoid_center = c.goal_sigmoid_center;
    shape.sigmoid_scale = c.goal_sigmoid_scale;
    goal->setShape(shape);
  } catch (const std::invalid_argument& e) {
    // The shape in use is kept, and reported back as the live configuration.
    ROS_ERROR("planner: rejected reconfigure: %s", e.what());
    c.goal_angle_form = toString(goal->shape().form);
    c.goal_sigmoid_center = goal->shape().sigmoid_center;
    c.goal_sigmoid_scale = goal->shape().sigmoid_scale;
  }
  try {
    planner_->optimizer().setSampling(c.sigma, c.beta, c.gamma);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("planner: rejected reconfigure: %s", e.what());
  }
  ROS_INFO("planner: alpha_pos %.3f (goal term %s, sigmoid center %.3f scale %.1f) alpha_bumpy %.3f "
           "gamma %.2f beta %.2f sigma %.2f",
           c.alpha_pos, c.goal_angle_form.c_str(), c.goal_sigmoid_center, c.goal_sigmoid_scale, c.alpha_bumpy,
           c.gamma, c.beta, c.sigma);
}

void PlannerRos::imageCallback(const sensor_msgs::ImageConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    image_ = msg;
    watchdog_.stamp("camera", msg->header.stamp.toSec());
    lockstepReceived("camera", msg->header.stamp);
  }
  lockstepPoll();
}

void PlannerRos::cameraInfoCallback(const sensor_msgs::CameraInfoConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    if (camera_checked_) return;  // the lens does not change: the first message decides
    camera_checked_ = true;
    const std::string path = ModelMetadata::pathFor(settings_.model_path);
    camera_refusal_ = cameraMismatch(*model_meta_, path, msg->distortion_model);
    if (!camera_refusal_.empty())
      ROS_ERROR("planner: %s", camera_refusal_.c_str());
    else if (cameraOfDistortionModel(msg->distortion_model).empty())
      ROS_WARN("planner: camera/camera_info distortion_model '%s' says nothing about the lens: the "
               "model's %s camera is not checked",
               msg->distortion_model.c_str(), model_meta_->camera_model.c_str());
    else
      ROS_INFO("planner: camera %s (distortion_model %s), the model's", model_meta_->camera_model.c_str(),
               msg->distortion_model.c_str());
  }
  lockstepPoll();  // a tick may have waited for this check
}

bool PlannerRos::cameraInfoPending() const {
  return camera_info_sub_ && !camera_checked_ && camera_info_sub_.getNumPublishers() > 0;
}

void PlannerRos::scanCallback(const sensor_msgs::LaserScanConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    scan_ = msg;
    watchdog_.stamp("scan", msg->header.stamp.toSec());
    lockstepReceived("scan", msg->header.stamp);
  }
  lockstepPoll();
}

void PlannerRos::odomCallback(const nav_msgs::OdometryConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    watchdog_.stamp("odometry", msg->header.stamp.toSec());
    lockstepReceived("odometry", msg->header.stamp);
  }
  lockstepPoll();
}

void PlannerRos::fixCallback(const sensor_msgs::NavSatFixConstPtr& msg) {
  // A fix without a position solution, or with invalid numbers, does not count as fresh (but it has
  // arrived: a lockstep tick naming it waits for no other).
  const GeoPoint p{msg->latitude, msg->longitude};
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    lockstepReceived("gps", msg->header.stamp);
    if (msg->status.status >= sensor_msgs::NavSatStatus::STATUS_FIX && validateCoordinate(p).empty()) {
      fix_ = p;
      watchdog_.stamp("gps", msg->header.stamp.toSec());
    }
  }
  lockstepPoll();
}

void PlannerRos::headingCallback(const badgr_msgs::HeadingConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    lockstepReceived("heading", msg->header.stamp);
    if (std::isfinite(msg->heading_rad)) {
      heading_rad_ = msg->heading_rad;
      watchdog_.stamp("heading", msg->header.stamp.toSec());
    }
  }
  lockstepPoll();
}

void PlannerRos::lockstepReceived(const std::string& input, const ros::Time& stamp) {
  if (gate_) gate_->received(input, stamp.toSec());
}

void PlannerRos::tickCallback(const badgr_msgs::LockstepTickConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    const auto kind = gate_->tick(msg->header.stamp.toSec(), {{"camera", msg->image_stamp.toSec()},
                                                              {"scan", msg->scan_stamp.toSec()},
                                                              {"odometry", msg->odom_stamp.toSec()},
                                                              {"gps", msg->fix_stamp.toSec()},
                                                              {"heading", msg->heading_stamp.toSec()}});
    if (kind == LockstepGate::Tick::kRepeat && last_answer_) cmd_stamped_pub_.publish(last_answer_);
    if (kind != LockstepGate::Tick::kNew) return;
  }
  lockstepPoll();
}

bool PlannerRos::lockstepConnected() const {
  // Until every connection is up a message could be lost (published before the link existed): the first
  // answer waits for them, so that every rerun plans on the same messages from the first period on.
  for (const ros::Subscriber* sub : {&image_sub_, &scan_sub_, &odom_sub_, &fix_sub_, &heading_sub_})
    if (*sub && sub->getNumPublishers() == 0) return false;
  return cmd_stamped_pub_.getNumSubscribers() > 0;
}

void PlannerRos::lockstepPoll() {
  if (!gate_) return;
  std::optional<double> tick_s;
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    // A step with an image waits for the camera check too, so that every rerun's first driving step is
    // the same (the sim publishes camera_info with each image, before the tick). Without an image (the tick
    // at sim time 0, before the sim has rendered) it answers at once: it stops for want of inputs, and the
    // sim, waiting for that answer, could never publish the camera_info the step would wait for.
    if (!lockstepConnected() || (image_ && cameraInfoPending())) return;
    tick_s = gate_->take();
  }
  if (tick_s) step(ros::Time(*tick_s));
}

std::string PlannerRos::checkGoal(const GeoPoint& goal) const {
  const std::string why = validateCoordinate(goal);
  if (!why.empty()) return why;
  if (fix_) {
    const double d = geodesicDistance(*fix_, goal);
    if (d > settings_.max_goal_distance_m) {
      std::ostringstream s;
      s << "goal is " << d << " m away, more than max_goal_distance_m " << settings_.max_goal_distance_m
        << " m";
      return s.str();
    }
  }
  return "";
}

bool PlannerRos::setGoal(badgr_msgs::SetGoal::Request& req, badgr_msgs::SetGoal::Response& res) {
  const GeoPoint g{req.latitude_deg, req.longitude_deg};
  std::lock_guard<std::mutex> lock(input_mutex_);
  const std::string why = checkGoal(g);
  if (!why.empty()) {
    res.accepted = false;
    res.reason = why;
    ROS_WARN("planner: refused goal %.7f, %.7f: %s", g.latitude_deg, g.longitude_deg, why.c_str());
    return true;
  }
  goal_ = g;
  goal_reached_ = false;
  goal_new_ = true;
  res.accepted = true;
  std::ostringstream s;
  s.precision(9);
  s << "goal " << g.latitude_deg << ", " << g.longitude_deg;
  if (fix_)
    s << " (" << geodesicDistance(*fix_, g) << " m away)";
  else
    s << " (no GPS fix yet: distance checked at the first fix)";
  res.reason = s.str();
  ROS_INFO("planner: %s", res.reason.c_str());
  return true;
}

badgr_msgs::PlanPtr PlannerRos::newPlan(const ros::Time& stamp) const {
  auto plan = boost::make_shared<badgr_msgs::Plan>();
  plan->header.stamp = stamp;
  plan->header.frame_id = "base_link";
  plan->policy = settings_.policy;
  plan->dt_s = static_cast<float>(settings_.dt_s);
  plan->rate_hz = static_cast<float>(rate_.rateHz());
  plan->goal_distance_m = static_cast<float>(last_goal_distance_m_);
  plan->goal_bearing_rad = static_cast<float>(last_goal_bearing_rad_);
  plan->state = badgr_msgs::Plan::STATE_PLANNING;
  return plan;
}

void PlannerRos::publishCommand(double linear_mps, double angular_radps) {
  auto cmd = boost::make_shared<geometry_msgs::Twist>();
  cmd->linear.x = linear_mps;
  cmd->angular.z = angular_radps;
  if (gate_) {
    auto answer = boost::make_shared<geometry_msgs::TwistStamped>();
    answer->header.stamp = step_time_;
    answer->twist = *cmd;
    last_answer_ = answer;
    cmd_pub_.publish(cmd);
    cmd_stamped_pub_.publish(answer);
    return;
  }
  cmd_pub_.publish(cmd);
}

void PlannerRos::stop(const std::string& why, bool error, uint8_t state) {
  // A Plan also while stopped: a monitor reads the state and the reason without parsing rosout. It goes
  // out before the command: in lockstep the command lets the simulator go on.
  auto plan = newPlan(step_time_);
  plan->state = state;
  plan->stop_reason = why;
  plan->goal_reached = state == badgr_msgs::Plan::STATE_GOAL_REACHED;
  plan_pub_.publish(plan);
  publishCommand(0.0, 0.0);
  if (state == badgr_msgs::Plan::STATE_GOAL_REACHED) return;
  if (error)
    ROS_ERROR_THROTTLE(2.0, "planner: stopped: %s", why.c_str());
  else
    ROS_WARN_THROTTLE(2.0, "planner: stopped: %s", why.c_str());
}

void PlannerRos::checkRate(double step_wall_ms) {
  // The achieved rate in ROS time (sim time in the sim: at a high real-time factor a slow step costs
  // rtf times as much sim time), over the last second, against the configured rate.
  const double achieved = rate_.rateHz();
  if (rate_.missed(settings_.rate_hz))
    ROS_WARN_THROTTLE(5.0,
                      "planner: control rate %.2f Hz of ROS time over the last second is below 0.9 x "
                      "%.1f Hz (last interval %.3f s of ROS time; the previous step took %.1f ms of wall "
                      "time): lower the real-time factor, num_samples or rate",
                      achieved, settings_.rate_hz, rate_.lastIntervalS(), step_wall_ms);
}

void PlannerRos::control(const ros::TimerEvent& /*event*/) { step(ros::Time::now()); }

void PlannerRos::step(const ros::Time& now) {
  const auto t0 = std::chrono::steady_clock::now();
  step_time_ = now;
  rate_.tick(now.toSec());
  checkRate(last_step_wall_ms_);
  struct StepTimer {  // records this step's wall time for the next rate check, however it returns
    std::chrono::steady_clock::time_point t0;
    double* out;
    ~StepTimer() {
      *out = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  } step_timer{t0, &last_step_wall_ms_};
  StepInputs in;
  if (!takeInputs(now, &in)) return;
  const GoalInRobotFrame g = goalInRobotFrame(in.fix, in.heading, in.goal);
  last_goal_distance_m_ = g.distance_m;
  last_goal_bearing_rad_ = g.bearing_rad;
  auto plan = newPlan(in.image ? in.image->header.stamp : (in.scan ? in.scan->header.stamp : now));
  if (g.distance_m <= settings_.goal_radius_m) {
    stopAtGoal(g.distance_m, plan);
    return;
  }
  Eigen::Vector2f action;
  try {
    action = planStep(in, g, now, plan.get());
  } catch (const std::exception& e) {
    stop(std::string("model error: ") + e.what(), true);
    return;
  }
  plan->planning_time_ms = static_cast<float>(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  plan_pub_.publish(plan);
  publishCommand(action(0), action(1));
}

bool PlannerRos::takeInputs(const ros::Time& now, StepInputs* in) {
  std::lock_guard<std::mutex> lock(input_mutex_);
  if (!camera_refusal_.empty()) {  // logged once as an error when it was found; never any motion after it
    stop("camera mismatch: " + camera_refusal_, false);
    return false;
  }
  if (cameraInfoPending()) {
    stop("waiting for the first camera/camera_info (the model's camera is checked against it)", false);
    return false;
  }
  if (!goal_) {
    stop("no goal (set ~goal or call planner/set_goal)", false);
    return false;
  }
  if (goal_reached_) {
    stop("goal reached", false, badgr_msgs::Plan::STATE_GOAL_REACHED);
    return false;
  }
  if (!watchdog_.stale(now.toSec()).empty()) {
    stop("stale inputs: " + watchdog_.describe(now.toSec()), false);
    return false;
  }
  in->fix = *fix_;
  in->goal = *goal_;
  in->heading = heading_rad_;
  in->image = image_;
  in->scan = scan_;
  in->reset = goal_new_;
  goal_new_ = false;
  const std::string why = checkGoal(in->goal);
  if (!why.empty()) {
    stop("goal refused: " + why, true);
    return false;
  }
  return true;
}

void PlannerRos::stopAtGoal(double distance_m, const badgr_msgs::PlanPtr& plan) {
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    goal_reached_ = true;
  }
  plan->goal_reached = true;
  plan->state = badgr_msgs::Plan::STATE_GOAL_REACHED;
  plan->stop_reason = "goal reached";
  plan_pub_.publish(plan);
  publishCommand(0.0, 0.0);
  ROS_INFO("planner: goal reached (%.2f m <= %.2f m); stopped", distance_m, settings_.goal_radius_m);
}

Eigen::Vector2f PlannerRos::planStep(const StepInputs& in, const GoalInRobotFrame& g, const ros::Time& now,
                                     badgr_msgs::Plan* plan) {
  const Eigen::Vector2f goal_xy = g.position.cast<float>();
  if (!planner_) {
    const Eigen::Vector2f action = settings_.naive.action(goal_xy);
    plan->linear_mps = {action(0)};
    plan->angular_radps = {action(1)};
    plan->num_samples = 1;
    return action;
  }
  std::lock_guard<std::mutex> lock(plan_mutex_);
  if (in.reset) {
    planner_->optimizer().reset();
    if (recovery_) recovery_->reset();
  }
  // Warm start: shift the running plan by the ROS (sim) time since the last planning step, so the plan
  // advances with time at any control rate (one dt at 4 Hz, 0.4 dt at 10 Hz).
  double elapsed = settings_.dt_s;
  if (!last_plan_time_.isZero() && now >= last_plan_time_) elapsed = (now - last_plan_time_).toSec();
  last_plan_time_ = now;
  planner_->optimizer().setElapsed(elapsed);
  if (planner_->model().needsImage()) {
    Conversions::imageToRgb(*in.image, settings_.image_height, settings_.image_width, rgb_);
    obs_.image = rgb_.data();
    obs_.image_height = settings_.image_height;
    obs_.image_width = settings_.image_width;
  }
  if (planner_->model().needsScan()) Conversions::scanToPoints(*in.scan, settings_.laser, obs_.scan_points);
  const PlanResult r = planner_->step(obs_, goal_xy);
  const Predictions& p = planner_->predictions();
  Conversions::fillPlan(r.plan, p, r.best_index, r.best_reward, plan);
  plan->num_samples = static_cast<uint32_t>(settings_.optimizer.num_samples);
  if (r.weights_fell_back)
    ROS_WARN_THROTTLE(2.0,
                      "planner: update weights unusable (gamma %g, best reward %g): executing the best "
                      "sample",
                      settings_.optimizer.gamma, r.best_reward);
  ROS_DEBUG_THROTTLE(1.0, "planner: effective sample size %.1f of %d (best reward %.4f)", r.ess,
                     settings_.optimizer.num_samples, r.best_reward);
  Eigen::Vector2f action = r.action;
  if (recovery_) {
    const bool free = p.collision.row(r.best_index).maxCoeff() < kFreePathCollisionProb;
    recover(free, g, &action, plan);
  }
  if (settings_.marker_candidates > 0 && markers_pub_.getNumSubscribers() > 0)
    markers_pub_.publish(Conversions::candidatesToMarkers(p, r.best_index, settings_.marker_candidates,
                                                          goal_xy, plan->header));
  return action;
}

void PlannerRos::recover(bool free, const GoalInRobotFrame& g, Eigen::Vector2f* action,
                         badgr_msgs::Plan* plan) {
  // The paper's LIDAR policy: no sampled path is free -> rotate in place to find one (the core checks the
  // swept footprint against the scan and turns the other way, backs up a little when both turns are
  // blocked, or declares the robot trapped); after a full turn without one the robot is trapped and stops.
  // The running plan restarts once a path is free.
  const RecoveryState before = recovery_->state();
  const double rotated = recovery_->rotated_rad();
  const double backed = recovery_->backed_up_m();
  const bool was_backing = recovery_->backing_up();
  const int reversals = recovery_->reversals();
  if (!recovery_->update(free, g.bearing_rad, 1.0 / settings_.rate_hz, obs_.scan_points)) {
    if (before != RecoveryState::kNone && backed > 0.0)
      ROS_INFO("planner: collision-free path found after rotating %.2f rad and backing up %.2f m", rotated,
               backed);
    else if (before != RecoveryState::kNone)
      ROS_INFO("planner: collision-free path found after rotating %.2f rad", rotated);
    return;
  }
  *action = recovery_->action();
  planner_->optimizer().reset();
  if (recovery_->state() == RecoveryState::kTrapped) {
    plan->state = badgr_msgs::Plan::STATE_TRAPPED;
    plan->stop_reason = "trapped: " + recovery_->reason();
    if (before != RecoveryState::kTrapped)
      ROS_ERROR("planner: trapped: %s; stopped", recovery_->reason().c_str());
    return;
  }
  plan->state = badgr_msgs::Plan::STATE_RECOVERING;
  if (before == RecoveryState::kNone && !recovery_->backing_up())
    ROS_WARN("planner: no collision-free path; rotating in place %s",
             (*action)(1) > 0.0f ? "left" : "right");
  if (recovery_->backing_up() && !was_backing)
    ROS_WARN("planner: recovery: %s", recovery_->reason().c_str());
  else if (!recovery_->backing_up() && recovery_->reversals() > reversals)
    ROS_WARN("planner: recovery: %s", recovery_->reason().c_str());
}

}  // namespace badgr_planner
