/**
 * @file ros_util.hpp
 * @brief Shared helpers of the ROS shells: once-per-cause warnings and typed parameter loading.
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_ROS_UTIL_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_ROS_UTIL_HPP_

#include <ros/ros.h>

#include <cmath>
#include <exception>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

namespace badgr_drivers {

/** @brief Logs a warning the first time each cause occurs (per instance) and counts the rest silently. */
class WarnOnce {
 public:
  explicit WarnOnce(std::string name) : name_(std::move(name)) {}

  /** @brief Warn about cause (a short key) unless it has been warned about before. */
  void warn(const std::string& cause, const std::string& text) {
    std::size_t& n = counts_[cause];
    if (n++ == 0)
      ROS_WARN("[%s] %s (logged once; later occurrences of '%s' are counted silently)", name_.c_str(),
               text.c_str(), cause.c_str());
  }
  /** @brief How often cause occurred. */
  std::size_t count(const std::string& cause) const {
    const auto it = counts_.find(cause);
    return it == counts_.end() ? 0 : it->second;
  }

 private:
  std::string name_;
  std::map<std::string, std::size_t> counts_;
};

/**
 * @brief Read parameter name into value if it is set; keep the default if not.
 * @throws std::invalid_argument if it is set with a type that does not convert to T.
 */
template <typename T>
void loadParam(const ros::NodeHandle& pnh, const std::string& name, T* value) {
  if (!pnh.hasParam(name)) return;
  T v;
  if (!pnh.getParam(name, v))
    throw std::invalid_argument("parameter " + pnh.resolveName(name) + " has the wrong type");
  *value = v;
}

/** @brief double parameters may be given as integers in YAML ("1" instead of "1.0"). */
template <>
inline void loadParam<double>(const ros::NodeHandle& pnh, const std::string& name, double* value) {
  if (!pnh.hasParam(name)) return;
  double d;
  int i;
  if (pnh.getParam(name, d))
    *value = d;
  else if (pnh.getParam(name, i))
    *value = i;
  else
    throw std::invalid_argument("parameter " + pnh.resolveName(name) + " is not a number");
}

/** @brief Topic name from the private parameter name (the robot profile's topics/NAME), or the default. */
inline std::string topicParam(const ros::NodeHandle& pnh, const std::string& name,
                              const std::string& fallback) {
  std::string t = fallback;
  loadParam(pnh, name, &t);
  if (t.empty()) throw std::invalid_argument(pnh.resolveName(name) + " must not be empty");
  return t;
}

/** @brief config if its validate() passes; else throws std::invalid_argument naming the node. */
template <typename Config>
Config validated(const ros::NodeHandle& pnh, const Config& config) {
  const std::string err = config.validate();
  if (!err.empty()) throw std::invalid_argument(pnh.getNamespace() + ": " + err);
  return config;
}

/** @brief Config::forEachParam's parameters of pnh read into the defaults, validated (see validated()). */
template <typename Config>
Config readParams(const ros::NodeHandle& pnh) {
  Config c;
  Config::forEachParam([&](const char* name, auto field) { loadParam(pnh, name, &(c.*field)); });
  return validated(pnh, c);
}

/**
 * @brief main() of a standalone node: constructs Node(nh, private nh) and spins; a constructor that throws
 * (bad parameters) logs the reason and returns exit status 1.
 */
template <typename Node>
int runNode(int argc, char** argv, const std::string& name) {
  ros::init(argc, argv, name);
  try {
    Node node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("refusing to start: %s", e.what());
    // Debian's rosconsole (log4cxx) writes asynchronously and may lose the line at exit: say it directly too.
    std::cerr << "refusing to start: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_ROS_UTIL_HPP_
