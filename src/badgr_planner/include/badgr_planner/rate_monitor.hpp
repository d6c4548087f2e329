/**
 * @brief The control rate actually achieved, measured on the clock the planner runs on (ROS time: sim
 * time in the simulator), over a sliding window.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RATE_MONITOR_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RATE_MONITOR_HPP_

#include <deque>

namespace badgr_planner {

class RateMonitor {
 public:
  /// window_s: the span the rate is measured over (> 0) [s]; throws std::invalid_argument otherwise.
  explicit RateMonitor(double window_s = 1.0);
  /// Records a control step at now_s [s]. A clock that went back (sim reset) clears the history first.
  void tick(double now_s);
  /**
   * @brief Achieved rate [Hz] at the last tick: the number of intervals between ticks that end in the
   * window (last - window, last], divided by the time they span. 0 until there are two ticks.
   * E.g. ticks every 0.25 s: 4 intervals in 1 s -> 4 Hz; ticks at 0, 0.25 and 2.25: 1 interval of 2 s
   * -> 0.5 Hz (a stall shows at once, not a window later).
   */
  double rateHz() const;
  /// True once the ticks cover a whole window (so rateHz() is not a start-up figure).
  bool full() const;
  /// True when a whole window is covered and the achieved rate is below fraction x target_hz: the planner
  /// misses its rate (the ROS shell warns, throttled).
  bool missed(double target_hz, double fraction = 0.9) const {
    return full() && rateHz() < fraction * target_hz;
  }
  /// Seconds between the last two ticks (0 until two ticks).
  double lastIntervalS() const;
  void clear() { stamps_.clear(); }

 private:
  double window_s_;
  std::deque<double> stamps_;  ///< ticks in the window plus the one before it
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_RATE_MONITOR_HPP_
