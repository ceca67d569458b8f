#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <random>

#include "hpomdp/framework/leaf_system.h"

namespace hpomdp {

/// Fills `out` with independent standard normal draws from `generator`, by
/// Marsaglia's polar method on the generator's raw 64-bit outputs, so the
/// sequence does not depend on the standard library's distributions:
///   U = (r >> 11) * 2^-53 (uniform on [0, 1), 53 random bits),
///   a = 2 U1 - 1, b = 2 U2 - 1, s = fma(a, a, b * b), rejected unless 0 < s < 1,
///   f = sqrt(-2 log(s) / s), giving the pair (a f, b f).
/// Pairs fill `out` in order; when out.size() is odd the second value of the
/// last pair is discarded. All arithmetic is IEEE exact or correctly rounded
/// except std::log, whose last bit may differ between C libraries.
void DrawStandardNormals(std::mt19937_64* generator, Eigen::Ref<Eigen::VectorXd> out);

/// One uniform draw on [0, 1) from `generator`: U = (r >> 11) * 2^-53 as above (53 random bits).
double DrawUniform53(std::mt19937_64* generator);

/// A source of Gaussian white noise: output "output" holds a sample of
/// N(0, I_size), redrawn every `period` seconds. Draw 0 is made by an
/// initialization event at the start of a simulation; draw j >= 1 by a
/// periodic update at t = period + (j - 1) * period (offset = period), so for
/// a start at t = 0 the output on [k period, (k + 1) period) is draw k.
///
/// All randomness lives in the Context: the generator (std::mt19937_64) is
/// abstract state 0, the current sample is discrete state 0, and the seed is
/// abstract parameter 0 (a uint64_t). Initialization reseeds the generator
/// from the context's seed, so the same seed gives the same sequence and
/// contexts with different seeds are independent. A fresh context already
/// holds the state that initialization would produce.
class RandomSource final : public LeafSystem {
 public:
  /// `size` >= 1, `period` > 0 seconds.
  RandomSource(int size, double period, uint64_t seed);

  const OutputPort& output() const { return get_output_port(0); }
  double period() const { return period_; }
  /// The seed given to the constructor (the default of every new context).
  uint64_t default_seed() const { return default_seed_; }

  /// The seed held in `context`.
  uint64_t get_seed(const Context& context) const;
  /// Sets the seed of `context` and restarts its sequence from that seed
  /// (the first draw becomes the current sample).
  void SetSeed(Context* context, uint64_t seed) const;

 private:
  EventStatus Restart(const Context& context, State* state) const;
  EventStatus Draw(const Context& context, State* state) const;
  void CalcOutput(const Context& context, Eigen::VectorXd* y) const;

  double period_;
  uint64_t default_seed_;
};

}  // namespace hpomdp
