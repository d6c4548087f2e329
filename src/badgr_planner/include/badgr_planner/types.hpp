/**
 * @file types.hpp
 * @brief Shared array types of the planner core (ROS-free).
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TYPES_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TYPES_HPP_

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace badgr_planner {

/// Number of action dimensions: 0 = linear velocity [m/s], 1 = angular velocity [rad/s].
constexpr int kActionDim = 2;
constexpr int kLinear = 0;
constexpr int kAngular = 1;

/// Row-major float matrix: its memory has the layout of a C-contiguous torch tensor.
using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/**
 * @brief N action sequences of H steps: row n holds (linear_0, angular_0, linear_1, ...), i.e. the
 * memory of a float32 tensor [N, H, 2] in physical units (m/s, rad/s).
 */
using ActionBatch = RowMatrixXf;

/// One action sequence, H x 2 (row h = (linear [m/s], angular [rad/s]) of step h).
using ActionSequence = Eigen::Matrix<float, Eigen::Dynamic, kActionDim, Eigen::RowMajor>;

/**
 * @brief What a model predicts for N action sequences over H future steps t+1..t+H.
 * Step h is the state after executing actions 0..h.
 */
struct Predictions {
  RowMatrixXf collision;  ///< N x H collision probability [-]
  RowMatrixXf bumpy;      ///< N x H bumpiness probability [-]
  RowMatrixXf position;   ///< N x 2H: (x_0, y_0, x_1, ...) in the robot frame at plan time [m]

  /// Allocates (without initialising) the arrays for n sequences of h steps.
  void resize(int n, int h) {
    collision.resize(n, h);
    bumpy.resize(n, h);
    position.resize(n, 2 * h);
  }
  int samples() const { return static_cast<int>(collision.rows()); }
  int horizon() const { return static_cast<int>(collision.cols()); }
};

/// The sensor data a model may use for one planning step.
struct Observation {
  /// rgb8 image, row-major H x W x 3 (the model's size); may be empty for models without a camera.
  const std::uint8_t* image = nullptr;
  int image_height = 0;  ///< [px]
  int image_width = 0;   ///< [px]
  /// LIDAR returns as points (x forward, y left) in base_link at plan time [m]; LIDAR model only.
  std::vector<Eigen::Vector2f> scan_points;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_TYPES_HPP_
