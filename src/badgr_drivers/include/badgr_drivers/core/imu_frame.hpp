/**
 * @file imu_frame.hpp
 * @brief ROS-free IMU input conditioning: mounting (IMU frame -> base_link, REP 145) and units, the start-up
 *        gravity check, and the measured sample rate.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_FRAME_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_FRAME_HPP_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <string>
#include <vector>

namespace badgr_drivers {

/** @brief Standard gravity [m/s^2]: the scale of an IMU that reports acceleration in g. */
constexpr double kStandardGravity = 9.80665;

/** @brief *scale of the robot profile's imu/accel_units: "mps2" 1, "g" kStandardGravity; false otherwise. */
inline bool accelScaleOf(const std::string& units, double* scale) {
  if (units != "mps2" && units != "g") return false;
  *scale = units == "g" ? kStandardGravity : 1.0;
  return true;
}

/** @brief How an IMU is mounted on the robot and what units it reports. */
struct ImuMounting {
  /// Rotation of the IMU frame in base_link: v_base = rotation * v_imu (from roll, pitch, yaw, or tf).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double accel_scale = 1.0;  ///< multiplies linear_acceleration into m/s^2 (1: m/s^2, 9.80665: g)

  /** @brief From fixed-axis roll, pitch, yaw [rad] (REP 103: R = Rz(yaw) Ry(pitch) Rx(roll)). */
  static ImuMounting fromRpy(double roll_rad, double pitch_rad, double yaw_rad, double accel_scale = 1.0);
  /** @brief Acceleration in the IMU frame and its units -> specific force in base_link [m/s^2]. */
  Eigen::Vector3d accel(const Eigen::Vector3d& raw) const { return rotation * (accel_scale * raw); }
  /** @brief Angular velocity in the IMU frame [rad/s] -> base_link [rad/s]. */
  Eigen::Vector3d gyro(const Eigen::Vector3d& raw) const { return rotation * raw; }
  /** @brief "" or why the mounting cannot be used (not a rotation, bad scale). */
  std::string validate() const;
};

/** @brief Parameters of the start-up gravity check. */
struct GravityCheckConfig {
  double window_s = 1.0;          ///< IMU time averaged at start (0 disables the check)
  double magnitude_tol = 0.2;     ///< accepted |mean| within 9.81 * (1 +- tol)
  double max_tilt_rad = 0.6;      ///< accepted angle between the mean and +z of base_link (34 deg slopes)
  std::string validate() const;
};

/**
 * @brief Checks that the mean specific force over the first window_s of IMU time, in base_link, is about
 *        9.81 m/s^2 along +z (a robot at rest or driving: its own accelerations average out).
 *
 * Feed every sample after the mounting is applied. The verdict is PENDING until window_s of samples have
 * arrived, then OK or FAILED for good; message() says what was measured and which setting to change.
 */
class GravityCheck {
 public:
  enum class Verdict { PENDING, OK, FAILED };

  explicit GravityCheck(const GravityCheckConfig& config = GravityCheckConfig());
  /** @brief Add one sample: raw IMU-frame acceleration (for the advice) and the mounted, scaled one. */
  Verdict add(double t_s, const Eigen::Vector3d& raw_accel, const Eigen::Vector3d& base_accel_mps2);
  Verdict verdict() const { return verdict_; }
  /** @brief What was measured, and on failure which setting to change. */
  const std::string& message() const { return message_; }
  /** @brief Mean base_link specific force of the check window [m/s^2] (valid once not PENDING). */
  const Eigen::Vector3d& mean() const { return mean_base_; }
  void reset();

  /**
   * @brief The verdict of a mean specific force: base (mounted, scaled) and raw (IMU frame, as reported);
   *        accel_scale tells whether the units are already g. Fills *message.
   */
  static Verdict judge(const GravityCheckConfig& config, const Eigen::Vector3d& base_mean,
                       const Eigen::Vector3d& raw_mean, double accel_scale, double window_s,
                       std::string* message);

 private:
  GravityCheckConfig config_;
  Verdict verdict_ = Verdict::PENDING;
  std::string message_;
  bool started_ = false;
  double t0_s_ = 0.0;
  int n_ = 0;
  Eigen::Vector3d sum_raw_ = Eigen::Vector3d::Zero(), sum_base_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_base_ = Eigen::Vector3d::Zero();
};

/** @brief Sample rate from the median spacing of the recent stamps (robust to gaps and bursts). */
class RateEstimator {
 public:
  explicit RateEstimator(std::size_t history = 21) : history_(history) {}
  /** @brief Add a stamp [s] (increasing). */
  void add(double t_s);
  /** @brief Median sample period [s]; 0 until 5 spacings are known. */
  double period_s() const;
  /** @brief 1 / period_s(), 0 when unknown. */
  double rate_hz() const {
    const double p = period_s();
    return p > 0.0 ? 1.0 / p : 0.0;
  }
  void reset() { stamps_.clear(); }

 private:
  std::size_t history_;
  std::deque<double> stamps_;
};

/** @brief One IMU sample in base_link, SI units. */
struct ImuSample {
  double t_s;
  Eigen::Vector3d accel_mps2;
  Eigen::Vector3d gyro_radps;
};

/**
 * @brief Applies the mounting and units to each raw sample and holds the samples back until the gravity
 *        check has passed; then releases them in order (nothing is lost, nothing is labelled on a failed
 *        check).
 */
class ImuConditioner {
 public:
  /** @throws std::invalid_argument on an invalid mounting or check config. */
  ImuConditioner(const ImuMounting& mounting, const GravityCheckConfig& check);
  /**
   * @brief Add a raw sample (IMU frame, its units). Returns the samples ready for the detectors: none while
   *        the check is pending or failed, the whole held-back window when it passes, then each sample.
   */
  const std::vector<ImuSample>& add(double t_s, const Eigen::Vector3d& raw_accel,
                                    const Eigen::Vector3d& raw_gyro);
  GravityCheck::Verdict verdict() const { return check_.verdict(); }
  const std::string& message() const { return check_.message(); }
  const ImuMounting& mounting() const { return mounting_; }
  /** @brief Replace the mounting (tf found it); restarts the check. */
  void setMounting(const ImuMounting& mounting);
  /** @brief Restart the check and drop held samples (clock jumped back). */
  void reset();

 private:
  ImuMounting mounting_;
  GravityCheck check_;
  std::vector<ImuSample> held_, out_;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_IMU_FRAME_HPP_
