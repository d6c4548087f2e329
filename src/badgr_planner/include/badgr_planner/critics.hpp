/**
 * @brief Reward terms of BADGR as critics (nav2_mppi_controller style): each critic adds its weighted,
 * horizon-summed cost into a shared array; the reward of sequence n is R_n = -cost_n, or -cost_n / H with
 * the horizon reduction kMean (the authors' released code, the default).
 *
 * The paper: R = -sum_t [R_coll + alpha_pos R_pos + alpha_bum R_bum] with
 *   R_coll = p_coll,  R_pos = (1 - p_coll) angle(p_pos, p_goal) / pi + p_coll,
 *   R_bum = (1 - p_coll) p_bum + p_coll.
 * goal_angle_form sigmoid (the authors' released code) replaces angle / pi in R_pos by
 *   sigmoid(scale (angle / pi - center)), per step, with the same collision gating.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_

#include "badgr_planner/types.hpp"

#include <Eigen/Core>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace badgr_planner {

/// How the per-step costs of a sequence are reduced over the horizon into its cost.
enum class HorizonReduction {
  kMean,  ///< the authors' released code: cost averaged over the H steps (with gamma 50)
  kSum,   ///< the paper's equation: cost summed over the H steps (H times sharper weights at one gamma)
};

/// Parses "mean" / "sum"; throws std::invalid_argument otherwise.
HorizonReduction horizonReductionFromString(const std::string& name);

/// How the goal term R_pos depends on the angle to the goal (`goal_angle_form`).
enum class GoalAngleForm {
  kLinearForm,   ///< the paper's equation: angle / pi (the default)
  kSigmoidForm,  ///< the released code: sigmoid(scale (angle / pi - center)), a step at center * 180 deg
};

/// Parses "linear" / "sigmoid"; throws std::invalid_argument otherwise.
GoalAngleForm goalAngleFormFromString(const std::string& name);
/// "linear" / "sigmoid".
std::string toString(GoalAngleForm form);

/// The goal term's form and its sigmoid's centre and scale (the parameters goal_angle_form,
/// goal_sigmoid_center, goal_sigmoid_scale). The centre and scale are checked whatever the form, so that a
/// live switch to sigmoid never meets a bad value.
struct GoalAngleShape {
  static constexpr double kMinScale = 1.0;     ///< = cfg/Planner.cfg's range
  static constexpr double kMaxScale = 1000.0;  ///< = cfg/Planner.cfg's range
  GoalAngleForm form = GoalAngleForm::kLinearForm;
  double sigmoid_center = 0.4;   ///< angle / pi of the step, [0, 1] (0.4: 72 deg) [-]
  double sigmoid_scale = 100.0;  ///< steepness, [kMinScale, kMaxScale] (100: 0.1 to 0.9 within 68-76 deg) [-]
  /// Writes "name must be ... (got x); " into err for each bad value; returns whether all were good.
  bool check(std::ostream& err) const;
  /// Throws std::invalid_argument naming every bad value.
  void validate() const;
  /// The term of an angle in units of pi (a in [0, 1]): a (linear) or sigmoid(scale (a - center)), in [0, 1].
  float of(float a) const;
};

/// Everything a critic may read, and the cost array it adds into.
struct CriticData {
  const Predictions& predictions;  ///< model output for the N sequences
  const ActionBatch& actions;      ///< the N sampled sequences (physical units)
  Eigen::Vector2f goal;            ///< goal position in the robot frame at plan time [m]
  Eigen::VectorXf& costs;          ///< N; critics add weight * sum_t term_t
};

/// One reward term with its own weight.
class Critic {
 public:
  Critic(std::string name, double weight) : name_(std::move(name)), weight_(weight) {}
  virtual ~Critic() = default;
  const std::string& name() const { return name_; }
  double weight() const { return weight_; }
  void setWeight(double w) { weight_ = w; }
  /// Adds weight * sum over the horizon of this term into data.costs.
  virtual void score(CriticData& data) const;
  /// The per-step term, N x H (for tests and visualisation).
  virtual RowMatrixXf terms(const CriticData& data) const = 0;

 protected:
  std::string name_;
  double weight_;
};

/// R_coll = p_coll (weight 1 in the paper).
class CollisionCritic : public Critic {
 public:
  explicit CollisionCritic(double weight = 1.0) : Critic("collision", weight) {}
  void score(CriticData& data) const override;  ///< adds the predictions directly (no copy)
  RowMatrixXf terms(const CriticData& data) const override;
};

/// R_pos = (1 - p_coll) f(angle(p_pos, p_goal) / pi) + p_coll (weight alpha_pos), f of the shape: the
/// identity (linear, the paper) or sigmoid(scale (a - center)) (the released code).
class GoalAngleCritic : public Critic {
 public:
  /// Throws std::invalid_argument on a bad shape.
  explicit GoalAngleCritic(double weight, const GoalAngleShape& shape = GoalAngleShape());
  RowMatrixXf terms(const CriticData& data) const override;
  const GoalAngleShape& shape() const { return shape_; }
  /// Validates first: a bad shape throws std::invalid_argument and the current one is kept.
  void setShape(const GoalAngleShape& shape);
  /**
   * @brief Unsigned angle between two vectors in [0, pi]. When either is exactly the zero vector (a
   * predicted position of (0, 0): the robot has not moved) the angle is undefined and scores pi / 2 (0.5
   * after / pi): neither towards nor away from the goal, so standing still is never "perfectly aimed".
   */
  static float angle(float ax, float ay, float bx, float by);

 private:
  GoalAngleShape shape_;
};

