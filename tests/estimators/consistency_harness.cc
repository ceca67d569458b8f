#include "tests/estimators/consistency_harness.h"

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>

#include <Eigen/Dense>

#include "hpomdp/estimators/estimator_kinds.h"
#include "hpomdp/estimators/mode_transition.h"
#include "hpomdp/estimators/normal_distribution.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/framework/simulator.h"
#include "hpomdp/systems/hybrid_plant.h"
#include "hpomdp/systems/noisy_sensor.h"
#include "hpomdp/systems/random_source.h"

namespace hpomdp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool InDomain(const ScriptedSequence& s, const Eigen::VectorXd& x) {
  return (x.array() >= s.domain_lower.array()).all() && (x.array() <= s.domain_upper.array()).all();
}

Eigen::VectorXd DrawTrueStart(const ScriptedSequence& s, std::mt19937_64* g) {
  const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(s.start_covariance).matrixL();
  Eigen::VectorXd xi(s.start_mean.size());
  for (int attempt = 0; attempt < 1000000; ++attempt) {
    DrawStandardNormals(g, xi);
    const Eigen::VectorXd x = s.start_mean + L * xi;
    if (InDomain(s, x)) return x;
  }
  throw std::runtime_error("sequence '" + s.name +
                           "': the start belief has (almost) no mass in "
                           "the domain");
}

// The judgement of one belief (mean, covariance, mode probabilities) against the truth.
BeliefRecord Judge(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance,
                   const Eigen::VectorXd& mode_probabilities, const Eigen::VectorXd& truth,
                   int true_mode) {
  BeliefRecord record;
  if (!mean.allFinite() || !covariance.allFinite() || !mode_probabilities.allFinite()) {
    record.failed = true;
    return record;
  }
  record.error = truth - mean;
  record.nees = Nees(record.error, covariance);
  record.inside = record.nees <= ChiSquare99(static_cast<int>(mean.size()));
  record.sd = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  record.mode_probabilities = mode_probabilities;
  record.true_mode_probability = mode_probabilities(true_mode);
  record.true_mode = true_mode;
  return record;
}

// The reference's records for one seed, steps 1..T, and its effective sample sizes (+inf for
// the exact posterior).
std::vector<BeliefRecord> RunReference(const ScriptedSequence& s, const TruePath& truth,
                                       const ConsistencyOptions& options, bool exact,
                                       std::vector<double>* ess) {
  std::vector<ReferenceBelief> beliefs;
  ess->clear();
  if (exact) {
    const ExactPosterior posterior(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                                   s.start_covariance, options.exact);
    for (const ExactPosteriorStep& step : posterior.Run(s.controls, truth.measurements)) {
      beliefs.push_back(step.belief);
      ess->push_back(kInf);
    }
  } else {
    const ParticleFilter filter(s.model, s.domain_lower, s.domain_upper, s.start_mean,
                                s.start_covariance, options.particle_filter);
    std::mt19937_64 rng(truth.reference_seed);
    for (const ParticleFilterStep& step : filter.Run(s.controls, truth.measurements, &rng)) {
      beliefs.push_back(step.belief);
      ess->push_back(step.effective_sample_size);
    }
  }
  ess->erase(ess->begin());  // t = 0
  std::vector<BeliefRecord> records;
  for (size_t t = 1; t < beliefs.size(); ++t) {
    records.push_back(Judge(beliefs[t].mean, beliefs[t].covariance, beliefs[t].mode_probabilities,
                            truth.states[t], truth.modes[t]));
  }
  return records;
}

