/**
 * @brief Staleness watchdog: each input has a maximum age; the planner stops while any is stale.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_WATCHDOG_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_WATCHDOG_HPP_

#include <map>
#include <string>
#include <vector>

namespace badgr_planner {

class Watchdog {
 public:
  /// Registers an input with its maximum age [s] (> 0); throws std::invalid_argument otherwise.
  void addInput(const std::string& name, double max_age_s);
  /// Records the stamp [s] of the newest message of that input (unknown names throw).
  void stamp(const std::string& name, double stamp_s);
  /**
   * @brief Inputs that were never received or whose newest stamp is older than max age at now_s.
   * A stamp more than max age in the future also counts as stale (clock jump or bad stamps).
   */
  std::vector<std::string> stale(double now_s) const;
  /// Human-readable summary of stale(now_s), e.g. "camera (never received), gps (age 1.20 s > 1.00 s)".
  std::string describe(double now_s) const;
  /// Forgets all stamps (e.g. after a sim reset moved the clock back).
  void clear();

 private:
  struct Input {
    double max_age_s = 0.0;
    double last_s = 0.0;
    bool seen = false;
  };
  std::map<std::string, Input> inputs_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_WATCHDOG_HPP_
