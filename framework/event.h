#pragma once

#include <functional>

#include "hpomdp/framework/event_status.h"
#include "hpomdp/framework/state.h"

namespace hpomdp {

class Context;

/// What an event does when it is handled.
enum class EventKind {
  kPublish,             ///< reads the context (logging, output); changes nothing
  kDiscreteUpdate,      ///< computes the next discrete state from the context
  kUnrestrictedUpdate,  ///< may change any state (continuous, discrete, abstract)
};

/// What triggers an event.
enum class TriggerType { kInitialization, kPeriodic, kPerStep, kWitness };

using PublishCallback = std::function<EventStatus(const Context&)>;
using DiscreteUpdateCallback = std::function<EventStatus(const Context&, DiscreteValues*)>;
using UnrestrictedUpdateCallback = std::function<EventStatus(const Context&, State*)>;

/// An event declared by a leaf system. Periodic events happen at
/// t = offset + k * period, k = 0, 1, ... (computed from k, so they do not drift).
struct Event {
  EventKind kind = EventKind::kPublish;
  TriggerType trigger = TriggerType::kPerStep;
  double period = 0.0;
  double offset = 0.0;
  PublishCallback publish;
  DiscreteUpdateCallback discrete_update;
  UnrestrictedUpdateCallback unrestricted_update;
};

}  // namespace hpomdp