/// R_bum = (1 - p_coll) p_bum + p_coll (weight alpha_bum).
class BumpyCritic : public Critic {
 public:
  explicit BumpyCritic(double weight) : Critic("bumpy", weight) {}
  RowMatrixXf terms(const CriticData& data) const override;
};

/// A term of the planned angular rate measured in units of scale_radps_ (its limit or its range).
class AngularRateCritic : public Critic {
 protected:
  AngularRateCritic(std::string name, double weight, double scale_radps)
      : Critic(std::move(name), weight), scale_radps_(scale_radps) {}
  double scale_radps_;  ///< [rad/s]
};

/// Optional (default weight 0): squared planned angular rate, ((omega) / omega_max)^2, in [0, 1].
class ActionMagnitudeCritic : public AngularRateCritic {
 public:
  ActionMagnitudeCritic(double weight, double angular_max)
      : AngularRateCritic("action_magnitude", weight, angular_max) {}
  RowMatrixXf terms(const CriticData& data) const override;
};

/// Optional (default weight 0): squared change of the angular rate between steps, in units of the range.
class ActionSmoothnessCritic : public AngularRateCritic {
 public:
  ActionSmoothnessCritic(double weight, double angular_range)
      : AngularRateCritic("action_smoothness", weight, angular_range) {}
  RowMatrixXf terms(const CriticData& data) const override;
};

/// The reward's weights and horizon reduction (the ROS parameters of the same names).
struct RewardSettings {
  double alpha_pos = 1.0;                 ///< weight of R_pos [-]
  double alpha_bumpy = 1.0;               ///< weight of R_bum [-]
  double action_magnitude_weight = 0.0;   ///< [-] (0 = off)
  double action_smoothness_weight = 0.0;  ///< [-] (0 = off)
  HorizonReduction horizon_reduction = HorizonReduction::kMean;  ///< mean (released code) | sum (paper)
  GoalAngleShape goal_angle;              ///< R_pos: linear (paper, default) | sigmoid (released code)
  /// Throws std::invalid_argument naming every weight that is negative or not finite, and every bad
  /// value of the goal term's shape.
  void validate() const;
};

/// The critics in order; computes rewards R_n = -sum_critics weight * sum_t term (/ H for kMean).
class RewardFunction {
 public:
  void setHorizonReduction(HorizonReduction r) { reduction_ = r; }
  HorizonReduction horizonReduction() const { return reduction_; }
  void add(std::unique_ptr<Critic> critic) { critics_.push_back(std::move(critic)); }
  /// Returns the critic of that name or nullptr.
  Critic* find(const std::string& name);
  /// The goal-angle critic (to change its shape), or nullptr when there is none.
  GoalAngleCritic* goalAngle();
  const std::vector<std::unique_ptr<Critic>>& critics() const { return critics_; }
  /// rewards: N (resized). Critics with weight 0 are skipped. kMean divides the summed cost by H.
  void evaluate(const Predictions& predictions, const ActionBatch& actions, const Eigen::Vector2f& goal,
                Eigen::VectorXf& rewards) const;

  /// The paper's reward: collision (1), goal angle (alpha_pos), bumpy (alpha_bum), and the optional
  /// action magnitude / smoothness terms (0 = off).
  static RewardFunction paper(double alpha_pos, double alpha_bumpy, double action_magnitude_weight = 0.0,
                              double action_smoothness_weight = 0.0, double angular_max = 1.0,
                              double angular_range = 2.0);
  /// paper() with the weights, goal-term shape and horizon reduction of settings (validated first).
  static RewardFunction fromSettings(const RewardSettings& settings, double angular_max,
                                     double angular_range);

 private:
  std::vector<std::unique_ptr<Critic>> critics_;
  HorizonReduction reduction_ = HorizonReduction::kMean;
  mutable Eigen::VectorXf costs_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_
