/**
 * @file imu_input.hpp
 * @brief ROS side of the IMU conditioning shared by the two IMU detectors: reads the robot profile's imu
 *        parameters (the imu namespace), finds the mounting (profile roll/pitch/yaw or tf2, REP 145) and
 *        runs ImuConditioner.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_INPUT_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_INPUT_HPP_

#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "badgr_drivers/core/imu_frame.hpp"
#include "badgr_drivers/ros_util.hpp"

namespace badgr_drivers {

/** @brief Private parameters imu/mounting, imu/mounting_rpy_rad, imu/accel_units, imu/gravity_check_s. */
class ImuInput {
 public:
  /** @throws std::invalid_argument on a bad parameter (named). */
  ImuInput(const ros::NodeHandle& pnh, WarnOnce* warn)
      : conditioner_(readMounting(pnh), readCheck(pnh)), warn_(warn) {
    ns_ = pnh.getNamespace();
    loadParam(pnh, "imu/mounting", &source_);
    loadParam(pnh, "base_frame", &base_frame_);
    if (source_ != "rpy" && source_ != "tf")
      throw std::invalid_argument(pnh.resolveName("imu/mounting") +
                                  " must be 'rpy' (imu/mounting_rpy_rad) or 'tf', got '" + source_ + "'");
    if (source_ == "tf") {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    }
  }

  /** @brief Conditioned samples ready for the detector (see ImuConditioner::add); logs a refusal once. */
  const std::vector<ImuSample>& add(const sensor_msgs::Imu& msg) {
    static const std::vector<ImuSample> kNone;
    if (tf_buffer_ && !have_tf_ && !lookup(msg.header.frame_id)) return kNone;
    const Eigen::Vector3d a(msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z);
    const Eigen::Vector3d w(msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z);
    const std::vector<ImuSample>& out = conditioner_.add(msg.header.stamp.toSec(), a, w);
    if (conditioner_.verdict() == GravityCheck::Verdict::FAILED && !refused_) {
      refused_ = true;
      ROS_ERROR("[%s] refusing to label: IMU gravity check failed: %s. No events are published from this "
                "IMU.",
                ns_.c_str(), conditioner_.message().c_str());
    } else if (conditioner_.verdict() == GravityCheck::Verdict::OK && !passed_) {
      passed_ = true;
      ROS_INFO("[%s] IMU gravity check: %s", ns_.c_str(), conditioner_.message().c_str());
    }
    return out;
  }
  bool refused() const { return refused_; }
  void reset() { conditioner_.reset(); }
  /** @brief One line for the start-up log. */
  std::string describe() const {
    if (source_ == "tf") return "IMU mounting from tf (" + base_frame_ + " <- the IMU's frame)";
    const Eigen::Vector3d rpy = rpy_;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "IMU mounting rpy [%.4f, %.4f, %.4f] rad, acceleration in %s", rpy.x(),
                  rpy.y(), rpy.z(), conditioner_.mounting().accel_scale == 1.0 ? "m/s^2" : "g");
    return buf;
  }

 private:
  static double readScale(const ros::NodeHandle& pnh) {
    std::string units = "mps2";
    loadParam(pnh, "imu/accel_units", &units);
    double scale = 1.0;
    if (accelScaleOf(units, &scale)) return scale;
    throw std::invalid_argument(pnh.resolveName("imu/accel_units") + " must be 'mps2' or 'g', got '" + units +
                                "'");
  }
  ImuMounting readMounting(const ros::NodeHandle& pnh) {
    std::vector<double> rpy{0.0, 0.0, 0.0};
    if (pnh.hasParam("imu/mounting_rpy_rad")) {
      XmlRpc::XmlRpcValue v;
      pnh.getParam("imu/mounting_rpy_rad", v);
      if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3)
        throw std::invalid_argument(pnh.resolveName("imu/mounting_rpy_rad") +
                                    " must be a list [roll, pitch, yaw] in rad");
      for (int i = 0; i < 3; ++i) {
        if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble)
          rpy[i] = static_cast<double>(v[i]);
        else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt)
          rpy[i] = static_cast<int>(v[i]);
        else
          throw std::invalid_argument(pnh.resolveName("imu/mounting_rpy_rad") +
                                      " must hold three numbers [rad]");
      }
    }
    rpy_ = Eigen::Vector3d(rpy[0], rpy[1], rpy[2]);
    return ImuMounting::fromRpy(rpy[0], rpy[1], rpy[2], readScale(pnh));
  }
  static GravityCheckConfig readCheck(const ros::NodeHandle& pnh) {
    GravityCheckConfig c;
    loadParam(pnh, "imu/gravity_check_s", &c.window_s);
    const std::string err = c.validate();
    if (!err.empty()) throw std::invalid_argument(pnh.getNamespace() + ": imu/" + err);
    return c;
  }
  bool lookup(const std::string& frame) {
    if (frame.empty()) {
      warn_->warn("imu_frame", "imu/mounting is tf but the IMU messages have no frame_id: samples dropped");
      return false;
    }
    try {
      const geometry_msgs::TransformStamped tf =
          tf_buffer_->lookupTransform(base_frame_, frame, ros::Time(0));
      const auto& q = tf.transform.rotation;
      ImuMounting m;
      m.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
      m.accel_scale = conditioner_.mounting().accel_scale;
      conditioner_.setMounting(m);
      have_tf_ = true;
      ROS_INFO("[%s] IMU mounting from tf %s <- %s: quaternion (%.4f, %.4f, %.4f, %.4f)", ns_.c_str(),
               base_frame_.c_str(), frame.c_str(), q.x, q.y, q.z, q.w);
      return true;
    } catch (const tf2::TransformException& e) {
      warn_->warn("imu_tf", "no tf " + base_frame_ + " <- " + frame + " yet (" + e.what() +
                                "): IMU samples dropped until it is published");
      return false;
    }
  }

  Eigen::Vector3d rpy_ = Eigen::Vector3d::Zero();
  ImuConditioner conditioner_;
  WarnOnce* warn_;
  std::string ns_, source_ = "rpy", base_frame_ = "base_link";
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  bool have_tf_ = false, refused_ = false, passed_ = false;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_IMU_INPUT_HPP_
