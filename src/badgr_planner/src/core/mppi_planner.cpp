#include "badgr_planner/mppi_planner.hpp"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace badgr_planner {
namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

MppiPlanner::MppiPlanner(const OptimizerSettings& settings, std::unique_ptr<EventModel> model,
                         RewardFunction reward)
    : optimizer_(settings), model_(std::move(model)), reward_(std::move(reward)) {
  if (!model_) throw std::invalid_argument("MppiPlanner needs a model");
}

PlanResult MppiPlanner::step(const Observation& obs, const Eigen::Vector2f& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  optimizer_.drawNoise(eps_);
  PlanResult r = stepWithNoise(obs, goal, eps_);
  r.total_ms = msSince(t0);
  r.sample_ms = r.total_ms - r.model_ms - r.reward_ms;
  return r;
}

PlanResult MppiPlanner::stepWithNoise(const Observation& obs, const Eigen::Vector2f& goal,
                                      const RowMatrixXf& eps) {
  PlanResult r;
  const auto t0 = std::chrono::steady_clock::now();
  optimizer_.sample(eps, actions_);
  r.sample_ms = msSince(t0);
  const auto t1 = std::chrono::steady_clock::now();
  model_->predict(obs, actions_, predictions_);
  r.model_ms = msSince(t1);
  const auto t2 = std::chrono::steady_clock::now();
  reward_.evaluate(predictions_, actions_, goal, rewards_);
  r.best_index = optimizer_.update(actions_, rewards_);
  r.best_reward = rewards_(r.best_index);
  r.ess = optimizer_.effectiveSampleSize();
  r.weights_fell_back = optimizer_.weightsFellBack();
  r.reward_ms = msSince(t2);
  r.plan = optimizer_.mean();
  r.action = r.plan.row(0).transpose();
  r.total_ms = msSince(t0);
  return r;
}

}  // namespace badgr_planner
