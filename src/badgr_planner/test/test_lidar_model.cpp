// LIDAR baseline model: unicycle kinematics and footprint collision; the naive policy.
#include "badgr_planner/lidar_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bp = badgr_planner;

TEST(LidarModel, StraightRollout) {
  bp::ActionBatch a(1, 4);
  a << 0.8f, 0.0f, 1.0f, 0.0f;
  bp::RowMatrixXf p, yaw;
  bp::LidarModel::rollout(a, 0.25, p, yaw);
  // x_0 = 0.8 * 0.25 = 0.2; x_1 = 0.2 + 1.0 * 0.25 = 0.45
  EXPECT_NEAR(p(0, 0), 0.2f, 1e-6);
  EXPECT_NEAR(p(0, 2), 0.45f, 1e-6);
  EXPECT_NEAR(p(0, 3), 0.0f, 1e-6);
}

TEST(LidarModel, TurningRolloutFollowsTheArc) {
  // v = 1 m/s, w = 1 rad/s for 8 steps of 0.25 s = 2 rad of a circle of radius 1 about (0, 1):
  // the exact arc ends at (sin 2, 1 - cos 2) = (0.909, 1.416). The midpoint rule moves v dt = 0.25 m along
  // each chord's direction, while the chord is 2 sin(0.125) = 0.24935 m: every step, and so the end point,
  // is 0.25 / 0.24935 = 1.0026 times the arc's: (0.9117, 1.4199).
  bp::ActionBatch a(1, 16);
  for (int h = 0; h < 8; ++h) {
    a(0, 2 * h) = 1.0f;
    a(0, 2 * h + 1) = 1.0f;
  }
  bp::RowMatrixXf p, yaw;
  bp::LidarModel::rollout(a, 0.25, p, yaw);
  EXPECT_NEAR(p(0, 14), std::sin(2.0f) * 1.0026f, 5e-4);
  EXPECT_NEAR(p(0, 15), (1.0f - std::cos(2.0f)) * 1.0026f, 5e-4);
  EXPECT_NEAR(yaw(0, 7), 2.0f, 1e-5);
}

TEST(LidarModel, WallAheadCollidesAndStaysCollided) {
  bp::LidarModelSettings s;  // footprint 0.51 x 0.43 + 0.1 margin: half length 0.355 m
  s.footprint_margin_m = 0.1;
  bp::LidarModel m(s);
  bp::Observation obs;
  // A wall across the path at x = 1.0 m.
  for (float y = -2.0f; y <= 2.0f; y += 0.05f) obs.scan_points.emplace_back(1.0f, y);
  bp::ActionBatch a(2, 8 * 2);
  for (int h = 0; h < 8; ++h) {
    a(0, 2 * h) = 0.8f;  // straight: x = 0.2 (h + 1)
    a(0, 2 * h + 1) = 0.0f;
    a(1, 2 * h) = 0.8f;  // hard turn: stays within a circle of radius 0.8 m about (0, 0.8)
    a(1, 2 * h + 1) = 1.0f;
  }
  bp::Predictions out;
  m.predict(obs, a, out);
  // Straight: front edge x + 0.355 reaches 1.0 at x >= 0.645: steps x = 0.2, 0.4, 0.6 clear, 0.8 hits (h =
  // 3).
  EXPECT_EQ(out.collision(0, 2), 0.0f);
  EXPECT_EQ(out.collision(0, 3), 1.0f);
  for (int h = 3; h < 8; ++h) EXPECT_EQ(out.collision(0, h), 1.0f);
  // Bumpiness is never predicted.
  EXPECT_EQ(out.bumpy.cwiseAbs().maxCoeff(), 0.0f);
  // The turning sequence's first step (x 0.2) is clear.
  EXPECT_EQ(out.collision(1, 0), 0.0f);
}

TEST(LidarModel, SideClearance) {
  bp::LidarModelSettings s;
  EXPECT_DOUBLE_EQ(s.footprint_margin_m, 0.2);  // the default = planner.yaml = the detector's trip distance
  s.footprint_margin_m = 0.1;
  bp::LidarModel m(s);
  // half width 0.215 + 0.1 = 0.315 m: a point at y = 0.30 is inside, at y = 0.33 outside.
  std::vector<Eigen::Vector2f> in{{0.0f, 0.30f}}, out{{0.0f, 0.33f}};
  EXPECT_TRUE(m.footprintHits(0, 0, 0, in));
  EXPECT_FALSE(m.footprintHits(0, 0, 0, out));
  // Rotated 90 deg the long side faces y: half length 0.355 -> y = 0.33 is inside.
  EXPECT_TRUE(m.footprintHits(0, 0, static_cast<float>(M_PI / 2), out));
}

