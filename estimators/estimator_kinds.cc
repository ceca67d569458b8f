#include "hpomdp/estimators/estimator_kinds.h"

#include <stdexcept>
#include <utility>

#include "hpomdp/estimators/hybrid_belief_estimator.h"
#include "hpomdp/estimators/imm_belief_estimator.h"

namespace hpomdp {

const std::vector<EstimatorKind>& EstimatorKinds() {
  static const std::vector<EstimatorKind> kinds = {
      {"gpb1", "the paper's filter: every component through every mode, collapsed to one Gaussian",
       [](HybridModel model, HybridBelief initial, const BeliefEstimatorOptions& options) {
         return std::make_unique<HybridBeliefEstimator>(std::move(model), std::move(initial),
                                                        options);
       }},
      {"imm",
       "one Gaussian per mode hypothesis, the walls in the prediction, mixed through eq. (4) (the "
       "interacting multiple model filter)",
       [](HybridModel model, HybridBelief initial, const BeliefEstimatorOptions& options) {
         return std::make_unique<ImmBeliefEstimator>(std::move(model), initial, options);
       }},
  };
  return kinds;
}

const std::string& DefaultEstimatorKind() { return EstimatorKinds().front().name; }

const EstimatorKind& FindEstimatorKind(std::string_view name) {
  std::string known;
  for (const EstimatorKind& kind : EstimatorKinds()) {
    if (kind.name == name) return kind;
    known += (known.empty() ? "" : ", ") + kind.name;
  }
  throw std::invalid_argument("unknown estimator kind '" + std::string(name) +
                              "' (known: " + known + ")");
}

}  // namespace hpomdp
