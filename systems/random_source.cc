#include "hpomdp/systems/random_source.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

constexpr int kGenerator = 0;  // abstract state
constexpr int kSample = 0;     // discrete state group
constexpr int kSeed = 0;       // abstract parameter

}  // namespace

double DrawUniform53(std::mt19937_64* generator) {
  return static_cast<double>((*generator)() >> 11) * 0x1.0p-53;
}

void DrawStandardNormals(std::mt19937_64* generator, Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Index n = out.size();
  for (Eigen::Index i = 0; i < n; i += 2) {
    double a = 0.0;
    double b = 0.0;
    double s = 0.0;
    do {
      a = 2.0 * DrawUniform53(generator) - 1.0;
      b = 2.0 * DrawUniform53(generator) - 1.0;
      // fma fixes the rounding, so no compiler contraction can change it.
      s = std::fma(a, a, b * b);
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    out(i) = a * f;
    if (i + 1 < n) out(i + 1) = b * f;
  }
}

RandomSource::RandomSource(int size, double period, uint64_t seed)
    : period_(period), default_seed_(seed) {
  if (size < 1) {
    throw std::invalid_argument("RandomSource: argument 'size' must be positive (got " +
                                std::to_string(size) + ")");
  }
  if (!(period > 0) || !std::isfinite(period)) {
    throw std::invalid_argument(
        "RandomSource: argument 'period' must be positive and finite "
        "(got " +
        std::to_string(period) + ")");
  }
  std::mt19937_64 generator(seed);
  Eigen::VectorXd first(size);
  DrawStandardNormals(&generator, first);
  DeclareAbstractParameter<uint64_t>(seed);
  DeclareAbstractState(generator);
  DeclareDiscreteState(first);
  DeclareVectorOutputPort("output", size, &RandomSource::CalcOutput, kDiscreteStateTicket);
  DeclareInitializationUnrestrictedUpdateEvent(&RandomSource::Restart);
  DeclarePeriodicUnrestrictedUpdateEvent(period, period, &RandomSource::Draw);
}

uint64_t RandomSource::get_seed(const Context& context) const {
  ValidateContext(context);
  return context.get_abstract_parameter<uint64_t>(kSeed);
}

void RandomSource::SetSeed(Context* context, uint64_t seed) const {
  ValidateContext(*context);
  context->get_mutable_abstract_parameter<uint64_t>(kSeed) = seed;
  std::mt19937_64& generator = context->get_mutable_abstract_state<std::mt19937_64>(kGenerator);
  generator.seed(seed);
  DrawStandardNormals(&generator, context->get_mutable_discrete_state(kSample));
}

EventStatus RandomSource::Restart(const Context& context, State* state) const {
  std::mt19937_64& generator = state->get_mutable_abstract_state<std::mt19937_64>(kGenerator);
  generator.seed(context.get_abstract_parameter<uint64_t>(kSeed));
  DrawStandardNormals(&generator, state->get_mutable_discrete_state(kSample));
  return EventStatus::Succeeded();
}

EventStatus RandomSource::Draw(const Context&, State* state) const {
  DrawStandardNormals(&state->get_mutable_abstract_state<std::mt19937_64>(kGenerator),
                      state->get_mutable_discrete_state(kSample));
  return EventStatus::Succeeded();
}

void RandomSource::CalcOutput(const Context& context, Eigen::VectorXd* y) const {
  *y = context.get_discrete_state(kSample);
}

}  // namespace hpomdp
