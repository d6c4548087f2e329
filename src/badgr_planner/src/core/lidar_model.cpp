#include "badgr_planner/lidar_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace badgr_planner {

void LidarModelSettings::validate() const {
  if (!(dt_s > 0.0)) throw std::invalid_argument("lidar model: dt_s must be > 0");
  if (!(footprint_length_m > 0.0) || !(footprint_width_m > 0.0))
    throw std::invalid_argument("lidar model: footprint_length_m and footprint_width_m must be > 0");
  if (!(footprint_margin_m >= 0.0))
    throw std::invalid_argument("lidar model: footprint_margin_m must be >= 0");
  if (!std::isfinite(base_offset_x_m))
    throw std::invalid_argument("lidar model: base_offset_x_m must be finite");
  if (!(closer_tolerance_m >= 0.0) || !std::isfinite(closer_tolerance_m))
    throw std::invalid_argument("lidar model: closer_tolerance_m must be finite and >= 0");
}

double footprintSignedDistance(const LidarModelSettings& fp, const Eigen::Vector2f& q, double x, double y,
                               double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = q.x() - x - c * fp.base_offset_x_m, dy = q.y() - y - s * fp.base_offset_x_m;
  const double u = std::fabs(c * dx + s * dy) - 0.5 * fp.footprint_length_m;
  const double v = std::fabs(-s * dx + c * dy) - 0.5 * fp.footprint_width_m;
  if (u <= 0.0 && v <= 0.0) return std::max(u, v);  // inside: minus the depth to the nearest edge
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0));
}

LidarModel::LidarModel(const LidarModelSettings& settings) : settings_(settings) {
  settings_.validate();
}

void LidarModel::rollout(const ActionBatch& actions, double dt_s, RowMatrixXf& position, RowMatrixXf& yaw) {
  const int N = static_cast<int>(actions.rows()), H = static_cast<int>(actions.cols()) / kActionDim;
  position.resize(N, 2 * H);
  yaw.resize(N, H);
  const float dt = static_cast<float>(dt_s);
  for (int n = 0; n < N; ++n) {
    const float* a = actions.row(n).data();
    float* p = position.row(n).data();
    float* th = yaw.row(n).data();
    float x = 0.0f, y = 0.0f, t = 0.0f;
    for (int h = 0; h < H; ++h) {
      const float v = a[kActionDim * h + kLinear], w = a[kActionDim * h + kAngular];
      const float mid = t + 0.5f * w * dt;
      x += v * dt * std::cos(mid);
      y += v * dt * std::sin(mid);
      t += w * dt;
      p[2 * h] = x;
      p[2 * h + 1] = y;
      th[h] = t;
    }
  }
}

bool LidarModel::footprintHits(float x, float y, float yaw,
                               const std::vector<Eigen::Vector2f>& points) const {
  const float c = std::cos(yaw), s = std::sin(yaw);
  const float cx = x + c * static_cast<float>(settings_.base_offset_x_m);
  const float cy = y + s * static_cast<float>(settings_.base_offset_x_m);
  const float hl = static_cast<float>(0.5 * settings_.footprint_length_m + settings_.footprint_margin_m);
  const float hw = static_cast<float>(0.5 * settings_.footprint_width_m + settings_.footprint_margin_m);
  for (const auto& q : points) {
    const float dx = q.x() - cx, dy = q.y() - cy;
    // The point in the footprint's frame.
    const float u = c * dx + s * dy, v = -s * dx + c * dy;
    if (std::fabs(u) <= hl && std::fabs(v) <= hw) return true;
  }
  return false;
}

void LidarModel::predict(const Observation& obs, const ActionBatch& actions, Predictions& out) {
  const int N = static_cast<int>(actions.rows()), H = static_cast<int>(actions.cols()) / kActionDim;
  out.resize(N, H);
  rollout(actions, settings_.dt_s, out.position, yaw_);
  out.bumpy.setZero();
  // Only points the footprint can reach matter: the farthest the rollout goes plus the footprint's
  // circumscribed radius. Prefiltering keeps the N x H x points test cheap in open space.
  float reach = 0.0f;
  for (int n = 0; n < N; ++n)
    for (int h = 0; h < H; ++h)
      reach = std::max(reach, std::hypot(out.position(n, 2 * h), out.position(n, 2 * h + 1)));
  const double hl = 0.5 * settings_.footprint_length_m + settings_.footprint_margin_m;
  const double hw = 0.5 * settings_.footprint_width_m + settings_.footprint_margin_m;
  const float radius = reach + static_cast<float>(std::hypot(hl, hw) + std::fabs(settings_.base_offset_x_m));
  near_.clear();
  clearance_ = std::numeric_limits<double>::infinity();
  for (const auto& q : obs.scan_points) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y()) || q.norm() > radius) continue;
    near_.push_back(q);
    clearance_ = std::min(clearance_, footprintSignedDistance(settings_, q, 0.0, 0.0, 0.0));
  }
  // Already inside the margin: a step collides only if it comes closer than the robot is now, and never
  // lets the bare footprint reach a point (a return inside the body, noise or the robot itself, must not
  // make it blind to the rest).
  const bool inside = clearance_ < settings_.footprint_margin_m;
  const double limit = std::max(clearance_ - settings_.closer_tolerance_m, 0.0);
  for (int n = 0; n < N; ++n) {
    float collided = 0.0f;
    for (int h = 0; h < H; ++h) {
      if (collided == 0.0f && !near_.empty()) {
        const float x = out.position(n, 2 * h), y = out.position(n, 2 * h + 1), th = yaw_(n, h);
        if (inside ? closerThan(x, y, th, limit) : footprintHits(x, y, th, near_)) collided = 1.0f;
      }
      out.collision(n, h) = collided;
    }
  }
}

bool LidarModel::closerThan(float x, float y, float yaw, double limit_m) const {
  for (const auto& q : near_)
    if (footprintSignedDistance(settings_, q, x, y, yaw) < limit_m) return true;
  return false;
}

Eigen::Vector2f NaivePolicy::action(const Eigen::Vector2f& goal) const {
  const double bearing = std::atan2(goal.y(), goal.x());
  const double w = std::clamp(gain_per_s * bearing, -angular_max_radps, angular_max_radps);
  return Eigen::Vector2f(static_cast<float>(linear_mps), static_cast<float>(w));
}

void NaivePolicy::validate() const {
  if (!(gain_per_s > 0.0) || !std::isfinite(gain_per_s))
    throw std::invalid_argument("naive policy: naive_gain must be finite and > 0");
  if (!std::isfinite(linear_mps)) throw std::invalid_argument("naive policy: linear_mps must be finite");
  if (!(angular_max_radps >= 0.0) || !std::isfinite(angular_max_radps))
    throw std::invalid_argument("naive policy: angular_max_radps must be finite and >= 0");
}

}  // namespace badgr_planner
