#include "hpomdp/planners/mode_goals.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "hpomdp/planners/belief_vector.h"
#include "hpomdp/planners/rbf_interpolant.h"

namespace hpomdp {

namespace {

using CostMap = std::function<double(const Eigen::VectorXd&)>;

// A pagmo user-defined problem: minimize a cost map over a box.
struct BoxProblem {
  CostMap cost;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {cost(Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lower, upper};
  }
};

pagmo::vector_double ToVector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd GlobalMinimum(const CostMap& cost, const ModeGoalOptions& o) {
  pagmo::problem problem{BoxProblem{cost, ToVector(o.lower), ToVector(o.upper)}};
  pagmo::algorithm de{pagmo::de(static_cast<unsigned>(o.generations), 0.8, 0.9, 2, 1e-10, 1e-10,
                                static_cast<unsigned>(o.seed))};
  pagmo::population population{problem, static_cast<pagmo::population::size_type>(o.population),
                               static_cast<unsigned>(o.seed + 1)};
  population = de.evolve(population);
  const pagmo::vector_double x = population.champion_x();
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

// From x, each coordinate moves toward `target` as far as cost stays <= threshold (bisection of
// the step along the coordinate; x itself satisfies it).
void ResolveTies(const CostMap& cost, const Eigen::VectorXd& target, double threshold,
                 Eigen::VectorXd* x) {
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (Eigen::Index j = 0; j < x->size(); ++j) {
      const double from = (*x)(j), to = target(j);
      Eigen::VectorXd trial = *x;
      trial(j) = to;
      if (cost(trial) <= threshold) {
        (*x)(j) = to;
        continue;
      }
      double good = 0.0, bad = 1.0;
      for (int k = 0; k < 50; ++k) {
        const double mid = 0.5 * (good + bad);
        trial(j) = from + mid * (to - from);
        (cost(trial) <= threshold ? good : bad) = mid;
      }
      (*x)(j) = from + good * (to - from);
    }
  }
}

void CheckOptions(const BeliefDynamics& dynamics, int q, const ModeGoalOptions& o) {
  const int n = dynamics.state_size();
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("ModeGoalOptions: " + what);
  };
  if (q < 0 || q >= dynamics.num_modes()) fail("mode " + std::to_string(q) + " does not exist");
  if (o.lower.size() != n || o.upper.size() != n) {
    fail("lower and upper must have " + std::to_string(n) + " entries (the state domain)");
  }
  if (!o.lower.allFinite() || !o.upper.allFinite() || (o.upper.array() <= o.lower.array()).any()) {
    fail("lower and upper must be finite with lower < upper");
  }
  if (o.confidence_covariance.size() != 0 &&
      (o.confidence_covariance.rows() != n || o.confidence_covariance.cols() != n)) {
    fail("confidence_covariance must be " + std::to_string(n) + "x" + std::to_string(n));
  }
  if (o.tie_break_point.size() != 0 && o.tie_break_point.size() != n) {
    fail("tie_break_point must have " + std::to_string(n) + " entries");
  }
  if (o.population < 5 || o.generations < 1 || o.samples < 1 || !(o.tie_tolerance >= 0) ||
      !(o.rbf_shape >= 0) || !(o.rbf_smoothing >= 0)) {
    fail("population >= 5, generations >= 1, samples >= 1 and tolerances >= 0 are required");
  }
}

// The paper's cost map: exact costs at uniformly drawn points, RBF-interpolated.
CostMap SampledCostMap(const CostMap& exact, const ModeGoalOptions& o, int q) {
  const Eigen::Index n = o.lower.size();
  std::mt19937_64 rng(o.seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(q + 1)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd points(n, o.samples);
  Eigen::VectorXd values(o.samples);
  for (int s = 0; s < o.samples; ++s) {
    for (Eigen::Index j = 0; j < n; ++j) {
      points(j, s) = o.lower(j) + unit(rng) * (o.upper(j) - o.lower(j));
    }
    values(s) = exact(points.col(s));
  }
  double shape = o.rbf_shape;
  if (shape == 0.0) {
    const double volume = (o.upper - o.lower).prod();
    shape = 0.5 / std::pow(volume / o.samples, 1.0 / static_cast<double>(n));
  }
  auto rbf = std::make_shared<RbfInterpolant>(std::move(points), values, shape, o.rbf_smoothing);
  return [rbf](const Eigen::VectorXd& x) { return rbf->Value(x); };
}

}  // namespace

double HellingerToOneHot(const Eigen::VectorXd& p, int q) {
  return std::sqrt(std::max(0.0, 1.0 - std::sqrt(std::max(0.0, p(q)))));
}

double ModeConfidenceCost(const BeliefDynamics& dynamics, int q, const Eigen::VectorXd& x,
                          const Eigen::MatrixXd& cov) {
  Eigen::VectorXd weights;
  dynamics.CalcModeWeights(MakeBeliefVector(x, cov), &weights);
  return HellingerToOneHot(weights, q);
}

ModeGoal ComputeModeGoal(const BeliefDynamics& dynamics, int q, const ModeGoalOptions& options) {
  CheckOptions(dynamics, q, options);
  const int n = dynamics.state_size();
  const Eigen::MatrixXd cov = options.confidence_covariance.size()
                                  ? options.confidence_covariance
                                  : Eigen::MatrixXd::Identity(n, n);
  const CostMap exact = [&dynamics, q, cov](const Eigen::VectorXd& x) {
    return ModeConfidenceCost(dynamics, q, x, cov);
  };
  const CostMap map = options.method == ModeGoalMethod::kExactConfidence
                          ? exact
                          : SampledCostMap(exact, options, q);
  Eigen::VectorXd x = GlobalMinimum(map, options);
  const Eigen::VectorXd target = options.tie_break_point.size()
                                     ? options.tie_break_point
                                     : Eigen::VectorXd(0.5 * (options.lower + options.upper));
  ResolveTies(map, target, map(x) + options.tie_tolerance, &x);

  ModeGoal goal;
  goal.mode = q;
  goal.point = x;
  Eigen::VectorXd weights;
  dynamics.CalcModeWeights(MakeBeliefVector(x, cov), &weights);
  goal.confidence = weights(q);
  goal.cost = HellingerToOneHot(weights, q);
  return goal;
}

}  // namespace hpomdp
