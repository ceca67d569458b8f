#include "hpomdp/scenario/region_mass_fields.h"

#include <string>
#include <utility>

#include "hpomdp/scenario/field_builders.h"
#include "hpomdp/scenario/field_readers.h"

namespace hpomdp {

namespace {

using Field = ScenarioTable::Field;
// Samples and lattice points of a region-mass estimator: each mass evaluation costs this many, and
// the loader evaluates the start belief's (components x modes) masses.
constexpr int kMaxSamples = 10000;

const char* MethodName(MassEstimator m) {
  switch (m) {
    case MassEstimator::kExact:
      return "exact";
    case MassEstimator::kFixedSamples:
      return "fixed_samples";
    case MassEstimator::kMonteCarlo:
      return "monte_carlo";
  }
  return "?";
}

// An option of a region-mass method: read only when `used` by the options' method (an option of
// another method is an error, so that `samples` under `exact` is not silently ignored).
Field MassOption(FieldDoc doc, RegionMassOptions Scenario::*member, bool (*used)(MassEstimator),
                 const char* methods, bool seed) {
  const std::string key = doc.key;
  return {.key = doc.key,
          .meaning = std::move(doc.meaning),
          .default_text = std::move(doc.default_text),
          .example = std::move(doc.example),
          .read =
              [=](const YamlField* v, const YamlField*, ScenarioReading* r) {
                if (v == nullptr) return;
                RegionMassOptions& o = r->*member;
                if (!used(o.estimator)) {
                  v->Fail(std::string("used by method ") + methods + " only, not " +
                          MethodName(o.estimator));
                }
                if (seed) {
                  o.base_seed = ReadSeed(*v);
                  return;
                }
                const int count = ReadIntAtLeast(*v, 1);
                if (count > kMaxSamples) {
                  v->Fail("at most " + std::to_string(kMaxSamples) + " supported");
                }
                (key == "samples" ? o.num_samples : o.lattice_points) = count;
              },
          .write =
              [=](const Scenario& s, YAML::Emitter* out) {
                const RegionMassOptions& o = s.*member;
                if (seed) {
                  *out << o.base_seed;
                } else {
                  *out << (key == "samples" ? o.num_samples : o.lattice_points);
                }
              },
          .same =
              [=](const Scenario& a, const Scenario& b) {
                const RegionMassOptions &x = a.*member, &y = b.*member;
                return seed ? x.base_seed == y.base_seed
                            : (key == "samples" ? x.num_samples == y.num_samples
                                                : x.lattice_points == y.lattice_points);
              },
          .written = [=](const Scenario& s) { return used((s.*member).estimator); }};
}

Field MassMethod(RegionMassOptions Scenario::*member, bool planning) {
  return {
      .key = "method",
      .meaning = "`exact`, `fixed_samples` or (the estimator only) `monte_carlo`",
      .default_text = "exact",
      .read =
          [=](const YamlField* v, const YamlField*, ScenarioReading* r) {
            if (v == nullptr) return;
            const std::string method = v->String();
            MassEstimator& e = (r->*member).estimator;
            if (method == "exact") {
              e = MassEstimator::kExact;
            } else if (method == "fixed_samples") {
              e = MassEstimator::kFixedSamples;
            } else if (method == "monte_carlo" && !planning) {
              e = MassEstimator::kMonteCarlo;
            } else if (method == "monte_carlo") {
              v->Fail(
                  "the planners need a deterministic estimator: exact or fixed_samples "
                  "(monte_carlo is for the estimator only)");
            } else {
              v->Fail("unknown method '" + method + "' (exact, fixed_samples" +
                      (planning ? "" : ", monte_carlo") + ")");
            }
          },
      .write = [=](const Scenario& s,
                   YAML::Emitter* out) { *out << MethodName((s.*member).estimator); },
      .same = [=](const Scenario& a,
                  const Scenario& b) { return (a.*member).estimator == (b.*member).estimator; }};
}

bool Sampled(MassEstimator m) { return m != MassEstimator::kExact; }
bool FixedSamples(MassEstimator m) { return m == MassEstimator::kFixedSamples; }
bool Exact(MassEstimator m) { return m == MassEstimator::kExact; }

}  // namespace

ScenarioTable::Field RegionMassField(RegionMassOptions Scenario::*member, bool planning) {
  Field section = SectionField<ScenarioTable>(
      "region_mass",
      std::string("the ") + (planning ? "planners'" : "estimator's") +
          " region-mass estimator (below)",
      {MassMethod(member, planning),
       MassOption({"samples", "fixed_samples, monte_carlo: the number of samples",
                   std::to_string(RegionMassOptions().num_samples), ""},
                  member, Sampled, "fixed_samples or monte_carlo", false),
       MassOption({"seed", "fixed_samples: the seed of the base samples",
                   std::to_string(RegionMassOptions().base_seed), ""},
                  member, FixedSamples, "fixed_samples", true),
       MassOption({"lattice_points", "exact: Genz's lattice above two correlated coordinates",
                   std::to_string(RegionMassOptions().lattice_points), "64"},
                  member, Exact, "exact", false)},
      false);
  section.default_text = "{method: exact}";
  section.example = "{method: fixed_samples, samples: 50, seed: 9}";
  section.flow = true;
  return section;
}

}  // namespace hpomdp