// One estimator block through one seed, steps 1..T; failures appended as messages.
std::vector<BeliefRecord> RunEstimator(const BeliefEstimator& estimator, const ScriptedSequence& s,
                                       const TruePath& truth, uint64_t seed,
                                       std::vector<std::string>* failures) {
  std::unique_ptr<Context> context = estimator.CreateDefaultContext();
  estimator.SetSeed(context.get(), seed);
  Simulator simulator(estimator, std::move(context));
  std::vector<BeliefRecord> records;
  for (size_t k = 0; k < s.controls.size(); ++k) {
    const size_t t = k + 1;
    std::string failure;
    try {
      estimator.control_input().FixValue(&simulator.get_mutable_context(), s.controls[k]);
      estimator.measurement_input().FixValue(&simulator.get_mutable_context(),
                                             truth.measurements[k]);
      simulator.AdvanceTo(static_cast<double>(t));  // the update at k + 0.8
      const HybridBelief& b = estimator.GetBelief(simulator.get_context());
      records.push_back(Judge(b.MixtureMean(), b.MixtureCovariance(), b.mode_probabilities(),
                              truth.states[t], truth.modes[t]));
      if (records.back().failed) failure = "the belief is not finite";
    } catch (const std::exception& e) {
      records.resize(t);
      records.back() = BeliefRecord{};
      records.back().failed = true;
      failure = e.what();
    }
    if (!failure.empty()) {
      failures->push_back("seed " + std::to_string(seed) + ", step " + std::to_string(t) + ": " +
                          failure);
      const BeliefRecord failed = records.back();
      records.resize(s.controls.size(), failed);
      break;
    }
  }
  return records;
}

}  // namespace

TruePath SimulateTruth(const ScriptedSequence& s, uint64_t seed) {
  std::mt19937_64 g(seed);
  const Eigen::VectorXd start = DrawTrueStart(s, &g);
  HybridPlantOptions plant_options;
  plant_options.offset = 0.4;
  plant_options.domain_lower = s.domain_lower;
  plant_options.domain_upper = s.domain_upper;
  plant_options.seed = g();
  NoisySensorOptions sensor_options;
  sensor_options.offset = 0.6;
  sensor_options.seed = g();
  TruePath path;
  path.reference_seed = g();
  DiagramBuilder builder;
  auto* plant = builder.AddSystem(std::make_unique<HybridPlant>(s.model, start, plant_options));
  auto* sensor = builder.AddSystem(std::make_unique<NoisySensor>(s.model, sensor_options));
  builder.Connect(plant->state_output(), sensor->state_input());
  builder.Connect(plant->mode_output(), sensor->mode_input());
  builder.ExportInput(plant->control_input(), "u");
  const std::unique_ptr<Diagram> diagram = builder.Build();
  Simulator simulator(*diagram);
  path.states.push_back(start);
  path.modes.push_back(s.model.ActiveMode(start));
  for (size_t k = 0; k < s.controls.size(); ++k) {
    diagram->get_input_port(0).FixValue(&simulator.get_mutable_context(), s.controls[k]);
    simulator.AdvanceTo(static_cast<double>(k + 1));  // plant at k + 0.4, sensor at k + 0.6
    const Context& context = simulator.get_context();
    const Eigen::VectorXd& x =
        plant->state_output().Eval(diagram->GetSubsystemContext(*plant, context));
    path.states.push_back(x);
    path.modes.push_back(s.model.ActiveMode(x));
    path.measurements.push_back(
        sensor->measurement_output().Eval(diagram->GetSubsystemContext(*sensor, context)));
  }
  return path;
}

BeliefEstimatorOptions SequenceEstimatorOptions(const ScriptedSequence& s) {
  BeliefEstimatorOptions options;
  options.period = 1.0;
  options.offset = 0.8;
  options.transition.epsilon = 1e-6;
  options.transition.mass = RegionMassOptions{};
  options.domain_lower = s.domain_lower;
  options.domain_upper = s.domain_upper;
  return options;
}

HybridBelief SequenceStartBelief(const ScriptedSequence& s) {
  const ModeTransition transition(s.model);
  auto workspace = transition.MakeWorkspace<double>();
  Eigen::VectorXd masses(s.model.num_modes());
  transition.CalcModeMasses<double>(s.start_mean, s.start_covariance, &workspace, &masses);
  return HybridBelief::Gaussian(s.start_mean, s.start_covariance, masses / masses.sum());
}