TEST(LidarModel, InsideTheMarginOnlyComingCloserCollides) {
  // A wall along the robot's left side at y = 0.315 m (x -1 .. 3): 0.1 m from the bare footprint (half
  // width 0.215), inside the default 0.2 m margin, so the inflated box holds it at every pose and every
  // sample would collide. Inside the margin a step collides only if the bare footprint comes closer than
  // 0.1 - 0.01 (tolerance) = 0.09 m to a point.
  bp::LidarModel m(bp::LidarModelSettings{});
  bp::Observation obs;
  for (int i = 0; i <= 80; ++i) obs.scan_points.emplace_back(-1.0f + 0.05f * i, 0.315f);
  const float w[4] = {0.0f, 1.0f, -1.0f, -0.2f};
  bp::ActionBatch a(4, 8 * 2);
  for (int n = 0; n < 4; ++n)
    for (int h = 0; h < 8; ++h) {
      a(n, 2 * h) = 0.8f;
      a(n, 2 * h + 1) = w[n];
    }
  bp::Predictions out;
  m.predict(obs, a, out);
  EXPECT_NEAR(m.clearance(), 0.1, 1e-6);
  // Straight along the wall: the side stays 0.1 m from it (ahead, the wall points are >= 0.1 m from the
  // front-left corner): free.
  for (int h = 0; h < 8; ++h) EXPECT_EQ(out.collision(0, h), 0.0f) << h;
  // Left at 1 rad/s: after step 0 (midpoint heading 0.125: y = 0.2 sin 0.125 = 0.0249, yaw 0.25) the
  // front-left corner is at y = 0.0249 + 0.255 sin 0.25 + 0.215 cos 0.25 = 0.296: 0.019 m from the wall.
  EXPECT_EQ(out.collision(1, 0), 1.0f);
  // Right at 1 rad/s: the rear-left corner swings out: y = -0.0249 + 0.255 sin 0.25 + 0.215 cos 0.25 =
  // 0.246, 0.069 m from the wall (< 0.09).
  EXPECT_EQ(out.collision(2, 0), 1.0f);
  // Gently right (0.2 rad/s): rear-left corner at y = -0.005 + 0.255 sin 0.05 + 0.215 cos 0.05 = 0.222
  // (0.093 m) after step 0, and the robot drifts away after that: free.
  for (int h = 0; h < 8; ++h) EXPECT_EQ(out.collision(3, h), 0.0f) << h;
  // A return inside the body (0.1 m deep: noise, or the robot itself) must not make the model blind to the
  // rest: the limit never goes below contact, so the point itself (still inside the moved footprint: at
  // step 0 the footprint centre is at x 0.2, the point 0.055 m inside its rear) collides for every sample,
  // as it did before the rule; the robot stops instead of driving on.
  bp::Observation ghost;
  ghost.scan_points.emplace_back(0.0f, 0.115f);
  m.predict(ghost, a, out);
  EXPECT_NEAR(m.clearance(), -0.1, 1e-6);
  for (int n = 0; n < 4; ++n) EXPECT_EQ(out.collision(n, 0), 1.0f) << n;
  // Outside the margin the inflated box rule applies as before (the wall 0.5 m from the side: clear).
  bp::Observation far;
  for (int i = 0; i <= 80; ++i) far.scan_points.emplace_back(-1.0f + 0.05f * i, 0.715f);
  m.predict(far, a, out);
  EXPECT_NEAR(m.clearance(), 0.5, 1e-6);
  for (int h = 0; h < 8; ++h) EXPECT_EQ(out.collision(0, h), 0.0f) << h;
  // left at 1 rad/s reaches the inflated box (side + 0.2 m) of the wall within the horizon
  EXPECT_EQ(out.collision(1, 7), 1.0f);
}

TEST(LidarModel, EmptyScanNeverCollides) {
  bp::LidarModel m(bp::LidarModelSettings{});
  bp::Observation obs;
  bp::ActionBatch a = bp::ActionBatch::Constant(3, 16, 0.8f);
  bp::Predictions out;
  m.predict(obs, a, out);
  EXPECT_EQ(out.collision.maxCoeff(), 0.0f);
}

TEST(NaivePolicy, ProportionalAndClipped) {
  bp::NaivePolicy p;  // gain 1/s, 0.8 m/s, clip 1 rad/s
  EXPECT_NEAR(p.action({10, 0})(1), 0.0f, 1e-6);
  // bearing atan2(1, 2) = 0.4636 rad -> 0.4636 rad/s
  EXPECT_NEAR(p.action({2, 1})(1), 0.4636f, 1e-4);
  EXPECT_NEAR(p.action({-1, -0.1f})(1), -1.0f, 1e-6);  // behind, slightly right: clipped at -1
  EXPECT_FLOAT_EQ(p.action({1, 0})(0), 0.8f);
}

TEST(LidarModelSettings, Rejects) {
  bp::LidarModelSettings s;
  s.footprint_width_m = 0;
  EXPECT_THROW(bp::LidarModel{s}, std::invalid_argument);
}
