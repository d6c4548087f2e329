/**
 * @brief One closed-loop planning step of BADGR's Algorithm 2: sample, predict, reward, update.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MPPI_PLANNER_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MPPI_PLANNER_HPP_

#include "badgr_planner/critics.hpp"
#include "badgr_planner/event_model.hpp"
#include "badgr_planner/optimizer.hpp"

#include <memory>

namespace badgr_planner {

struct PlanResult {
  Eigen::Vector2f action;    ///< first action of the updated running estimate (m/s, rad/s)
  ActionSequence plan;       ///< the updated running estimate, H x 2
  int best_index = 0;        ///< sample with the highest reward
  float best_reward = 0.0f;  ///< its reward
  double ess = 0.0;          ///< effective sample size of the update, (sum w)^2 / sum w^2 [-]
  bool weights_fell_back = false;  ///< the weights were unusable: the plan is the best sample
  double sample_ms = 0.0;    ///< wall time of sampling [ms]
  double model_ms = 0.0;     ///< wall time of the model [ms]
  double reward_ms = 0.0;    ///< wall time of reward + update [ms]
  double total_ms = 0.0;     ///< wall time of the step [ms]
};

class MppiPlanner {
 public:
  MppiPlanner(const OptimizerSettings& settings, std::unique_ptr<EventModel> model, RewardFunction reward);

  /// A full step with fresh noise from the optimizer's generator.
  PlanResult step(const Observation& obs, const Eigen::Vector2f& goal);
  /// A full step from the given standard-normal noise (N x 2H): what the Python reference is checked on.
  PlanResult stepWithNoise(const Observation& obs, const Eigen::Vector2f& goal, const RowMatrixXf& eps);

  Optimizer& optimizer() { return optimizer_; }
  const Optimizer& optimizer() const { return optimizer_; }
  RewardFunction& reward() { return reward_; }
  EventModel& model() { return *model_; }
  const ActionBatch& actions() const { return actions_; }
  const Predictions& predictions() const { return predictions_; }
  const Eigen::VectorXf& rewards() const { return rewards_; }

 private:
  Optimizer optimizer_;
  std::unique_ptr<EventModel> model_;
  RewardFunction reward_;
  RowMatrixXf eps_;
  ActionBatch actions_;
  Predictions predictions_;
  Eigen::VectorXf rewards_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_MPPI_PLANNER_HPP_
