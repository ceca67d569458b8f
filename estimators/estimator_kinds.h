#pragma once

/// @file
/// The estimator kinds a closed loop can be built with, by name (a scenario's `estimator.kind`).

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hpomdp/estimators/belief_estimator.h"
#include "hpomdp/estimators/hybrid_belief.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// Makes an estimator block of one kind from the model it filters with, its start belief and the
/// options every kind has.
using EstimatorFactory = std::function<std::unique_ptr<BeliefEstimator>(
    HybridModel model, HybridBelief initial_belief, const BeliefEstimatorOptions& options)>;

/// A registered estimator kind.
struct EstimatorKind {
  std::string name;
  /// One line for `hpomdp check` and the docs.
  std::string description;
  EstimatorFactory make;
  /// Throws std::invalid_argument saying which of `options` the kind cannot run with, before a
  /// block is made (a scenario reader calls it to point at the field); null: the kind runs with
  /// every option its block's constructor accepts.
  std::function<void(const BeliefEstimatorOptions& options)> check{};
};

/// Every registered kind, the default first. Adding a kind is its own files plus one entry in
/// estimator_kinds.cc.
const std::vector<EstimatorKind>& EstimatorKinds();

/// The default kind's name (the first of EstimatorKinds()).
const std::string& DefaultEstimatorKind();

/// The kind named `name`; throws std::invalid_argument listing the registered names.
const EstimatorKind& FindEstimatorKind(std::string_view name);

}  // namespace hpomdp
