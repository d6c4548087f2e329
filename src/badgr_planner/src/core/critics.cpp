#include "badgr_planner/critics.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <stdexcept>

namespace badgr_planner {
namespace {
constexpr float kPi = 3.14159265358979323846f;

void addWeighted(const RowMatrixXf& terms, double weight, Eigen::VectorXf& costs) {
  costs += static_cast<float>(weight) * terms.rowwise().sum();
}
}  // namespace

void Critic::score(CriticData& data) const {
  addWeighted(terms(data), weight_, data.costs);
}

RowMatrixXf CollisionCritic::terms(const CriticData& data) const {
  return data.predictions.collision;
}

void CollisionCritic::score(CriticData& data) const {
  addWeighted(data.predictions.collision, weight_, data.costs);
}

GoalAngleForm goalAngleFormFromString(const std::string& name) {
  if (name == "linear") return GoalAngleForm::kLinearForm;
  if (name == "sigmoid") return GoalAngleForm::kSigmoidForm;
  throw std::invalid_argument("goal_angle_form must be 'linear' or 'sigmoid' (got '" + name + "')");
}

std::string toString(GoalAngleForm form) {
  return form == GoalAngleForm::kSigmoidForm ? "sigmoid" : "linear";
}

bool GoalAngleShape::check(std::ostream& err) const {
  bool good = true;
  if (!(sigmoid_center >= 0.0 && sigmoid_center <= 1.0)) {  // NaN fails too
    err << "goal_sigmoid_center must be in [0, 1] (angle / pi; got " << sigmoid_center << "); ";
    good = false;
  }
  if (!(sigmoid_scale >= kMinScale && sigmoid_scale <= kMaxScale)) {
    err << "goal_sigmoid_scale must be in [" << kMinScale << ", " << kMaxScale << "] (got " << sigmoid_scale
        << "); ";
    good = false;
  }
  return good;
}

void GoalAngleShape::validate() const {
  std::ostringstream err;
  if (!check(err)) throw std::invalid_argument("invalid goal-angle term: " + err.str());
}

float GoalAngleShape::of(float a) const {
  if (form == GoalAngleForm::kLinearForm) return a;
  // 1 / (1 + exp(-x)) saturates to exactly 0 or 1 in float (exp overflows to inf or underflows to 0),
  // never NaN, for any x the validated centre and scale give (|x| <= 1000).
  const float x = static_cast<float>(sigmoid_scale) * (a - static_cast<float>(sigmoid_center));
  return 1.0f / (1.0f + std::exp(-x));
}

GoalAngleCritic::GoalAngleCritic(double weight, const GoalAngleShape& shape) : Critic("goal_angle", weight) {
  setShape(shape);
}

void GoalAngleCritic::setShape(const GoalAngleShape& shape) {
  shape.validate();
  shape_ = shape;
}

float GoalAngleCritic::angle(float ax, float ay, float bx, float by) {
  if ((ax == 0.0f && ay == 0.0f) || (bx == 0.0f && by == 0.0f)) return 0.5f * kPi;
  // atan2(|a x b|, a . b) is accurate at 0 and pi, unlike acos of the normalised dot product.
  return std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by);
}

RowMatrixXf GoalAngleCritic::terms(const CriticData& data) const {
  const Predictions& p = data.predictions;
  const int N = p.samples(), H = p.horizon();
  RowMatrixXf out(N, H);
  const float gx = data.goal.x(), gy = data.goal.y();
  for (int n = 0; n < N; ++n) {
    const float* pos = p.position.row(n).data();
    const float* pc = p.collision.row(n).data();
    float* o = out.row(n).data();
    for (int h = 0; h < H; ++h) {
      // Per step, as the linear term: the sigmoid of each step's angle, gated by that step's p_coll.
      const float a = shape_.of(angle(pos[2 * h], pos[2 * h + 1], gx, gy) / kPi);
      o[h] = (1.0f - pc[h]) * a + pc[h];
    }
  }
  return out;
}

RowMatrixXf BumpyCritic::terms(const CriticData& data) const {
  const auto& pc = data.predictions.collision.array();
  return ((1.0f - pc) * data.predictions.bumpy.array() + pc).matrix();
}

