#include "badgr_planner/planner_settings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace badgr_planner {

void LaserPose::validate() const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad))
    throw std::invalid_argument("laser pose: laser_x_m, laser_y_m and laser_yaw_rad must be finite");
}

void PlannerSettings::takeModel(const ModelMetadata& meta) {
  model_horizon = meta.horizon;
  image_height = meta.image_height;
  image_width = meta.image_width;
}

double PlannerSettings::angularMaxRadps() const {
  return std::max(std::fabs(optimizer.action_low[kAngular]), std::fabs(optimizer.action_high[kAngular]));
}

void PlannerSettings::resolve() {
  optimizer.horizon = horizon > 0 ? horizon : (model_horizon > 0 ? model_horizon : kDefaultHorizon);
  optimizer.dt_s = dt_s;
  lidar.dt_s = dt_s;
  naive.linear_mps = optimizer.fixed_action[kLinear];
  // The naive policy's clip stays inside both limits (a sign-symmetric range in practice).
  naive.angular_max_radps =
      std::min(std::fabs(optimizer.action_low[kAngular]), std::fabs(optimizer.action_high[kAngular]));
}

void PlannerSettings::validate() const {
  std::ostringstream err;
  if (policy != "badgr" && policy != "lidar" && policy != "naive")
    err << "policy must be badgr, lidar or naive (got '" << policy << "'); ";
  if (policy == "badgr" && model_path.empty())
    err << "model (path of model.pt) is required by policy badgr; ";
  if (policy == "badgr" && !(image_height > 0 && image_width > 0))
    err << "policy badgr needs the model's image size (model.json), got " << image_height << "x"
        << image_width << "; ";
  if (!(rate_hz > 0.0 && rate_hz <= 50.0)) err << "rate must be in (0, 50] Hz (got " << rate_hz << "); ";
  if (!(goal_radius_m > 0.0)) err << "goal_radius_m must be > 0 (got " << goal_radius_m << "); ";
  if (!(max_goal_distance_m > goal_radius_m)) err << "max_goal_distance_m must exceed goal_radius_m; ";
  for (double a : {max_age_camera_s, max_age_scan_s, max_age_odom_s, max_age_gps_s, max_age_heading_s})
    if (!(a > 0.0)) {
      err << "every max_age_*_s must be > 0 (got " << a << "); ";
      break;
    }
  if (horizon < 0) err << "horizon must be >= 1, or 0 for the model's (got " << horizon << "); ";
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) err << "dt must be > 0 (got " << dt_s << "); ";
  if (num_threads < 1) err << "num_threads must be >= 1 (got " << num_threads << "); ";
  if (marker_candidates < 0) err << "marker_candidates must be >= 0 (got " << marker_candidates << "); ";
  const std::string msg = err.str();
  if (!msg.empty()) throw std::invalid_argument("invalid planner settings: " + msg);
  optimizer.validate();
  reward.validate();
  lidar.validate();
  recovery.validate();
  laser.validate();
  naive.validate();
}

}  // namespace badgr_planner
