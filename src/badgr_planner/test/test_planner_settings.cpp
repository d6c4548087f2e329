// The planner's settings: what follows from what (resolve, takeModel), and each config's refusal of a bad
// value with an error that names it (the planner then refuses to start).
#include "badgr_planner/planner_settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace bp = badgr_planner;

namespace {
/// The message validate() throws, or "" when it accepts.
std::string errorOf(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// The lidar policy's defaults, resolved: valid without a model.
bp::PlannerSettings lidar() {
  bp::PlannerSettings s;
  s.policy = "lidar";
  s.resolve();
  return s;
}

bp::ModelMetadata model(int h, int w, int horizon) {
  bp::ModelMetadata m;
  m.image_height = h;
  m.image_width = w;
  m.horizon = horizon;
  return m;
}
}  // namespace

TEST(PlannerSettings, DefaultsAreValid) {
  EXPECT_EQ(errorOf([] { lidar().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::OptimizerSettings().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::RewardSettings().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::RecoverySettings().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::LaserPose().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::NaivePolicy().validate(); }), "");
  EXPECT_EQ(errorOf([] { bp::LidarModelSettings().validate(); }), "");
}

TEST(PlannerSettings, ResolveFillsTheDependentValues) {
  bp::PlannerSettings s;
  s.policy = "lidar";
  s.dt_s = 0.2;
  s.optimizer.action_low[bp::kAngular] = -0.5;  // limits -0.5, 0.8 rad/s
  s.optimizer.action_high[bp::kAngular] = 0.8;
  s.optimizer.fixed_action[bp::kLinear] = 0.9;
  s.resolve();
  EXPECT_EQ(s.optimizer.horizon, bp::kDefaultHorizon);  // ~horizon 0 without a model: 8
  EXPECT_DOUBLE_EQ(s.optimizer.dt_s, 0.2);
  EXPECT_DOUBLE_EQ(s.lidar.dt_s, 0.2);
  EXPECT_DOUBLE_EQ(s.naive.linear_mps, 0.9);
  EXPECT_DOUBLE_EQ(s.naive.angular_max_radps, 0.5);  // min(|-0.5|, |0.8|): inside both limits
  EXPECT_DOUBLE_EQ(s.angularMaxRadps(), 0.8);        // max(|-0.5|, |0.8|): the recovery's turn rate
  s.horizon = 5;
  s.resolve();
  EXPECT_EQ(s.optimizer.horizon, 5);  // a set ~horizon wins
}

TEST(PlannerSettings, TakesImageSizeAndHorizonFromTheModel) {
  bp::PlannerSettings s;
  s.model_path = "model.pt";
  EXPECT_NE(errorOf([&] { s.validate(); }).find("needs the model's image size"), std::string::npos);
  s.takeModel(model(72, 100, 12));
  s.resolve();
  EXPECT_EQ(s.image_height, 72);
  EXPECT_EQ(s.image_width, 100);
  EXPECT_EQ(s.optimizer.horizon, 12);  // ~horizon 0: the model's H
  EXPECT_EQ(errorOf([&] { s.validate(); }), "");
  s.horizon = 8;
  s.resolve();
  EXPECT_EQ(s.optimizer.horizon, 8);  // set: the planner's (TorchModel then refuses the mismatch)
}

TEST(PlannerSettings, RefusesItsOwnBadValues) {
  const std::pair<std::function<void(bp::PlannerSettings&)>, std::string> cases[] = {
      {[](bp::PlannerSettings& s) { s.policy = "fast"; },
       "policy must be badgr, lidar or naive (got 'fast')"},
      {[](bp::PlannerSettings& s) { s.policy = "badgr"; }, "model (path of model.pt) is required"},
      {[](bp::PlannerSettings& s) { s.rate_hz = 60.0; }, "rate must be in (0, 50] Hz (got 60)"},
      {[](bp::PlannerSettings& s) { s.goal_radius_m = 0.0; }, "goal_radius_m must be > 0"},
      {[](bp::PlannerSettings& s) { s.max_goal_distance_m = 1.0; }, "max_goal_distance_m must exceed"},
      {[](bp::PlannerSettings& s) { s.max_age_gps_s = 0.0; }, "every max_age_*_s must be > 0"},
      {[](bp::PlannerSettings& s) { s.horizon = -1; }, "horizon must be >= 1, or 0 for the model's"},
      {[](bp::PlannerSettings& s) { s.dt_s = std::nan(""); }, "dt must be > 0"},
      {[](bp::PlannerSettings& s) { s.num_threads = 0; }, "num_threads must be >= 1"},
      {[](bp::PlannerSettings& s) { s.marker_candidates = -1; }, "marker_candidates must be >= 0"},
  };
  for (const auto& [spoil, message] : cases) {
    bp::PlannerSettings s = lidar();
    spoil(s);
    const std::string err = errorOf([&] { s.validate(); });
    EXPECT_NE(err.find("invalid planner settings: "), std::string::npos) << err;
    EXPECT_NE(err.find(message), std::string::npos) << err;
  }
}

TEST(PlannerSettings, EachPartRefusesABadValueByName) {
  // validate() runs each part's own check; a bad value in any part refuses the whole, naming it.
  const std::pair<std::function<void(bp::PlannerSettings&)>, std::string> cases[] = {
      {[](bp::PlannerSettings& s) { s.optimizer.beta = 1.5; },
       "invalid optimizer settings: beta must be in [0, 1]"},
      {[](bp::PlannerSettings& s) { s.reward.alpha_bumpy = -1.0; },
       "invalid reward settings: alpha_bumpy must be finite and >= 0 (got -1)"},
      {[](bp::PlannerSettings& s) { s.reward.goal_angle.sigmoid_scale = 0.0; },
       "invalid reward settings: goal_sigmoid_scale must be in [1, 1000] (got 0)"},
      {[](bp::PlannerSettings& s) { s.lidar.footprint_margin_m = -0.1; },
       "lidar model: footprint_margin_m must be >= 0"},
      {[](bp::PlannerSettings& s) { s.recovery.backup_mps = 0.0; },
       "invalid recovery settings: recovery_backup_mps must be > 0 (got 0)"},
      {[](bp::PlannerSettings& s) { s.laser.yaw_rad = INFINITY; }, "laser pose: laser_x_m, laser_y_m and"},
      {[](bp::PlannerSettings& s) { s.naive.gain_per_s = 0.0; },
       "naive policy: naive_gain must be finite and > 0"},
  };
  for (const auto& [spoil, message] : cases) {
    bp::PlannerSettings s = lidar();
    spoil(s);
    EXPECT_NE(errorOf([&] { s.validate(); }).find(message), std::string::npos) << message;
  }
}

TEST(RewardSettings, NamesEveryBadWeight) {
  bp::RewardSettings r;
  r.alpha_pos = -0.5;
  r.action_smoothness_weight = std::nan("");
  const std::string err = errorOf([&] { r.validate(); });
  EXPECT_NE(err.find("alpha_pos must be finite and >= 0 (got -0.5)"), std::string::npos) << err;
  EXPECT_NE(err.find("action_smoothness_weight must be finite and >= 0"), std::string::npos) << err;
  EXPECT_EQ(err.find("alpha_bumpy"), std::string::npos) << err;  // the good ones are not named
  EXPECT_THROW(bp::RewardFunction::fromSettings(r, 1.0, 2.0), std::invalid_argument);
}

TEST(RewardSettings, NamesEveryBadGoalTermValue) {
  // The sigmoid's centre and scale are checked whatever the form (a live switch to sigmoid would meet them).
  bp::RewardSettings r;
  r.goal_angle.sigmoid_center = 1.5;
  r.goal_angle.sigmoid_scale = 2000.0;
  std::string err = errorOf([&] { r.validate(); });
  EXPECT_NE(err.find("invalid reward settings: "), std::string::npos) << err;
  EXPECT_NE(err.find("goal_sigmoid_center must be in [0, 1] (angle / pi; got 1.5)"), std::string::npos)
      << err;
  EXPECT_NE(err.find("goal_sigmoid_scale must be in [1, 1000] (got 2000)"), std::string::npos) << err;
  EXPECT_EQ(err.find("alpha_pos"), std::string::npos) << err;
  EXPECT_THROW(bp::RewardFunction::fromSettings(r, 1.0, 2.0), std::invalid_argument);
  r = bp::RewardSettings();
  r.goal_angle.form = bp::GoalAngleForm::kSigmoidForm;
  r.goal_angle.sigmoid_center = std::nan("");
  err = errorOf([&] { r.validate(); });
  EXPECT_NE(err.find("goal_sigmoid_center must be in [0, 1]"), std::string::npos) << err;
  EXPECT_EQ(err.find("goal_sigmoid_scale"), std::string::npos) << err;
  r.goal_angle.sigmoid_center = -0.01;
  EXPECT_NE(errorOf([&] { r.validate(); }).find("got -0.01"), std::string::npos);
  // The ends of the ranges are accepted.
  r.goal_angle.sigmoid_center = 0.0;
  r.goal_angle.sigmoid_scale = 1.0;
  EXPECT_EQ(errorOf([&] { r.validate(); }), "");
  r.goal_angle.sigmoid_center = 1.0;
  r.goal_angle.sigmoid_scale = 1000.0;
  EXPECT_EQ(errorOf([&] { r.validate(); }), "");
}

TEST(RewardSettings, FromSettingsSetsTheGoalTermShape) {
  bp::RewardSettings r;
  auto linear = bp::RewardFunction::fromSettings(r, 1.0, 2.0);
  ASSERT_NE(linear.goalAngle(), nullptr);
  EXPECT_EQ(linear.goalAngle()->shape().form, bp::GoalAngleForm::kLinearForm);
  r.goal_angle.form = bp::GoalAngleForm::kSigmoidForm;
  r.goal_angle.sigmoid_center = 0.6;
  r.goal_angle.sigmoid_scale = 30.0;
  auto f = bp::RewardFunction::fromSettings(r, 1.0, 2.0);
  ASSERT_NE(f.goalAngle(), nullptr);
  EXPECT_EQ(f.goalAngle()->shape().form, bp::GoalAngleForm::kSigmoidForm);
  EXPECT_DOUBLE_EQ(f.goalAngle()->shape().sigmoid_center, 0.6);
  EXPECT_DOUBLE_EQ(f.goalAngle()->shape().sigmoid_scale, 30.0);
  EXPECT_EQ(f.goalAngle(), f.find("goal_angle"));
}

TEST(RewardSettings, FromSettingsSetsWeightsAndReduction) {
  bp::RewardSettings r;
  r.alpha_pos = 2.0;
  r.action_magnitude_weight = 0.5;
  r.horizon_reduction = bp::HorizonReduction::kSum;
  auto f = bp::RewardFunction::fromSettings(r, 1.0, 2.0);
  EXPECT_EQ(f.horizonReduction(), bp::HorizonReduction::kSum);
  EXPECT_DOUBLE_EQ(f.find("goal_angle")->weight(), 2.0);
  EXPECT_DOUBLE_EQ(f.find("bumpy")->weight(), 1.0);
  EXPECT_DOUBLE_EQ(f.find("action_magnitude")->weight(), 0.5);
  EXPECT_DOUBLE_EQ(f.find("action_smoothness")->weight(), 0.0);
}

TEST(RecoverySettings, NamesEveryBadValue) {
  bp::RecoverySettings r;
  r.sweep_s = -1.0;
  r.margin_m = -0.1;
  r.backup_m = INFINITY;
  const std::string err = errorOf([&] { r.validate(); });
  EXPECT_NE(err.find("recovery_sweep_s must be >= 0 (got -1)"), std::string::npos) << err;
  EXPECT_NE(err.find("recovery_margin_m must be >= 0 (got -0.1)"), std::string::npos) << err;
  EXPECT_NE(err.find("recovery_backup_m must be >= 0"), std::string::npos) << err;
  EXPECT_EQ(err.find("recovery_backup_mps"), std::string::npos) << err;
}