RowMatrixXf ActionMagnitudeCritic::terms(const CriticData& data) const {
  const int N = static_cast<int>(data.actions.rows()), H = static_cast<int>(data.actions.cols()) / kActionDim;
  RowMatrixXf out(N, H);
  const float s = static_cast<float>(1.0 / scale_radps_);
  for (int h = 0; h < H; ++h)
    out.col(h) = (data.actions.col(kActionDim * h + kAngular).array() * s).square().matrix();
  return out;
}

RowMatrixXf ActionSmoothnessCritic::terms(const CriticData& data) const {
  const int N = static_cast<int>(data.actions.rows()), H = static_cast<int>(data.actions.cols()) / kActionDim;
  RowMatrixXf out = RowMatrixXf::Zero(N, H);
  const float s = static_cast<float>(1.0 / scale_radps_);
  // Step h holds the change into step h+1; the last step has none (as the released code).
  for (int h = 0; h + 1 < H; ++h)
    out.col(h) =
        ((data.actions.col(kActionDim * (h + 1) + kAngular) - data.actions.col(kActionDim * h + kAngular))
             .array() *
         s)
            .square()
            .matrix();
  return out;
}

HorizonReduction horizonReductionFromString(const std::string& name) {
  if (name == "mean") return HorizonReduction::kMean;
  if (name == "sum") return HorizonReduction::kSum;
  throw std::invalid_argument("horizon_reduction must be 'mean' or 'sum' (got '" + name + "')");
}

void RewardSettings::validate() const {
  std::ostringstream err;
  const std::pair<const char*, double> weights[] = {{"alpha_pos", alpha_pos},
                                                    {"alpha_bumpy", alpha_bumpy},
                                                    {"action_magnitude_weight", action_magnitude_weight},
                                                    {"action_smoothness_weight", action_smoothness_weight}};
  for (const auto& [name, w] : weights)
    if (!(w >= 0.0) || !std::isfinite(w)) err << name << " must be finite and >= 0 (got " << w << "); ";
  goal_angle.check(err);
  const std::string msg = err.str();
  if (!msg.empty()) throw std::invalid_argument("invalid reward settings: " + msg);
}

Critic* RewardFunction::find(const std::string& name) {
  for (auto& c : critics_)
    if (c->name() == name) return c.get();
  return nullptr;
}

GoalAngleCritic* RewardFunction::goalAngle() {
  return dynamic_cast<GoalAngleCritic*>(find("goal_angle"));
}

void RewardFunction::evaluate(const Predictions& predictions, const ActionBatch& actions,
                              const Eigen::Vector2f& goal, Eigen::VectorXf& rewards) const {
  const int N = predictions.samples();
  if (actions.rows() != N || actions.cols() != kActionDim * predictions.horizon() ||
      predictions.bumpy.rows() != N || predictions.position.rows() != N ||
      predictions.bumpy.cols() != predictions.horizon() ||
      predictions.position.cols() != 2 * predictions.horizon())
    throw std::invalid_argument("RewardFunction: predictions and actions disagree in N or H");
  costs_.setZero(N);
  CriticData data{predictions, actions, goal, costs_};
  for (const auto& c : critics_)
    if (c->weight() != 0.0) c->score(data);
  if (reduction_ == HorizonReduction::kMean)
    rewards = costs_ * (-1.0f / static_cast<float>(predictions.horizon()));
  else
    rewards = -costs_;
}

RewardFunction RewardFunction::paper(double alpha_pos, double alpha_bumpy, double action_magnitude_weight,
                                     double action_smoothness_weight, double angular_max,
                                     double angular_range) {
  RewardFunction r;
  r.add(std::make_unique<CollisionCritic>(1.0));
  r.add(std::make_unique<GoalAngleCritic>(alpha_pos));
  r.add(std::make_unique<BumpyCritic>(alpha_bumpy));
  r.add(std::make_unique<ActionMagnitudeCritic>(action_magnitude_weight, angular_max));
  r.add(std::make_unique<ActionSmoothnessCritic>(action_smoothness_weight, angular_range));
  return r;
}

RewardFunction RewardFunction::fromSettings(const RewardSettings& settings, double angular_max,
                                            double angular_range) {
  settings.validate();
  RewardFunction r = paper(settings.alpha_pos, settings.alpha_bumpy, settings.action_magnitude_weight,
                           settings.action_smoothness_weight, angular_max, angular_range);
  r.goalAngle()->setShape(settings.goal_angle);
  r.setHorizonReduction(settings.horizon_reduction);
  return r;
}

}  // namespace badgr_planner
