#pragma once

// Domain I of the paper (section 5.1, appendix B.1) built in code: the reference that
// scenarios/walled.yaml and scenarios/walled-constrained.yaml are tested against (the tool and
// MakeScenario read the files). docs/scenarios.md says how the walls are modeled.

#include <limits>
#include <string>
#include <vector>

#include "hpomdp/scenario/scenario.h"

namespace hpomdp::test {

/// `constrained_walls` gives the planner and estimator the paper's wall dynamics (motion only along
/// a wall).
inline Scenario MakeWalledScenario(bool constrained_walls = false) {
  // Walls at x = -2 and y = -2 (see docs/scenarios.md). In contact, the
  // coordinate orthogonal to the wall is read precisely (variance 0.01):
  // the wall is where it is, and touching it tells the robot so; without
  // that the paper's equations give a wall no information at all. The
  // contact band is 0.1 thick so a belief pinned at the wall is inside its
  // region, not split 50/50 on its boundary. The true plant moves freely and
  // is stopped by the walls (the clamp to the domain), which the estimator
  // knows as hard limits. The planner's model moves freely too; with
  // `constrained_walls` it uses the paper's wall dynamics instead (motion
  // only along a wall, the B matrices of section 5.1), which is wrong when
  // pulling away from a wall.
  const double contact = -1.9;
  const double noise = 15.0;          // observation variance in free space
  const double contact_noise = 0.01;  // variance of the reading across a wall
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  const Eigen::Matrix2d V = Eigen::Matrix2d::Zero();  // the paper's noise-free motion
  const Eigen::Matrix2d W_free = noise * I;
  Eigen::Matrix2d W_left = W_free, W_bottom = W_free;
  W_left(0, 0) = contact_noise;
  W_bottom(1, 1) = contact_noise;
  const Eigen::Matrix2d B_left = Eigen::Vector2d(0, 1).asDiagonal();
  const Eigen::Matrix2d B_bottom = Eigen::Vector2d(1, 0).asDiagonal();

  const GuardSet left =
      GuardSet::Box(Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(contact, kInf));
  const GuardSet bottom =
      GuardSet::Box(Eigen::Vector2d(contact, -kInf), Eigen::Vector2d(kInf, contact));
  const GuardSet goal = GuardSet::Box(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  // `constrained`: the paper's wall dynamics, where a wall removes the
  // motion across it; otherwise free motion, as the true plant has.
  auto make_model = [&](bool constrained) {
    std::vector<ModeSpec> modes;
    modes.push_back(ModeSpec::Affine("free", I, I, zero, I, zero, V, W_free, std::nullopt));
    modes.push_back(
        ModeSpec::Affine("wall_left", I, constrained ? B_left : I, zero, I, zero, V, W_left, left));
    modes.push_back(ModeSpec::Affine("wall_bottom", I, constrained ? B_bottom : I, zero, I, zero, V,
                                     W_bottom, bottom));
    modes.push_back(ModeSpec::Affine("goal", I, I, zero, I, zero, V, W_free, goal));
    return HybridModel(2, 2, 2, std::move(modes));
  };

  Scenario s{
      .name = constrained_walls ? "walled-constrained" : "walled",
      .description =
          "Domain I of Jain & Niekum (2018): 2-D navigation with walls at "
          "x = -2 and y = -2 and observation noise of variance 15" +
          std::string(constrained_walls ? "; the planner uses the paper's wall dynamics" : ""),
      .model = make_model(constrained_walls),
      .plant_model = make_model(false),
      .estimator_model = make_model(constrained_walls)};
  s.domain_lower = Eigen::Vector2d(-2.0, -2.0);
  s.domain_upper = Eigen::Vector2d(15.0, 15.0);
  s.belief_mean = Eigen::Vector2d(5.0, 5.0);
  s.belief_covariance = 11.5 * I;
  s.true_start = Eigen::Vector2d(3.5, 2.0);
  s.goal = Eigen::Vector2d(0.0, 0.0);
  s.planner.Q = 0.5 * I;
  s.planner.R = 10.0 * I;
  s.goal_radius = 0.2;
  s.max_covariance = 1.0;
  s.goal_tolerance = 0.2;
  // Hierarchical planner: the goal mode is `goal`; Algorithm 1's confidence is that of a belief
  // with the termination test's covariance (max_covariance I), flat minima resolved toward the
  // task goal.
  s.hierarchical.goal_mode = "goal";
  // Legs of 12 steps in 3 segments: the direct planner's 4 steps per segment, long enough to
  // cross the domain from the start to a wall and from a wall to the goal.
  s.hierarchical.leg_horizon = 12;
  s.hierarchical.leg_segments = 3;
  s.hierarchical.goals.confidence_covariance = s.max_covariance * I;
  s.hierarchical.goals.tie_break_point = s.goal;
  return s;
}

}  // namespace hpomdp::test
