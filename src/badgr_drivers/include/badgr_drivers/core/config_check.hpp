/**
 * @file config_check.hpp
 * @brief ROS-free validation of the detectors' config structs: checks in order, the first failure named
 *        ("window_s must be in (0, 60], got 0"). The one copy of that pattern (Bumpiness, ImuCollision and
 *        LidarCollision configs).
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_CONFIG_CHECK_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_CONFIG_CHECK_HPP_

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace badgr_drivers {

/** @brief Collects the first failed check of a config; later checks are skipped. */
class ConfigCheck {
 public:
  /** @brief value finite and in [lo, hi]; else "name must be <range>, got value" (range: "in [0, 5]"). */
  ConfigCheck& in(const char* name, double value, double lo, double hi, const char* range) {
    return that(std::isfinite(value) && value >= lo && value <= hi, name, value, range);
  }
  /** @brief value finite and in (lo, hi]. */
  ConfigCheck& above(const char* name, double value, double lo, double hi, const char* range) {
    return that(std::isfinite(value) && value > lo && value <= hi, name, value, range);
  }
  /** @brief An integer value in [lo, hi]. */
  ConfigCheck& count(const char* name, int value, int lo, int hi, const char* range) {
    return that(value >= lo && value <= hi, name, value, range);
  }
  /** @brief Any other condition, with its whole message. */
  ConfigCheck& require(bool ok, const std::string& message) {
    if (error_.empty() && !ok) error_ = message;
    return *this;
  }
  /** @brief The first failure, empty if every check passed. */
  const std::string& error() const { return error_; }

 private:
  template <typename T>
  ConfigCheck& that(bool ok, const char* name, T value, const char* range) {
    if (!error_.empty() || ok) return *this;
    std::ostringstream err;
    err << name << " must be " << range << ", got " << value;
    error_ = err.str();
    return *this;
  }
  std::string error_;
};

/** @brief Throws std::invalid_argument("<type>: <first failure>") unless config.validate() is empty. */
template <typename Config>
void requireValid(const Config& config, const char* type) {
  const std::string err = config.validate();
  if (!err.empty()) throw std::invalid_argument(std::string(type) + ": " + err);
}

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_CONFIG_CHECK_HPP_
