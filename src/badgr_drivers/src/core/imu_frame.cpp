#include "badgr_drivers/core/imu_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace badgr_drivers {

namespace {
std::string fmt(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
  return buf;
}

// The roll/pitch/yaw that maps the given IMU axis (sign, index 0..2) onto +z of base_link.
const char* kAxisName[2][3] = {{"-x", "-y", "-z"}, {"+x", "+y", "+z"}};
const char* kRpyFor[2][3] = {
    {"[0, 1.5708, 0]", "[-1.5708, 0, 0]", "[3.14159, 0, 0]"},  // -x, -y, -z up
    {"[0, -1.5708, 0]", "[1.5708, 0, 0]", "[0, 0, 0]"},        // +x, +y, +z up
};
}  // namespace

ImuMounting ImuMounting::fromRpy(double roll_rad, double pitch_rad, double yaw_rad, double accel_scale) {
  ImuMounting m;
  m.rotation = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  m.accel_scale = accel_scale;
  return m;
}

std::string ImuMounting::validate() const {
  if (!rotation.allFinite() || !(rotation * rotation.transpose()).isIdentity(1e-6) ||
      std::fabs(rotation.determinant() - 1.0) > 1e-6)
    return "the IMU mounting is not a rotation matrix";
  if (!std::isfinite(accel_scale) || accel_scale <= 0.0) return "the IMU acceleration scale must be > 0";
  return "";
}

std::string GravityCheckConfig::validate() const {
  std::ostringstream err;
  if (!std::isfinite(window_s) || window_s < 0.0 || window_s > 60.0)
    err << "gravity_check_s must be in [0, 60] (0 disables the check), got " << window_s;
  else if (!std::isfinite(magnitude_tol) || magnitude_tol <= 0.0 || magnitude_tol >= 1.0)
    err << "gravity_tolerance must be in (0, 1), got " << magnitude_tol;
  else if (!std::isfinite(max_tilt_rad) || max_tilt_rad <= 0.0 || max_tilt_rad > M_PI)
    err << "gravity_max_tilt_rad must be in (0, pi], got " << max_tilt_rad;
  return err.str();
}

GravityCheck::GravityCheck(const GravityCheckConfig& config) : config_(config) {
  if (config_.window_s <= 0.0) verdict_ = Verdict::OK;
}

void GravityCheck::reset() {
  *this = GravityCheck(config_);
}

GravityCheck::Verdict GravityCheck::add(double t_s, const Eigen::Vector3d& raw_accel,
                                        const Eigen::Vector3d& base_accel_mps2) {
  if (verdict_ != Verdict::PENDING) return verdict_;
  if (!started_) {
    started_ = true;
    t0_s_ = t_s;
  }
  sum_raw_ += raw_accel;
  sum_base_ += base_accel_mps2;
  ++n_;
  // Decide once the samples span the window (two samples at least).
  if (n_ >= 2 && t_s - t0_s_ >= config_.window_s) {
    mean_base_ = sum_base_ / n_;
    const Eigen::Vector3d raw_mean = sum_raw_ / n_;
    const double scale = raw_mean.norm() > 0.0 ? mean_base_.norm() / raw_mean.norm() : 1.0;
    verdict_ = judge(config_, mean_base_, raw_mean, scale, t_s - t0_s_, &message_);
  }
  return verdict_;
}

