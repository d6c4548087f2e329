// badgr_drivers._cores: the detectors' ROS-free C++ cores for Python (pybind11), so that an in-process data
// generator labels with the code of the nodelets. Only what the ROS shells call is bound: the configs (read
// from a dict of the ROS parameters through Config::forEachParam, validated by Config::validate), the three
// cores, the stamp guard, the IMU conditioning and the decimation. badgr_drivers.cores documents the API.
#include <Python.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "badgr_drivers/core/bumpiness.hpp"
#include "badgr_drivers/core/config_check.hpp"
#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/core/imu_frame.hpp"
#include "badgr_drivers/core/lidar_collision.hpp"
#include "badgr_drivers/core/publish_grid.hpp"
#include "badgr_drivers/core/stamp_guard.hpp"

namespace py = pybind11;
namespace bd = badgr_drivers;
/** @brief A scan's ranges as C-contiguous float32 (other dtypes and sequences converted). */
using Float32Array = py::array_t<float, py::array::c_style | py::array::forcecast>;

namespace {

/** @brief The ROS parameter name of params into *value, as loadParam<double>: an int or a float. */
void readParam(const py::dict& params, const char* name, double* value) {
  if (!params.contains(name)) return;
  PyObject* v = py::object(params[name]).ptr();
  if (PyBool_Check(v) || !(PyFloat_Check(v) || PyIndex_Check(v)))
    throw py::type_error(std::string("parameter ") + name + " is not a number");
  *value = py::cast<double>(py::handle(v));
}

/** @brief As loadParam<int>: an integer, no float, no bool. */
void readParam(const py::dict& params, const char* name, int* value) {
  if (!params.contains(name)) return;
  PyObject* v = py::object(params[name]).ptr();
  if (PyBool_Check(v) || !PyIndex_Check(v))
    throw py::type_error(std::string("parameter ") + name + " has the wrong type");
  *value = py::cast<int>(py::handle(v));
}

/** @brief A config struct as its ROS shell reads it: known parameters over the defaults, then validated. */
template <typename Config>
Config fromDict(const py::dict& params, const char* type) {
  Config c;
  Config::forEachParam([&](const char* name, auto field) { readParam(params, name, &(c.*field)); });
  bd::requireValid(c, type);  // std::invalid_argument: ValueError
  return c;
}

template <typename Config>
py::dict toDict(const Config& c) {
  py::dict d;
  Config::forEachParam([&](const char* name, auto field) { d[name] = c.*field; });
  return d;
}

template <typename Config>
void bindConfig(py::module_& m, const char* type, const char* doc) {
  py::class_<Config> cls(m, type, doc);
  cls.def(py::init<>(), "The in-class defaults (config/detectors.yaml holds the same values).");
  Config::forEachParam([&](const char* name, auto field) { cls.def_readwrite(name, field); });
  cls.def_static(
         "from_dict", [type](const py::dict& params) { return fromDict<Config>(params, type); },
         py::arg("params"),
         "From the detector's ROS parameters (a dict; keys the shell does not read are ignored). A wrong "
         "type raises TypeError, an invalid config ValueError with validate()'s message.")
      .def("to_dict", &toDict<Config>, "The parameters as a dict (keys as from_dict reads them).")
      .def("validate", &Config::validate, "'' when valid, else the first failed check.")
      .def("__repr__",
           [type](const Config& c) { return std::string(type) + std::string(py::repr(toDict(c))); });
}

}  // namespace

