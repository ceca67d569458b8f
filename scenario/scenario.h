#pragma once

#include <Eigen/Dense>
#include <any>
#include <string>
#include <vector>

#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/planners/direct_planner_options.h"
#include "hpomdp/planners/hierarchical_planner_options.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// One Gaussian of a start belief given as a mixture (Scenario::belief_components).
struct StartComponent {
  /// The component's weight: positive; the weights of a mixture sum to 1 (to 1e-6) and are
  /// divided by their sum when the belief is made (StartBelief).
  double weight = 1.0;
  Eigen::VectorXd mean{};
  Eigen::MatrixXd covariance{};
};

/// The true plant of a scenario: its kind (diagrams/plant_kinds.h runs it) and, for a kind other
/// than `hybrid`, the config its format read (scenario/plant_format.h; e.g. an InsertionTask).
struct ScenarioPlant {
  /// `hybrid`: the hybrid model `plant_model` itself (HybridPlant), in the walls plant_lower and
  /// plant_upper.
  std::string kind = "hybrid";
  /// The kind's config (std::any_cast to the kind's type); empty for `hybrid`.
  std::any config{};
};

/// Everything that defines a planning experiment: the model the estimator and planners use, the
/// true plant, the start, the goal, the costs and the termination test. Read from a scenario file
/// (scenario_file.h, docs/scenario-format.md) field by field as the table of its fields says
/// (scenario_fields.h); the built-in scenarios are the shipped files (built_in_scenarios.h).
struct Scenario {
  std::string name;
  std::string description;
  /// The model of the planners (and of the estimator, unless estimator_model differs).
  HybridModel model;
  /// The model of the true plant (often the same as `model`): its dynamics for a hybrid plant,
  /// and its observations (the sensor's C, d, W) for every plant kind.
  HybridModel plant_model;
  /// The model the belief estimator filters with (often the same as `model`).
  HybridModel estimator_model;
  ScenarioPlant plant{};
  /// The domain: the bounds of the planners' knot means and of Algorithm 1's search, and the
  /// default of the plant's walls and of the estimator's limits (below).
  Eigen::VectorXd domain_lower{}, domain_upper{};
  /// Walls of the true plant: its state is clamped into this box after every step (infinite
  /// sides allowed). Empty: the domain (PlantWalls).
  Eigen::VectorXd plant_lower{}, plant_upper{};
  /// The hard limits of the state the estimator knows (BeliefEstimatorOptions::domain_lower: its
  /// mode masses are taken inside them, a component whose mean leaves them is truncated back;
  /// infinite sides allowed). Empty: the domain (EstimatorLimits).
  Eigen::VectorXd estimator_lower{}, estimator_upper{};
  /// The belief estimator's kind (estimators/estimator_kinds.h), e.g. "gpb1".
  std::string estimator_kind = DefaultEstimatorKind();
  /// Initial belief N(belief_mean, belief_covariance) when belief_components is empty. A start
  /// belief given as a mixture is belief_components, and belief_mean and belief_covariance are
  /// then that mixture's mean and covariance (set by the loader; read where one Gaussian is
  /// wanted, e.g. the figure's view). StartBelief (scenario_start.h) makes the belief.
  Eigen::VectorXd belief_mean{};
  Eigen::MatrixXd belief_covariance{};
  std::vector<StartComponent> belief_components{};
  /// The start belief's mode probabilities, one per mode (summing to 1 to 1e-6; divided by their
  /// sum when the belief is made). Empty: derived, the start belief's masses in the regions.
  Eigen::VectorXd start_mode_probabilities{};
  /// The true start of every run; with draw_true_start, only the plant's state before each run
  /// draws its own (RunTrueStart, experiments/episode.h): a draw from the start belief
  /// conditioned on the plant's walls, from the run's seed.
  Eigen::VectorXd true_start{};
  bool draw_true_start = false;
  Eigen::VectorXd goal{};

  /// The planners' problem (paper appendix A): horizon, segments, the costs Q, R, Q_T, Lambda
  /// and the control bounds (the file's `controls`), for the direct planner, every hierarchical
  /// leg and (Q, R, the bounds) the B-LQR controller. Its knot-mean bounds x_lower, x_upper are
  /// left empty: the planners bound the knot means by the domain (MakeDirectPlannerOptions).
  DirectProblemOptions planner{};
  /// Probability of transitions without an edge (eq. 4).
  double epsilon = 1e-6;
  /// The region-mass estimators (eq. 4's mode masses) of the planners' belief dynamics (exact or
  /// fixed samples: planning needs a deterministic one) and of the belief estimator (any; Monte
  /// Carlo draws from each run's own generator).
  RegionMassOptions planner_region_mass{};
  RegionMassOptions estimator_region_mass{};
  /// The hierarchical planner's own settings (goal mode, legs, Algorithm 1, ranking); the
  /// problem above is its legs' too.
  HierarchicalPlannerOptions hierarchical{};

  // ---- execution ----
  /// Replan when the belief deviates from the plan by more than this (state
  /// units; see PlannerBlock::Deviation). The paper's delta.
  double replan_threshold = 1.0;
  /// The paper's termination test: belief mean within goal_radius, max
  /// covariance eigenvalue below max_covariance.
  double goal_radius = 0.2;
  double max_covariance = 1.0;
  /// A run succeeds when the test holds and the true state is within
  /// goal_tolerance of the goal, before max_steps steps.
  double goal_tolerance = 0.2;
  int max_steps = 200;
};

}  // namespace hpomdp
