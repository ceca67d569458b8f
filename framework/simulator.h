#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/framework/context.h"
#include "hpomdp/framework/event.h"
#include "hpomdp/framework/integrator.h"
#include "hpomdp/framework/system.h"

namespace hpomdp {

class LeafSystem;

/// How continuous state is integrated.
enum class IntegratorType {
  kCvodeBdf,     ///< CVODE, BDF (stiff); the default
  kCvodeAdams,   ///< CVODE, Adams-Moulton (non-stiff)
  kRungeKutta4,  ///< fixed step, no event localization
};

struct SimulatorConfig {
  IntegratorType integrator = IntegratorType::kCvodeBdf;
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  /// CVODE's largest step (0: no limit).
  double max_step_size = 0.0;
  /// Step of the fixed-step integrator.
  double fixed_step_size = 1e-3;
};

/// Why AdvanceTo returned.
struct SimulatorStatus {
  enum Reason { kReachedBoundaryTime, kReachedTermination };
  Reason reason = kReachedBoundaryTime;
  double time = 0.0;
  /// The system (path) that asked to terminate, and its message.
  std::string system;
  std::string message;
  bool reached_termination() const { return reason == kReachedTermination; }
};

/// Advances a System's Context through time. One step: unrestricted updates,
/// discrete updates (both for events due now), then integration of the
/// continuous state to the next timed event (stopping early where a witness
/// function crosses zero, located by CVODE's root finding), then publish
/// events, then the monitor. Periodic events happen at offset + k * period,
/// computed from the integer k, so they never drift.
class Simulator {
 public:
  explicit Simulator(const System& system, std::unique_ptr<Context> context = nullptr,
                     SimulatorConfig config = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Context& get_context() const { return *context_; }
  /// Changing the context between AdvanceTo calls is allowed; the integrator
  /// restarts from the changed state.
  Context& get_mutable_context() { return *context_; }
  const System& get_system() const { return system_; }
  const SimulatorConfig& config() const { return config_; }

  /// A function called after every step; returning ReachedTermination ends
  /// the simulation cleanly, Failed makes AdvanceTo throw.
  void set_monitor(std::function<EventStatus(const Context&)> monitor) {
    monitor_ = std::move(monitor);
  }

  /// Runs initialization events and publishes due at the start time. Called
  /// by the first AdvanceTo if not called before.
  SimulatorStatus Initialize();
  /// Advances to t_final (or until a termination). Throws std::runtime_error
  /// when an event handler or the monitor fails, naming the system.
  SimulatorStatus AdvanceTo(double t_final);

  int64_t num_steps_taken() const { return num_steps_; }
  int64_t num_discrete_updates() const { return num_discrete_updates_; }
  int64_t num_unrestricted_updates() const { return num_unrestricted_updates_; }
  int64_t num_publishes() const { return num_publishes_; }
  int64_t num_witness_triggers() const { return num_witness_triggers_; }

 private:
  class Flattened;
  struct Leaf;
  struct Periodic {
    int leaf;
    const Event* event;
    int64_t k;  // index of the next occurrence
    double next_time() const { return event->offset + static_cast<double>(k) * event->period; }
  };
  struct Pending {
    int leaf;
    const Event* event;
  };

  void HandleStatus(const EventStatus& status, const Leaf& leaf, const char* what);
  void ApplyUpdates();
  void RunPublishes(const std::vector<Pending>& events);
  // The monitor, when there is one and the simulation has not terminated: a failure throws, a
  // termination ends the simulation here.
  void RunMonitor();
  void CollectWitnesses();
  void EvalWitnesses(Eigen::VectorXd* values) const;
  void Gather(Eigen::VectorXd* x) const;
  void Scatter(double t, const Eigen::Ref<const Eigen::VectorXd>& x);

  const System& system_;
  std::unique_ptr<Context> context_;
  SimulatorConfig config_;
  std::function<EventStatus(const Context&)> monitor_;

  std::vector<Leaf> leaves_;
  std::vector<Periodic> periodic_;
  std::vector<Pending> per_step_updates_;
  std::vector<Pending> per_step_publishes_;
  std::vector<Pending> pending_updates_;  // due at the start of the next step
  std::vector<Pending> publishes_;        // scratch
  std::vector<Pending> per_step_swap_;    // scratch
  int num_continuous_ = 0;
  std::unique_ptr<Flattened> flattened_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<std::pair<int, const WitnessFunction*>> witnesses_;
  std::vector<std::pair<int, const WitnessFunction*>> previous_witnesses_;
  std::vector<WitnessDirection> directions_;
  std::vector<int> triggered_;
  Eigen::VectorXd x_, w_start_, w_end_;
  std::vector<const WitnessFunction*> witness_scratch_;

  bool initialized_ = false;
  bool needs_reset_ = true;
  uint64_t change_count_after_step_ = 0;
  SimulatorStatus termination_;
  bool terminated_ = false;

  int64_t num_steps_ = 0;
  int64_t num_discrete_updates_ = 0;
  int64_t num_unrestricted_updates_ = 0;
  int64_t num_publishes_ = 0;
  int64_t num_witness_triggers_ = 0;
};

}  // namespace hpomdp
