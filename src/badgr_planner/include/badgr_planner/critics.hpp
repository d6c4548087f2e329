/**
 * @brief Reward terms of BADGR as critics (nav2_mppi_controller style): each critic adds its weighted,
 * horizon-summed cost into a shared array; the reward of sequence n is R_n = -cost_n, or -cost_n / H with
 * the horizon reduction kMean (the authors' released code, the default).
 *
 * The paper: R = -sum_t [R_coll + alpha_pos R_pos + alpha_bum R_bum] with
 *   R_coll = p_coll,  R_pos = (1 - p_coll) angle(p_pos, p_goal) / pi + p_coll,
 *   R_bum = (1 - p_coll) p_bum + p_coll.
 */
#ifndef SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_
#define SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_

#include "badgr_planner/types.hpp"

#include <Eigen/Core>

#include <memory>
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

/// R_pos = (1 - p_coll) angle(p_pos, p_goal) / pi + p_coll (weight alpha_pos).
class GoalAngleCritic : public Critic {
 public:
  explicit GoalAngleCritic(double weight) : Critic("goal_angle", weight) {}
  RowMatrixXf terms(const CriticData& data) const override;
  /**
   * @brief Unsigned angle between two vectors in [0, pi]. When either is exactly the zero vector (a
   * predicted position of (0, 0): the robot has not moved) the angle is undefined and scores pi / 2 (0.5
   * after / pi): neither towards nor away from the goal, so standing still is never "perfectly aimed".
   */
  static float angle(float ax, float ay, float bx, float by);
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
  /// Throws std::invalid_argument naming every weight that is negative or not finite.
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
  const std::vector<std::unique_ptr<Critic>>& critics() const { return critics_; }
  /// rewards: N (resized). Critics with weight 0 are skipped. kMean divides the summed cost by H.
  void evaluate(const Predictions& predictions, const ActionBatch& actions, const Eigen::Vector2f& goal,
                Eigen::VectorXf& rewards) const;

  /// The paper's reward: collision (1), goal angle (alpha_pos), bumpy (alpha_bum), and the optional
  /// action magnitude / smoothness terms (0 = off).
  static RewardFunction paper(double alpha_pos, double alpha_bumpy, double action_magnitude_weight = 0.0,
                              double action_smoothness_weight = 0.0, double angular_max = 1.0,
                              double angular_range = 2.0);
  /// paper() with the weights and horizon reduction of settings (validated first).
  static RewardFunction fromSettings(const RewardSettings& settings, double angular_max,
                                     double angular_range);

 private:
  std::vector<std::unique_ptr<Critic>> critics_;
  HorizonReduction reduction_ = HorizonReduction::kMean;
  mutable Eigen::VectorXf costs_;
};

}  // namespace badgr_planner

#endif  // SRC_BADGR_PLANNER_INCLUDE_BADGR_PLANNER_CRITICS_HPP_
