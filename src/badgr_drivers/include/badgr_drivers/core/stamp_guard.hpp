/**
 * @file stamp_guard.hpp
 * @brief ROS-free check of message stamps: accept, drop out-of-order or non-finite samples, or reset on a
 *        clock jump back. The one copy of the detectors' stamp rules (Bumpiness and ImuCollision use it).
 */
#ifndef SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_STAMP_GUARD_HPP_
#define SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_STAMP_GUARD_HPP_

namespace badgr_drivers {

/** @brief What to do with a sample given its stamp. */
enum class StampVerdict {
  ACCEPT,        ///< newer than (or equal to) the last accepted stamp
  OUT_OF_ORDER,  ///< older than the last stamp by less than the jump threshold: drop it
  JUMP_BACK,     ///< older by at least the jump threshold (sim reset, bag loop): reset state, then accept
  NOT_FINITE,    ///< NaN / inf stamp (or values): drop it
};

/** @brief True for the verdicts whose sample enters the detector's state (ACCEPT, JUMP_BACK). */
inline bool admitted(StampVerdict v) {
  return v == StampVerdict::ACCEPT || v == StampVerdict::JUMP_BACK;
}

/** @brief Tracks the newest accepted stamp of one stream. */
class StampGuard {
 public:
  explicit StampGuard(double jump_back_s = 1.0) : jump_back_s_(jump_back_s) {}

  /**
   * @brief Classify a sample stamped t [s] whose values are finite or not: NOT_FINITE (values first, then
   *        the stamp) leaves the guard unchanged; ACCEPT and JUMP_BACK make t the newest stamp.
   */
  StampVerdict check(double t_s, bool values_finite = true);

  /** @brief Change the jump threshold [s]; the newest stamp is kept. */
  void setJumpBack(double jump_back_s) { jump_back_s_ = jump_back_s; }

  bool hasStamp() const { return has_; }
  double newest() const { return newest_s_; }
  void reset() { has_ = false; }

 private:
  double jump_back_s_;
  bool has_ = false;
  double newest_s_ = 0.0;
};

}  // namespace badgr_drivers

#endif  // SRC_BADGR_DRIVERS_INCLUDE_BADGR_DRIVERS_CORE_STAMP_GUARD_HPP_
