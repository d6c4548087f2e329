#include "badgr_drivers/core/stamp_guard.hpp"

#include <cmath>

namespace badgr_drivers {

StampVerdict StampGuard::check(double t_s, bool values_finite) {
  if (!values_finite || !std::isfinite(t_s)) return StampVerdict::NOT_FINITE;
  if (!has_ || t_s >= newest_s_) {
    has_ = true;
    newest_s_ = t_s;
    return StampVerdict::ACCEPT;
  }
  if (newest_s_ - t_s >= jump_back_s_) {
    newest_s_ = t_s;
    return StampVerdict::JUMP_BACK;
  }
  return StampVerdict::OUT_OF_ORDER;
}

}  // namespace badgr_drivers
