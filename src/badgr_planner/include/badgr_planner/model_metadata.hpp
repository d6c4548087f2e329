/**
 * @brief model.json: what a shipped model was trained for; the planner refuses a mismatch.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MODEL_METADATA_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MODEL_METADATA_HPP_

#include <array>
#include <string>
#include <vector>

namespace badgr_planner {

struct ModelMetadata {
  std::string format;                     ///< must be "badgr-model"
  int version = 0;                        ///< must be 1
  int image_height = 0;                   ///< [px]
  int image_width = 0;                    ///< [px]
  int image_channels = 0;                 ///< must be 3
  std::string image_encoding;             ///< must be "rgb8"
  int horizon = 0;                        ///< H [-]
  double dt_s = 0.0;                      ///< [s]
  std::vector<std::string> action_names;  ///< must be ["linear", "angular"]
  std::array<double, 2> action_low{{0.0, 0.0}};
  std::array<double, 2> action_high{{0.0, 0.0}};
  std::vector<std::string> outputs;  ///< must be ["collision_prob", "bumpy_prob", "position"]
  std::string torch_version;
  std::string dataset_manifest_sha256;  ///< empty when null
  /// The camera the model was trained on (model.json "camera": {"model", "fov_deg"}): "pinhole" or
  /// "fisheye"; "pinhole" without the field (every model made before it, models/default included).
  std::string camera_model = "pinhole";
  double camera_fov_deg = 0.0;  ///< across the image width [deg]; 0 when model.json does not say

  /// Reads and checks the fixed fields; throws std::runtime_error naming the file and the field.
  static ModelMetadata load(const std::string& path);
  /// Path of model.json for a model.pt path (the file beside it, whatever the .pt is called).
  static std::string pathFor(const std::string& model_path);
  /// model.json of a model.pt that exists; throws std::runtime_error naming the missing file or bad field.
  static ModelMetadata forModel(const std::string& model_path);
};

/// What the planner is configured for; a model must match it. No defaults: filled from the planner's
/// settings, or from the model's own metadata (of()) by the tools that take the model as it is.
struct ModelExpectation {
  int image_height = 0;  ///< [px]
  int image_width = 0;   ///< [px]
  int horizon = 0;       ///< H [-]
  double dt_s = 0.0;     ///< [s]
  std::array<double, 2> action_low{{0.0, 0.0}};   ///< (m/s, rad/s)
  std::array<double, 2> action_high{{0.0, 0.0}};  ///< (m/s, rad/s)

  /// The contract of meta itself: image size, H, dt and action limits.
  static ModelExpectation of(const ModelMetadata& meta);
};

/// The camera model a sensor_msgs/CameraInfo distortion_model describes: "equidistant" -> "fisheye",
/// "plumb_bob" / "rational_polynomial" -> "pinhole"; "" when it says nothing about the lens (empty, other).
std::string cameraOfDistortionModel(const std::string& distortion_model);

/// Empty if a camera whose CameraInfo says distortion_model can feed the model of meta (the same camera
/// model, or a distortion model that says nothing about the lens); else the one-line error naming the
/// model's camera (and model.json at path) and the camera's.
std::string cameraMismatch(const ModelMetadata& meta, const std::string& path,
                           const std::string& distortion_model);

/// Throws std::runtime_error listing every field of meta that disagrees with want.
void checkMetadata(const ModelMetadata& meta, const ModelExpectation& want, const std::string& path);

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MODEL_METADATA_HPP_
