#pragma once

// Two scenarios compared field by field, independently of the writer.

#include <gtest/gtest.h>

#include "hpomdp/scenario/scenario.h"
#include "hpomdp/scenario/scenario_start.h"

namespace hpomdp::test {

// Field by field, independently of the writer: the models (every mode's matrices and region, the
// mode graph), the start, the goal and every planner option a file can set.
inline void ExpectSameModel(const HybridModel& a, const HybridModel& b) {
  ASSERT_EQ(a.num_modes(), b.num_modes());
  EXPECT_EQ(a.num_states(), b.num_states());
  EXPECT_EQ(a.num_inputs(), b.num_inputs());
  EXPECT_EQ(a.num_outputs(), b.num_outputs());
  EXPECT_EQ(a.default_mode(), b.default_mode());
  EXPECT_EQ(a.edges(), b.edges());
  for (int q = 0; q < a.num_modes(); ++q) {
    SCOPED_TRACE(a.mode_name(q));
    EXPECT_EQ(a.mode_name(q), b.mode_name(q));
    EXPECT_EQ(a.affine_dynamics(q).A, b.affine_dynamics(q).A);
    EXPECT_EQ(a.affine_dynamics(q).B, b.affine_dynamics(q).B);
    EXPECT_EQ(a.affine_dynamics(q).c, b.affine_dynamics(q).c);
    EXPECT_EQ(a.affine_observation(q).C, b.affine_observation(q).C);
    EXPECT_EQ(a.affine_observation(q).d, b.affine_observation(q).d);
    EXPECT_EQ(a.mode(q).V, b.mode(q).V);
    EXPECT_EQ(a.mode(q).W, b.mode(q).W);
    ASSERT_EQ(a.mode(q).region.has_value(), b.mode(q).region.has_value());
    if (a.mode(q).region) {
      EXPECT_EQ(a.mode(q).region->Describe(), b.mode(q).region->Describe());
      if (a.mode(q).region->kind() == GuardKind::kPolytope) {
        EXPECT_EQ(a.mode(q).region->A(), b.mode(q).region->A());
        EXPECT_EQ(a.mode(q).region->b(), b.mode(q).region->b());
      } else {
        EXPECT_EQ(a.mode(q).region->lower(), b.mode(q).region->lower());
        EXPECT_EQ(a.mode(q).region->upper(), b.mode(q).region->upper());
      }
    }
  }
}

inline void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  {
    SCOPED_TRACE("planning model");
    ExpectSameModel(a.model, b.model);
  }
  {
    SCOPED_TRACE("plant model");
    ExpectSameModel(a.plant_model, b.plant_model);
  }
  EXPECT_EQ(a.domain_lower, b.domain_lower);
  EXPECT_EQ(a.domain_upper, b.domain_upper);
  EXPECT_EQ(PlantWalls(a), PlantWalls(b));
  EXPECT_EQ(EstimatorLimits(a), EstimatorLimits(b));
  EXPECT_EQ(a.estimator_kind, b.estimator_kind);
  EXPECT_EQ(a.belief_mean, b.belief_mean);
  EXPECT_EQ(a.belief_covariance, b.belief_covariance);
  ASSERT_EQ(a.belief_components.size(), b.belief_components.size());
  for (std::size_t l = 0; l < a.belief_components.size(); ++l) {
    EXPECT_EQ(a.belief_components[l].weight, b.belief_components[l].weight) << l;
    EXPECT_EQ(a.belief_components[l].mean, b.belief_components[l].mean) << l;
    EXPECT_EQ(a.belief_components[l].covariance, b.belief_components[l].covariance) << l;
  }
  EXPECT_EQ(a.start_mode_probabilities, b.start_mode_probabilities);
  EXPECT_EQ(a.draw_true_start, b.draw_true_start);
  EXPECT_EQ(a.true_start, b.true_start);
  for (const auto& [x, y] : {std::pair(a.planner_region_mass, b.planner_region_mass),
                             std::pair(a.estimator_region_mass, b.estimator_region_mass)}) {
    EXPECT_EQ(x.estimator, y.estimator);
    EXPECT_EQ(x.num_samples, y.num_samples);
    EXPECT_EQ(x.base_seed, y.base_seed);
    EXPECT_EQ(x.lattice_points, y.lattice_points);
  }
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.Q, b.Q);
  EXPECT_EQ(a.R, b.R);
  EXPECT_EQ(a.Q_T, b.Q_T);
  EXPECT_EQ(a.Lambda, b.Lambda);
  EXPECT_EQ(a.horizon, b.horizon);
  EXPECT_EQ(a.num_segments, b.num_segments);
  EXPECT_EQ(a.u_lower, b.u_lower);
  EXPECT_EQ(a.u_upper, b.u_upper);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.replan_threshold, b.replan_threshold);
  EXPECT_EQ(a.goal_radius, b.goal_radius);
  EXPECT_EQ(a.max_covariance, b.max_covariance);
  EXPECT_EQ(a.goal_tolerance, b.goal_tolerance);
  EXPECT_EQ(a.max_steps, b.max_steps);
  const HierarchicalPlannerOptions &h = a.hierarchical, &g = b.hierarchical;
  EXPECT_EQ(h.goal_mode, g.goal_mode);
  EXPECT_EQ(h.leg_horizon, g.leg_horizon);
  EXPECT_EQ(h.leg_segments, g.leg_segments);
  EXPECT_EQ(h.sequences.max_candidates, g.sequences.max_candidates);
  EXPECT_EQ(h.sequences.max_intermediate_modes, g.sequences.max_intermediate_modes);
  EXPECT_EQ(h.length_penalty, g.length_penalty);
  EXPECT_EQ(h.ranking_tolerance, g.ranking_tolerance);
  EXPECT_EQ(h.goals.method, g.goals.method);
  EXPECT_EQ(h.goals.confidence_covariance, g.goals.confidence_covariance);
  EXPECT_EQ(h.goals.lower, g.goals.lower);
  EXPECT_EQ(h.goals.upper, g.goals.upper);
  EXPECT_EQ(h.goals.tie_break_point, g.goals.tie_break_point);
  EXPECT_EQ(h.goals.tie_tolerance, g.goals.tie_tolerance);
  EXPECT_EQ(h.goals.population, g.goals.population);
  EXPECT_EQ(h.goals.generations, g.goals.generations);
  EXPECT_EQ(h.goals.seed, g.goals.seed);
  EXPECT_EQ(h.goals.samples, g.goals.samples);
  EXPECT_EQ(h.goals.rbf_shape, g.goals.rbf_shape);
  EXPECT_EQ(h.goals.rbf_smoothing, g.goals.rbf_smoothing);
}

}  // namespace hpomdp::test