GravityCheck::Verdict GravityCheck::judge(const GravityCheckConfig& config, const Eigen::Vector3d& base_mean,
                                          const Eigen::Vector3d& raw_mean, double accel_scale,
                                          double window_s, std::string* message) {
  const double g = kStandardGravity;
  const double mag = base_mean.norm();
  const double raw_mag = raw_mean.norm();
  const double tilt = mag > 0.0 ? std::acos(std::max(-1.0, std::min(1.0, base_mean.z() / mag))) : M_PI;
  std::ostringstream m;
  char head[200];
  std::snprintf(head, sizeof(head),
                "mean specific force over the first %.2f s of IMU time: %s m/s^2 in base_link (|a| = %.2f "
                "m/s^2, %.0f deg from +z); expected about 9.81 m/s^2 along +z of base_link",
                window_s, fmt(base_mean).c_str(), mag, tilt * 180.0 / M_PI);
  m << head;
  const bool mag_ok = std::fabs(mag - g) <= config.magnitude_tol * g;
  const bool in_g = accel_scale == 1.0;  // the profile says m/s^2
  if (!mag_ok) {
    if (in_g && std::fabs(raw_mag - 1.0) <= config.magnitude_tol) {
      m << ": the IMU reports acceleration in g (|a| = " << raw_mag
        << "): set imu/accel_units: g in the robot profile";
    } else if (!in_g && std::fabs(raw_mag - g) <= config.magnitude_tol * g) {
      m << ": imu/accel_units is g but the IMU reports m/s^2 (|a| = " << raw_mag
        << "): set imu/accel_units: mps2 in the robot profile";
    } else {
      m << ": neither 9.81 m/s^2 nor 1 g: check the IMU's units (imu/accel_units) and that the robot was "
           "on the ground";
    }
    *message = m.str();
    return Verdict::FAILED;
  }
  if (tilt > config.max_tilt_rad) {
    // The IMU axis gravity was measured along (in the IMU's own frame, as reported).
    int axis = 0;
    raw_mean.cwiseAbs().maxCoeff(&axis);
    const int pos = raw_mean[axis] > 0.0 ? 1 : 0;
    const bool on_axis = std::fabs(raw_mean[axis]) >= 0.9 * raw_mag;
    m << ": the IMU is mounted rotated";
    if (on_axis) {
      m << " (gravity is along " << kAxisName[pos][axis] << " of the IMU frame";
      if (pos == 0 && axis == 2) m << ": upside down";
      m << "): set imu/mounting_rpy_rad in the robot profile to the IMU's orientation in base_link, e.g. "
        << kRpyFor[pos][axis] << " maps " << kAxisName[pos][axis] << " to +z";
    } else {
      m << " (measured " << fmt(raw_mean) << " in the IMU frame): set imu/mounting_rpy_rad in the robot "
                                               "profile to the IMU's orientation in base_link";
    }
    m << ", or set imu/mounting: tf and publish base_link -> the IMU's frame on tf";
    *message = m.str();
    return Verdict::FAILED;
  }
  *message = m.str() + ": ok";
  return Verdict::OK;
}

void RateEstimator::add(double t_s) {
  if (!stamps_.empty() && !(t_s > stamps_.back())) return;
  stamps_.push_back(t_s);
  while (stamps_.size() > history_) stamps_.pop_front();
}

double RateEstimator::period_s() const {
  if (stamps_.size() < 6) return 0.0;
  std::vector<double> d;
  d.reserve(stamps_.size());
  for (std::size_t i = 1; i < stamps_.size(); ++i) d.push_back(stamps_[i] - stamps_[i - 1]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

ImuConditioner::ImuConditioner(const ImuMounting& mounting, const GravityCheckConfig& check)
    : mounting_(mounting), check_(check) {
  std::string err = mounting.validate();
  if (err.empty()) err = check.validate();
  if (!err.empty()) throw std::invalid_argument(err);
}

void ImuConditioner::setMounting(const ImuMounting& mounting) {
  const std::string err = mounting.validate();
  if (!err.empty()) throw std::invalid_argument(err);
  mounting_ = mounting;
  reset();
}

void ImuConditioner::reset() {
  check_.reset();
  held_.clear();
}

const std::vector<ImuSample>& ImuConditioner::add(double t_s, const Eigen::Vector3d& raw_accel,
                                                  const Eigen::Vector3d& raw_gyro) {
  out_.clear();
  const ImuSample s{t_s, mounting_.accel(raw_accel), mounting_.gyro(raw_gyro)};
  switch (check_.verdict()) {
    case GravityCheck::Verdict::OK:
      out_.push_back(s);
      return out_;
    case GravityCheck::Verdict::FAILED:
      return out_;
    case GravityCheck::Verdict::PENDING:
      break;
  }
  held_.push_back(s);
  const GravityCheck::Verdict v = check_.add(t_s, raw_accel, s.accel_mps2);
  if (v == GravityCheck::Verdict::OK) out_.swap(held_);
  if (v != GravityCheck::Verdict::PENDING) held_.clear();
  return out_;
}

}  // namespace badgr_drivers
