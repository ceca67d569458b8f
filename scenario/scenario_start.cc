#include "hpomdp/scenario/scenario_start.h"

#include <stdexcept>
#include <vector>

#include "hpomdp/estimators/gaussian_region_mass.h"
#include "hpomdp/estimators/mode_transition.h"

namespace hpomdp {

namespace {

std::pair<Eigen::VectorXd, Eigen::VectorXd> BoxOr(const Scenario& s, const Eigen::VectorXd& lower,
                                                  const Eigen::VectorXd& upper) {
  if (lower.size() == 0) return {s.domain_lower, s.domain_upper};
  return {lower, upper};
}

}  // namespace

HybridBelief StartComponents(const Scenario& s) {
  std::vector<Eigen::VectorXd> means;
  std::vector<Eigen::MatrixXd> covariances;
  Eigen::VectorXd weights;
  if (s.belief_components.empty()) {
    means.push_back(s.belief_mean);
    covariances.push_back(s.belief_covariance);
    weights = Eigen::VectorXd::Ones(1);
  } else {
    weights.resize(static_cast<Eigen::Index>(s.belief_components.size()));
    for (std::size_t l = 0; l < s.belief_components.size(); ++l) {
      weights(static_cast<Eigen::Index>(l)) = s.belief_components[l].weight;
      means.push_back(s.belief_components[l].mean);
      covariances.push_back(s.belief_components[l].covariance);
    }
    weights /= weights.sum();
  }
  const int Q = s.model.num_modes();
  return HybridBelief(weights, std::move(means), std::move(covariances),
                      Eigen::VectorXd::Constant(Q, 1.0 / Q));
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> PlantWalls(const Scenario& scenario) {
  return BoxOr(scenario, scenario.plant_lower, scenario.plant_upper);
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> EstimatorLimits(const Scenario& scenario) {
  return BoxOr(scenario, scenario.estimator_lower, scenario.estimator_upper);
}

HybridBelief StartBelief(const Scenario& scenario) {
  HybridBelief belief = StartComponents(scenario);
  Eigen::VectorXd& p = belief.mutable_mode_probabilities();
  if (scenario.start_mode_probabilities.size() > 0) {
    p = scenario.start_mode_probabilities;
  } else {
    // Exact masses (the default options), whatever the estimator's choice: the start belief is
    // defined once, not estimated, and loading a file stays cheap.
    const ModeTransition transition(scenario.model);
    auto ws = transition.MakeWorkspace<double>();
    Eigen::VectorXd masses(scenario.model.num_modes());
    p.setZero();
    for (int l = 0; l < belief.num_components(); ++l) {
      transition.CalcModeMasses<double>(belief.mean(l), belief.covariance(l), &ws, &masses);
      p += belief.weight(l) * masses;
    }
  }
  const double sum = p.sum();
  if (!(sum > 0)) {
    throw std::invalid_argument("scenario '" + scenario.name +
                                "': the start belief's mode probabilities have no positive sum");
  }
  p /= sum;
  return belief;
}

double StartMassInBox(const Scenario& scenario, const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper) {
  const HybridBelief belief = StartComponents(scenario);
  const GaussianRegionMass mass(scenario.model.num_states());
  auto ws = mass.MakeWorkspace<double>();
  const GuardSet box = GuardSet::Box(lower, upper);
  double total = 0;
  for (int l = 0; l < belief.num_components(); ++l) {
    total += belief.weight(l) * mass.Mass<double>(box, belief.mean(l), belief.covariance(l), &ws);
  }
  return total;
}

}  // namespace hpomdp