double Nees(const Eigen::VectorXd& error, const Eigen::MatrixXd& covariance, int* dof) {
  int counted = 0;
  if (dof != nullptr) *dof = static_cast<int>(error.size());
  std::vector<int> active;
  for (int i = 0; i < error.size(); ++i) {
    if (covariance(i, i) > 0) {
      active.push_back(i);
    } else if (std::abs(error(i)) > 1e-12) {
      return kInf;
    }
  }
  const int a = static_cast<int>(active.size());
  if (a == 0) {
    if (dof != nullptr) *dof = 0;
    return 0.0;
  }
  Eigen::VectorXd scaled(a);
  Eigen::MatrixXd correlation(a, a);
  for (int i = 0; i < a; ++i) {
    const double sd_i = std::sqrt(covariance(active[i], active[i]));
    scaled(i) = error(active[i]) / sd_i;
    for (int j = 0; j < a; ++j) {
      correlation(i, j) =
          covariance(active[i], active[j]) / sd_i / std::sqrt(covariance(active[j], active[j]));
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(correlation);
  double nees = 0.0;
  for (int j = 0; j < a; ++j) {
    const double p = eigen.eigenvectors().col(j).dot(scaled);
    const double lambda = eigen.eigenvalues()(j);
    if (lambda > 1e-14) {
      nees += p * p / lambda;
      ++counted;
    } else if (std::abs(p) > 1e-6) {
      return kInf;
    }
  }
  if (dof != nullptr) *dof = counted;
  return nees;
}

double ChiSquare99(int n) {
  switch (n) {
    case 1: {
      const double z = NormalQuantile(0.995);
      return z * z;
    }
    case 2:
      return -2.0 * std::log(0.01);
    case 3:
      return 11.344866730144373;
    default:
      throw std::invalid_argument("ChiSquare99: " + std::to_string(n) +
                                  " degrees of freedom; 1, 2 or 3 are supported");
  }
}

SequenceRun RunSequence(const ScriptedSequence& s, const std::vector<std::string>& kinds,
                        const ConsistencyOptions& options) {
  std::vector<EstimatorKind> found;
  for (const std::string& kind : kinds) found.push_back(FindEstimatorKind(kind));
  return RunSequence(s, found, options);
}

SequenceRun RunSequence(const ScriptedSequence& s, const std::vector<EstimatorKind>& kinds,
                        const ConsistencyOptions& options) {
  bool exact = true;
  for (int q = 0; q < s.model.num_modes(); ++q) exact = exact && s.model.mode(q).V.isZero(0.0);
  SequenceRun run;
  run.sequence = s.name;
  run.reference_name = exact ? "exact"
                             : "particle filter (" +
                                   std::to_string(options.particle_filter.num_particles) +
                                   " particles)";
  run.num_states = s.model.num_states();
  std::vector<std::unique_ptr<BeliefEstimator>> estimators;
  for (const EstimatorKind& kind : kinds) {
    run.kinds.push_back(kind.name);
    estimators.push_back(kind.make(s.model, SequenceStartBelief(s), SequenceEstimatorOptions(s)));
  }
  run.estimates.resize(kinds.size());
  run.failures.resize(kinds.size());
  for (int j = 0; j < options.num_seeds; ++j) {
    const uint64_t seed = options.first_seed + static_cast<uint64_t>(j);
    const TruePath truth = SimulateTruth(s, seed);
    run.reference_ess.emplace_back();
    run.reference.push_back(RunReference(s, truth, options, exact, &run.reference_ess.back()));
    for (size_t e = 0; e < kinds.size(); ++e) {
      run.estimates[e].push_back(RunEstimator(*estimators[e], s, truth, seed, &run.failures[e]));
    }
  }
  return run;
}

}  // namespace hpomdp::testing
