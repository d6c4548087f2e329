#include "badgr_planner/model_metadata.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace badgr_planner {
namespace pt = boost::property_tree;

namespace {
template <typename T>
T required(const pt::ptree& tree, const std::string& key, const std::string& path) {
  const auto v = tree.get_optional<T>(key);
  if (!v) throw std::runtime_error("model metadata " + path + ": missing or malformed field '" + key + "'");
  return *v;
}

std::vector<std::string> stringList(const pt::ptree& tree, const std::string& key, const std::string& path) {
  const auto child = tree.get_child_optional(key);
  if (!child) throw std::runtime_error("model metadata " + path + ": missing field '" + key + "'");
  std::vector<std::string> out;
  for (const auto& kv : *child) out.push_back(kv.second.get_value<std::string>());
  return out;
}

std::array<double, 2> pair(const pt::ptree& tree, const std::string& key, const std::string& path) {
  const auto list = stringList(tree, key, path);
  if (list.size() != 2)
    throw std::runtime_error("model metadata " + path + ": '" + key + "' must have 2 entries");
  std::array<double, 2> out{};
  for (int i = 0; i < 2; ++i) {
    try {
      out[i] = std::stod(list[i]);
    } catch (const std::exception&) {
      throw std::runtime_error("model metadata " + path + ": '" + key + "' entries must be numbers");
    }
  }
  return out;
}
}  // namespace

ModelMetadata ModelMetadata::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("model metadata " + path + " cannot be opened (missing model.json?)");
  pt::ptree tree;
  try {
    pt::read_json(in, tree);
  } catch (const pt::json_parser_error& e) {
    throw std::runtime_error("model metadata " + path + " is not valid JSON: " + e.what());
  }
  ModelMetadata m;
  m.format = required<std::string>(tree, "format", path);
  if (m.format != "badgr-model")
    throw std::runtime_error("model metadata " + path + ": format is '" + m.format +
                             "', expected 'badgr-model'");
  m.version = required<int>(tree, "version", path);
  if (m.version != 1)
    throw std::runtime_error("model metadata " + path + ": version " + std::to_string(m.version) +
                             " unsupported (1)");
  m.image_height = required<int>(tree, "image_height", path);
  m.image_width = required<int>(tree, "image_width", path);
  m.image_channels = required<int>(tree, "image_channels", path);
  m.image_encoding = required<std::string>(tree, "image_encoding", path);
  m.horizon = required<int>(tree, "horizon", path);
  m.dt_s = required<double>(tree, "dt", path);
  m.action_names = stringList(tree, "action_names", path);
  m.action_low = pair(tree, "action_low", path);
  m.action_high = pair(tree, "action_high", path);
  m.outputs = stringList(tree, "outputs", path);
  m.torch_version = tree.get<std::string>("torch_version", "");
  m.dataset_manifest_sha256 = tree.get<std::string>("dataset_manifest_sha256", "");
  if (m.dataset_manifest_sha256 == "null") m.dataset_manifest_sha256.clear();
  const auto camera = tree.get_child_optional("camera");
  if (camera && !(camera->empty() && camera->data() == "null")) {  // null: as absent, pinhole
    m.camera_model = required<std::string>(*camera, "model", path + " camera");
    if (m.camera_model != "pinhole" && m.camera_model != "fisheye")
      throw std::runtime_error("model metadata " + path + ": camera model is '" + m.camera_model +
                               "', expected 'pinhole' or 'fisheye'");
    m.camera_fov_deg = camera->get<double>("fov_deg", 0.0);
  }
  if (m.image_channels != 3 || m.image_encoding != "rgb8")
    throw std::runtime_error("model metadata " + path + ": image must be 3-channel rgb8");
  if (m.action_names != std::vector<std::string>{"linear", "angular"})
    throw std::runtime_error("model metadata " + path + ": action_names must be [\"linear\", \"angular\"]");
  if (m.outputs != std::vector<std::string>{"collision_prob", "bumpy_prob", "position"})
    throw std::runtime_error("model metadata " + path +
                             ": outputs must be [\"collision_prob\", \"bumpy_prob\", \"position\"]");
  return m;
}

std::string ModelMetadata::pathFor(const std::string& model_path) {
  const auto slash = model_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : model_path.substr(0, slash);
  return dir + "/model.json";
}

ModelMetadata ModelMetadata::forModel(const std::string& model_path) {
  if (model_path.empty()) throw std::runtime_error("no model path given (parameter 'model')");
  if (!std::ifstream(model_path).good())
    throw std::runtime_error("model file " + model_path + " does not exist or cannot be read");
  return load(pathFor(model_path));
}

ModelExpectation ModelExpectation::of(const ModelMetadata& meta) {
  ModelExpectation e;
  e.image_height = meta.image_height;
  e.image_width = meta.image_width;
  e.horizon = meta.horizon;
  e.dt_s = meta.dt_s;
  e.action_low = meta.action_low;
  e.action_high = meta.action_high;
  return e;
}

std::string cameraOfDistortionModel(const std::string& distortion_model) {
  if (distortion_model == "equidistant") return "fisheye";
  if (distortion_model == "plumb_bob" || distortion_model == "rational_polynomial") return "pinhole";
  return "";
}

std::string cameraMismatch(const ModelMetadata& meta, const std::string& path,
                           const std::string& distortion_model) {
  const std::string camera = cameraOfDistortionModel(distortion_model);
  if (camera.empty() || camera == meta.camera_model) return "";
  std::ostringstream err;
  err << "the model was trained on a " << meta.camera_model << " camera";
  if (meta.camera_fov_deg > 0.0) err << " (" << meta.camera_fov_deg << " deg)";
  err << " (" << path << "), but camera/camera_info says distortion_model '" << distortion_model << "' ("
      << camera << "): refusing to drive; run the " << meta.camera_model
      << " camera (sim: camera_model:=" << meta.camera_model << ") or a model trained on " << camera
      << " images";
  return err.str();
}

void checkMetadata(const ModelMetadata& meta, const ModelExpectation& want, const std::string& path) {
  std::ostringstream err;
  auto close = [](double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); };
  if (meta.image_height != want.image_height || meta.image_width != want.image_width)
    err << " image " << meta.image_height << "x" << meta.image_width << " (planner expects "
        << want.image_height << "x" << want.image_width << ");";
  if (meta.horizon != want.horizon)
    err << " horizon " << meta.horizon << " (planner " << want.horizon << ");";
  if (!close(meta.dt_s, want.dt_s)) err << " dt " << meta.dt_s << " s (planner " << want.dt_s << " s);";
  for (int d = 0; d < 2; ++d)
    if (!close(meta.action_low[d], want.action_low[d]) || !close(meta.action_high[d], want.action_high[d]))
      err << " action " << meta.action_names[d] << " limits [" << meta.action_low[d] << ", "
          << meta.action_high[d] << "] (planner [" << want.action_low[d] << ", " << want.action_high[d]
          << "]);";
  const std::string msg = err.str();
  if (!msg.empty())
    throw std::runtime_error("model " + path + " does not match the planner's settings:" + msg);
}

}  // namespace badgr_planner
