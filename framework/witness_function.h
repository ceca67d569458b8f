#pragma once

#include <functional>
#include <string>
#include <utility>

#include "hpomdp/framework/event.h"

namespace hpomdp {

class Context;
class System;

/// Which zero crossings of a witness function trigger its event.
enum class WitnessDirection {
  kPositiveThenNonPositive,  ///< w goes from > 0 to <= 0
  kNegativeThenNonNegative,  ///< w goes from < 0 to >= 0
  kCrossesZero,              ///< either of the above
};

/// True if a witness value going from w0 to w1 is a crossing in `direction`.
inline bool IsWitnessTriggered(WitnessDirection direction, double w0, double w1) {
  const bool down = w0 > 0 && w1 <= 0;
  const bool up = w0 < 0 && w1 >= 0;
  switch (direction) {
    case WitnessDirection::kPositiveThenNonPositive:
      return down;
    case WitnessDirection::kNegativeThenNonNegative:
      return up;
    case WitnessDirection::kCrossesZero:
      return down || up;
  }
  return false;
}

/// A scalar function of the context whose zero crossing marks an event (a
/// guard being hit). The Simulator locates the crossing with CVODE's root
/// finding and handles the event at that time. Made by
/// LeafSystem::MakeWitnessFunction; owned by the system that declares it.
class WitnessFunction {
 public:
  WitnessFunction(const System* system, std::string description, WitnessDirection direction,
                  std::function<double(const Context&)> calc, Event event)
      : system_(system),
        description_(std::move(description)),
        direction_(direction),
        calc_(std::move(calc)),
        event_(std::move(event)) {}

  const System& get_system() const { return *system_; }
  const std::string& description() const { return description_; }
  WitnessDirection direction() const { return direction_; }
  const Event& event() const { return event_; }

  /// The witness value in the context of its system.
  double CalcWitnessValue(const Context& context) const { return calc_(context); }

  /// True if going from w0 to w1 is a triggering crossing.
  bool IsTriggered(double w0, double w1) const { return IsWitnessTriggered(direction_, w0, w1); }

 private:
  const System* system_;
  std::string description_;
  WitnessDirection direction_;
  std::function<double(const Context&)> calc_;
  Event event_;
};

}  // namespace hpomdp
