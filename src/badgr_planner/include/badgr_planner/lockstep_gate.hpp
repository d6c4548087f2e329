/**
 * @brief Lockstep gate (ROS-free): when the planner answers the simulator's tick for one control period.
 *
 * In lockstep the simulator ends each control period with a tick naming the newest stamp it published on
 * every planner input, then waits for the planner's command for that period. Messages of different topics
 * arrive over separate connections in no fixed order, so the planner plans only once it holds, for every
 * input it watches, a message at least as new as the one the tick names: the same inputs on every rerun.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LOCKSTEP_GATE_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LOCKSTEP_GATE_HPP_

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace badgr_planner {

class LockstepGate {
 public:
  /// What a tick asks for.
  enum class Tick {
    kNew,     ///< a period not answered yet: pending until its inputs are in (take())
    kRepeat,  ///< the period answered last (the simulator repeats it until an answer arrives): answer again
    kOld,     ///< older than the last answer: ignored
  };
  /// The inputs the planner plans on, by name (the watchdog's: camera, scan, odometry, gps, heading).
  explicit LockstepGate(std::vector<std::string> inputs);
  /// A message of input `name` stamped `stamp_s` arrived (counted before any validity filter) [s].
  /// Names the gate does not watch are ignored.
  void received(const std::string& name, double stamp_s);
  /// The simulator's tick: the period's end `tick_s` and the newest stamp it published per input [s]
  /// (absent or 0: none published, nothing to wait for).
  Tick tick(double tick_s, const std::map<std::string, double>& published_s);
  /// The pending period's end once every watched input is at least as new as the tick named; it then
  /// counts as answered. Empty while there is none or an input is still on its way.
  std::optional<double> take();
  /// The inputs the pending tick still waits for (for a diagnostic); empty without a pending tick.
  std::vector<std::string> missing() const;

 private:
  /// Stamps are ROS times (nanoseconds): equal within this [s].
  static constexpr double kStampEpsS = 1e-6;
  std::map<std::string, double> received_s_;  ///< newest stamp per watched input (0: none)
  std::optional<double> pending_s_;
  std::map<std::string, double> wanted_s_;
  std::optional<double> answered_s_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_LOCKSTEP_GATE_HPP_