PYBIND11_MODULE(_cores, m) {
  m.doc() = "The C++ cores of badgr_drivers' detectors (no ROS); see badgr_drivers.cores.";

  // ---- stamps ----
  py::enum_<bd::StampVerdict>(m, "StampVerdict", "What to do with a sample given its stamp.")
      .value("ACCEPT", bd::StampVerdict::ACCEPT)
      .value("OUT_OF_ORDER", bd::StampVerdict::OUT_OF_ORDER)
      .value("JUMP_BACK", bd::StampVerdict::JUMP_BACK)
      .value("NOT_FINITE", bd::StampVerdict::NOT_FINITE);
  m.def("admitted", &bd::admitted, py::arg("verdict"), "True for ACCEPT and JUMP_BACK (the sample entered).");
  py::class_<bd::StampGuard>(m, "StampGuard", "The newest accepted stamp of one stream [s].")
      .def(py::init<double>(), py::arg("jump_back_s") = 1.0)
      .def("check", &bd::StampGuard::check, py::arg("t_s"), py::arg("values_finite") = true)
      .def("set_jump_back", &bd::StampGuard::setJumpBack, py::arg("jump_back_s"))
      .def_property_readonly("has_stamp", &bd::StampGuard::hasStamp)
      .def_property_readonly("newest", &bd::StampGuard::newest)
      .def("reset", &bd::StampGuard::reset);

  // ---- configs ----
  bindConfig<bd::LidarCollisionConfig>(m, "LidarCollisionConfig", "Parameters of the LIDAR collision core.");
  bindConfig<bd::ImuCollisionConfig>(m, "ImuCollisionConfig", "Parameters of the IMU collision core.");
  bindConfig<bd::BumpinessConfig>(m, "BumpinessConfig", "Parameters of the bumpiness core.");

  // ---- LIDAR ----
  py::class_<bd::LidarCollisionResult>(m, "LidarCollisionResult", "Outcome of one scan.")
      .def_readonly("usable", &bd::LidarCollisionResult::usable)
      .def_readonly("collision", &bd::LidarCollisionResult::collision)
      .def_readonly("issues", &bd::LidarCollisionResult::issues)
      .def_readonly("nearest_range_m", &bd::LidarCollisionResult::nearest_range_m)
      .def_readonly("nearest_bearing_rad", &bd::LidarCollisionResult::nearest_bearing_rad)
      .def_readonly("footprint_clearance_m", &bd::LidarCollisionResult::footprint_clearance_m)
      .def_readonly("valid_beams", &bd::LidarCollisionResult::valid_beams)
      .def_readonly("no_return_beams", &bd::LidarCollisionResult::no_return_beams)
      .def_readonly("hit_beams", &bd::LidarCollisionResult::hit_beams)
      .def_readonly("largest_cluster_beams", &bd::LidarCollisionResult::largest_cluster_beams);
  for (const auto& issue : {std::make_pair("LIDAR_ISSUE_EMPTY", bd::LIDAR_ISSUE_EMPTY),
                            std::make_pair("LIDAR_ISSUE_BAD_GEOMETRY", bd::LIDAR_ISSUE_BAD_GEOMETRY),
                            std::make_pair("LIDAR_ISSUE_NO_VALID_BEAM", bd::LIDAR_ISSUE_NO_VALID_BEAM),
                            std::make_pair("LIDAR_ISSUE_NAN", bd::LIDAR_ISSUE_NAN),
                            std::make_pair("LIDAR_ISSUE_NEG_INF", bd::LIDAR_ISSUE_NEG_INF),
                            std::make_pair("LIDAR_ISSUE_ZERO", bd::LIDAR_ISSUE_ZERO),
                            std::make_pair("LIDAR_ISSUE_BELOW_MIN", bd::LIDAR_ISSUE_BELOW_MIN)})
    m.attr(issue.first) = static_cast<std::uint32_t>(issue.second);
  py::class_<bd::LidarCollision>(m, "LidarCollision", "The LIDAR collision core (not thread-safe).")
      .def(py::init<const bd::LidarCollisionConfig&>(), py::arg("config"))
      .def(
          "process",
          [](bd::LidarCollision& core, double angle_min_rad, double angle_increment_rad, double range_min_m,
             double range_max_m, const Float32Array& ranges) {
            if (ranges.ndim() != 1) throw std::invalid_argument("ranges must be one-dimensional");
            const bd::LidarScanView view(angle_min_rad, angle_increment_rad, range_min_m, range_max_m,
                                         ranges.data(), static_cast<std::size_t>(ranges.size()));
            return core.process(view);
          },
          py::arg("angle_min_rad"), py::arg("angle_increment_rad"), py::arg("range_min_m"),
          py::arg("range_max_m"), py::arg("ranges"))
      .def_property_readonly("config", &bd::LidarCollision::config, py::return_value_policy::copy)
      .def("set_config", &bd::LidarCollision::setConfig, py::arg("config"));

  // ---- IMU collision ----
  py::enum_<bd::ImuEventKind>(m, "ImuEventKind", "badgr_msgs/Collision KIND_* of the IMU detector.")
      .value("NONE", bd::ImuEventKind::NONE)
      .value("IMPACT", bd::ImuEventKind::IMPACT)
      .value("STUCK", bd::ImuEventKind::STUCK)
      .value("FLIP", bd::ImuEventKind::FLIP);
  using R = bd::ImuCollisionResult;
  py::class_<R>(m, "ImuCollisionResult", "State of the IMU collision core after its newest sample.")
      .def_readonly("valid", &R::valid)
      .def_readonly("collision", &R::collision)
      .def_readonly("kind", &R::kind)
      .def_readonly("stamp_s", &R::stamp_s)
      .def_readonly("linear_accel_mps2", &R::linear_accel_mps2)
      .def_readonly("speed_drop_mps", &R::speed_drop_mps)
      .def_readonly("angular_speed_radps", &R::angular_speed_radps)
      .def_readonly("body_speed_mps", &R::body_speed_mps)
      .def_readonly("commanded_speed_mps", &R::commanded_speed_mps)
      .def_readonly("tilt_rad", &R::tilt_rad)
      .def_readonly("impact", &R::impact)
      .def_readonly("stuck_quiet", &R::stuck_quiet)
      .def_readonly("stalled", &R::stalled)
      .def_readonly("flipped", &R::flipped)
      .def_readonly("rate_hz", &R::rate_hz)
      .def_readonly("impact_window_s", &R::impact_window_s);
  py::class_<bd::ImuCollision>(m, "ImuCollision", "The IMU collision core; feed it samples in stamp order.")
      .def(py::init<const bd::ImuCollisionConfig&>(), py::arg("config"))
      .def("add_imu", &bd::ImuCollision::addImu, py::arg("t_s"), py::arg("accel_mps2"), py::arg("gyro_radps"))
      .def("add_command", &bd::ImuCollision::addCommand, py::arg("t_s"), py::arg("linear_mps"))
      .def("add_odometry", &bd::ImuCollision::addOdometry, py::arg("t_s"), py::arg("linear_mps"))
      .def_property_readonly("result", &bd::ImuCollision::result, py::return_value_policy::copy)
      .def_property_readonly("config", &bd::ImuCollision::config, py::return_value_policy::copy)
      .def("set_config", &bd::ImuCollision::setConfig, py::arg("config"))
      .def("reset", &bd::ImuCollision::reset);

  // ---- bumpiness ----
  using B = bd::BumpinessResult;
  py::class_<B>(m, "BumpinessResult", "Label of the window ending at the newest sample.")
      .def_readonly("bumpy", &B::bumpy)
      .def_readonly("angular_speed_radps", &B::angular_speed_radps)
      .def_readonly("samples", &B::samples)
      .def_readonly("required_samples", &B::required_samples)
      .def_readonly("rate_hz", &B::rate_hz)
      .def_readonly("rate_limited", &B::rate_limited)
      .def_readonly("newest_stamp_s", &B::newest_stamp_s);
  py::class_<bd::Bumpiness>(m, "Bumpiness", "The bumpiness core (sliding window).")
      .def(py::init<const bd::BumpinessConfig&>(), py::arg("config"))
      .def("add_sample", &bd::Bumpiness::addSample, py::arg("t_s"), py::arg("wx_radps"), py::arg("wy_radps"))
      .def("result", &bd::Bumpiness::result)
      .def_property_readonly("config", &bd::Bumpiness::config, py::return_value_policy::copy)
      .def("set_config", &bd::Bumpiness::setConfig, py::arg("config"));

  // ---- IMU conditioning ----
  m.attr("STANDARD_GRAVITY") = bd::kStandardGravity;
  m.def(
      "accel_scale_of",
      [](const std::string& units) {
        double scale = 1.0;
        if (!bd::accelScaleOf(units, &scale))
          throw std::invalid_argument("imu/accel_units must be 'mps2' or 'g', got '" + units + "'");
        return scale;
      },
      py::arg("units"), "The scale of the profile's imu/accel_units ('mps2' 1, 'g' 9.80665).");
  py::class_<bd::ImuMounting>(m, "ImuMounting", "The IMU's mounting (v_base = rotation * v_imu), units.")
      .def(py::init<>())
      .def_static("from_rpy", &bd::ImuMounting::fromRpy, py::arg("roll_rad"), py::arg("pitch_rad"),
                  py::arg("yaw_rad"), py::arg("accel_scale") = 1.0)
      .def_readwrite("rotation", &bd::ImuMounting::rotation)
      .def_readwrite("accel_scale", &bd::ImuMounting::accel_scale)
      .def("validate", &bd::ImuMounting::validate);
  py::class_<bd::GravityCheckConfig>(m, "GravityCheckConfig", "Parameters of the start-up gravity check.")
      .def(py::init<>())
      .def_readwrite("window_s", &bd::GravityCheckConfig::window_s)
      .def_readwrite("magnitude_tol", &bd::GravityCheckConfig::magnitude_tol)
      .def_readwrite("max_tilt_rad", &bd::GravityCheckConfig::max_tilt_rad)
      .def("validate", &bd::GravityCheckConfig::validate);
  py::enum_<bd::GravityCheck::Verdict>(m, "GravityVerdict", "The gravity check's verdict.")
      .value("PENDING", bd::GravityCheck::Verdict::PENDING)
      .value("OK", bd::GravityCheck::Verdict::OK)
      .value("FAILED", bd::GravityCheck::Verdict::FAILED);
  py::class_<bd::ImuSample>(m, "ImuSample", "One conditioned IMU sample in base_link, SI units.")
      .def_readonly("t_s", &bd::ImuSample::t_s)
      .def_readonly("accel_mps2", &bd::ImuSample::accel_mps2)
      .def_readonly("gyro_radps", &bd::ImuSample::gyro_radps);
  py::class_<bd::ImuConditioner>(m, "ImuConditioner", "Mounting, units, gravity check (IMU shells).")
      .def(py::init<const bd::ImuMounting&, const bd::GravityCheckConfig&>(), py::arg("mounting"),
           py::arg("check"))
      .def(
          "add",
          [](bd::ImuConditioner& c, double t_s, const Eigen::Vector3d& raw_accel,
             const Eigen::Vector3d& raw_gyro) {
            return std::vector<bd::ImuSample>(c.add(t_s, raw_accel, raw_gyro));
          },
          py::arg("t_s"), py::arg("raw_accel"), py::arg("raw_gyro"))
      .def_property_readonly("verdict", &bd::ImuConditioner::verdict)
      .def_property_readonly("message", &bd::ImuConditioner::message)
      .def("reset", &bd::ImuConditioner::reset);

  // ---- decimation ----
  py::class_<bd::PublishGrid>(m, "PublishGrid", "When a stream publishes, at rate_hz of sample time.")
      .def(py::init([](double rate_hz) {
             const std::string err = bd::PublishGrid::rateError(rate_hz);
             if (!err.empty()) throw std::invalid_argument(err);
             return bd::PublishGrid(rate_hz);
           }),
           py::arg("rate_hz") = 20.0)
      .def("due", &bd::PublishGrid::due, py::arg("t_s"))
      .def("reset", &bd::PublishGrid::reset)
      .def_property_readonly("period", &bd::PublishGrid::period);
  py::class_<bd::SeverestSince>(m, "SeverestSince", "The most severe IMU state since the last message.")
      .def(py::init<>())
      .def("offer", &bd::SeverestSince::offer, py::arg("result"))
      .def("take", &bd::SeverestSince::take, py::arg("latest"))
      .def("reset", &bd::SeverestSince::reset);
}
