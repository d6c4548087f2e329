// The detectors' config tests share this check (test_bumpiness.cpp, test_imu_collision.cpp,
// test_lidar_collision.cpp): one invalid edit of a config is named by validate() and refused by the core.
#ifndef SRC_BADGR_DRIVERS_TEST_GTEST_EXPECT_REJECTED_HPP_
#define SRC_BADGR_DRIVERS_TEST_GTEST_EXPECT_REJECTED_HPP_

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

// The default config of Core with edit applied: validate() returns message, the constructor throws.
template <typename Core, typename Edit>
void expectRejected(Edit edit, const std::string& message) {
  std::decay_t<decltype(std::declval<Core>().config())> c;
  EXPECT_TRUE(c.validate().empty());
  edit(c);
  EXPECT_EQ(c.validate(), message);
  EXPECT_THROW(Core{c}, std::invalid_argument);
}

#endif  // SRC_BADGR_DRIVERS_TEST_GTEST_EXPECT_REJECTED_HPP_
