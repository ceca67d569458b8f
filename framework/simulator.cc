#include "hpomdp/framework/simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hpomdp/framework/cvode_integrator.h"
#include "hpomdp/framework/diagram.h"
#include "hpomdp/framework/leaf_system.h"
#include "hpomdp/framework/runge_kutta4_integrator.h"

namespace hpomdp {

struct Simulator::Leaf {
  const LeafSystem* system = nullptr;
  Context* context = nullptr;
  int offset = 0;  // into the flattened continuous state
  int size = 0;
  State state_scratch;
  DiscreteValues discrete_scratch;
  Eigen::VectorXd derivatives;
  bool has_unrestricted = false;
  bool has_discrete = false;
};

// The diagram's continuous state as one vector, for the integrator.
class Simulator::Flattened final : public IntegrableSystem {
 public:
  explicit Flattened(Simulator* simulator) : simulator_(simulator) {}

  void CalcDerivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                       Eigen::Ref<Eigen::VectorXd> xdot) override {
    simulator_->Scatter(t, x);
    for (Leaf& leaf : simulator_->leaves_) {
      if (leaf.size == 0) continue;
      leaf.system->CalcTimeDerivatives(*leaf.context, &leaf.derivatives);
      xdot.segment(leaf.offset, leaf.size) = leaf.derivatives;
    }
  }

  void CalcWitnesses(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::Ref<Eigen::VectorXd> w) override {
    simulator_->Scatter(t, x);
    const auto& witnesses = simulator_->witnesses_;
    for (size_t i = 0; i < witnesses.size(); ++i) {
      const Leaf& leaf = simulator_->leaves_[witnesses[i].first];
      w(static_cast<int>(i)) = witnesses[i].second->CalcWitnessValue(*leaf.context);
    }
  }

 private:
  Simulator* simulator_;
};

Simulator::Simulator(const System& system, std::unique_ptr<Context> context, SimulatorConfig config)
    : system_(system), context_(std::move(context)), config_(config) {
  if (context_ == nullptr) context_ = system_.CreateDefaultContext();
  system_.ValidateContext(*context_);
  if (!context_->is_root()) {
    throw std::logic_error("Simulator: the context must be a root context");
  }
}

Simulator::~Simulator() = default;

void Simulator::HandleStatus(const EventStatus& status, const Leaf& leaf, const char* what) {
  if (status.failed()) {
    std::ostringstream message;
    message << "Simulator: " << what << " of system " << leaf.system->GetSystemPathname()
            << " failed at t = " << context_->get_time() << ": " << status.message();
    throw std::runtime_error(message.str());
  }
  if (status.reached_termination() && !terminated_) {
    terminated_ = true;
    termination_.reason = SimulatorStatus::kReachedTermination;
    termination_.system = leaf.system->GetSystemPathname();
    termination_.message = status.message();
  }
}

void Simulator::Gather(Eigen::VectorXd* x) const {
  for (const Leaf& leaf : leaves_) {
    if (leaf.size > 0) {
      x->segment(leaf.offset, leaf.size) = leaf.context->get_continuous_state_vector();
    }
  }
}

void Simulator::Scatter(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (Leaf& leaf : leaves_) {
    if (leaf.size > 0) {
      leaf.context->get_mutable_continuous_state_vector() = x.segment(leaf.offset, leaf.size);
    }
  }
  context_->SetTime(t);
}

SimulatorStatus Simulator::Initialize() {
  leaves_.clear();
  periodic_.clear();
  per_step_updates_.clear();
  per_step_publishes_.clear();
  pending_updates_.clear();
  terminated_ = false;
  termination_ = SimulatorStatus();

  std::vector<std::pair<const LeafSystem*, Context*>> found;
  if (const auto* diagram = dynamic_cast<const Diagram*>(&system_)) {
    diagram->GetLeafSystems(context_.get(), &found);
  } else if (const auto* leaf = dynamic_cast<const LeafSystem*>(&system_)) {
    found.emplace_back(leaf, context_.get());
  } else {
    throw std::logic_error("Simulator: " + system_.GetSystemPathname() +
                           " is neither a Diagram nor a LeafSystem");
  }
  num_continuous_ = 0;
  leaves_.resize(found.size());
  for (size_t i = 0; i < found.size(); ++i) {
    Leaf& leaf = leaves_[i];
    leaf.system = found[i].first;
    leaf.context = found[i].second;
    leaf.offset = num_continuous_;
    leaf.size = leaf.system->num_continuous_states();
    leaf.derivatives.setZero(leaf.size);
    num_continuous_ += leaf.size;
    leaf.state_scratch = leaf.context->get_state();
    leaf.discrete_scratch = leaf.context->get_state().get_discrete_state();
  }

  std::vector<Pending> init_updates, init_publishes;
  for (size_t i = 0; i < leaves_.size(); ++i) {
    const int li = static_cast<int>(i);
    for (const Event& event : leaves_[i].system->events()) {
      switch (event.trigger) {
        case TriggerType::kPeriodic:
          periodic_.push_back({li, &event, 0});
          break;
        case TriggerType::kPerStep:
          (event.kind == EventKind::kPublish ? per_step_publishes_ : per_step_updates_)
              .push_back({li, &event});
          break;
        case TriggerType::kInitialization:
          (event.kind == EventKind::kPublish ? init_publishes : init_updates)
              .push_back({li, &event});
          break;
        case TriggerType::kWitness:
          break;
      }
    }
  }

  // Initialization events: unrestricted, then discrete, then publish.
  pending_updates_ = init_updates;
  std::vector<Pending> saved_per_step;
  saved_per_step.swap(per_step_updates_);
  ApplyUpdates();
  saved_per_step.swap(per_step_updates_);
  pending_updates_.clear();
  RunPublishes(init_publishes);

  // First occurrence of every periodic event at or after the start time.
  const double t0 = context_->get_time();
  publishes_.clear();
  for (Periodic& p : periodic_) {
    const double first = std::ceil((t0 - p.event->offset) / p.event->period);
    p.k = std::max<int64_t>(0, static_cast<int64_t>(first));
    while (p.next_time() < t0) ++p.k;
    while (p.k > 0 && p.event->offset + static_cast<double>(p.k - 1) * p.event->period >= t0) {
      --p.k;
    }
    if (p.next_time() == t0) {
      (p.event->kind == EventKind::kPublish ? publishes_ : pending_updates_)
          .push_back({p.leaf, p.event});
      ++p.k;
    }
  }
  for (const Pending& p : per_step_publishes_) publishes_.push_back(p);
  RunPublishes(publishes_);

  integrator_.reset();
  flattened_ = std::make_unique<Flattened>(this);
  if (num_continuous_ > 0) {
    switch (config_.integrator) {
      case IntegratorType::kCvodeBdf:
      case IntegratorType::kCvodeAdams:
        integrator_ = std::make_unique<CvodeIntegrator>(
            flattened_.get(), num_continuous_,
            config_.integrator == IntegratorType::kCvodeBdf ? CvodeIntegrator::Method::kBdf
                                                            : CvodeIntegrator::Method::kAdams,
            config_.relative_tolerance, config_.absolute_tolerance, config_.max_step_size);
        break;
      case IntegratorType::kRungeKutta4:
        integrator_ = std::make_unique<RungeKutta4Integrator>(flattened_.get(), num_continuous_,
                                                              config_.fixed_step_size);
        break;
    }
  }
  x_.setZero(num_continuous_);
  pending_updates_.reserve(per_step_updates_.size() + periodic_.size() + 16);
  publishes_.reserve(per_step_publishes_.size() + periodic_.size() + 16);
  initialized_ = true;
  needs_reset_ = true;
  previous_witnesses_.clear();

  RunMonitor();
  change_count_after_step_ = context_->change_count();
  termination_.time = context_->get_time();
  SimulatorStatus status = termination_;
  return status;
}

void Simulator::ApplyUpdates() {
  bool any = false;
  for (Leaf& leaf : leaves_) leaf.has_unrestricted = leaf.has_discrete = false;
  auto for_each_pending = [&](auto&& fn) {
    for (const Pending& p : pending_updates_) fn(p);
    for (const Pending& p : per_step_updates_) fn(p);
  };
  // Unrestricted updates, all computed from the same context, then applied.
  for_each_pending([&](const Pending& p) {
    if (p.event->kind != EventKind::kUnrestrictedUpdate) return;
    Leaf& leaf = leaves_[p.leaf];
    if (!leaf.has_unrestricted) {
      leaf.state_scratch.SetFrom(leaf.context->get_state());
      leaf.has_unrestricted = true;
    }
    HandleStatus(p.event->unrestricted_update(*leaf.context, &leaf.state_scratch), leaf,
                 "an unrestricted update");
  });
  for (Leaf& leaf : leaves_) {
    if (!leaf.has_unrestricted) continue;
    leaf.context->get_mutable_state().SetFrom(leaf.state_scratch);
    ++num_unrestricted_updates_;
    any = true;
  }
  // Discrete updates, computed from the context after the unrestricted ones.
  for_each_pending([&](const Pending& p) {
    if (p.event->kind != EventKind::kDiscreteUpdate) return;
    Leaf& leaf = leaves_[p.leaf];
    if (!leaf.has_discrete) {
      leaf.discrete_scratch.SetFrom(leaf.context->get_state().get_discrete_state());
      leaf.has_discrete = true;
    }
    HandleStatus(p.event->discrete_update(*leaf.context, &leaf.discrete_scratch), leaf,
                 "a discrete update");
  });
  for (Leaf& leaf : leaves_) {
    if (!leaf.has_discrete) continue;
    for (int g = 0; g < leaf.discrete_scratch.num_groups(); ++g) {
      leaf.context->get_mutable_discrete_state(g) = leaf.discrete_scratch.get_value(g);
    }
    ++num_discrete_updates_;
    any = true;
  }
  if (any) needs_reset_ = true;
}

void Simulator::RunMonitor() {
  if (!monitor_ || terminated_) return;
  const EventStatus status = monitor_(*context_);
  if (status.failed()) {
    throw std::runtime_error("Simulator: monitor failed at t = " +
                             std::to_string(context_->get_time()) + ": " + status.message());
  }
  if (status.reached_termination()) {
    terminated_ = true;
    termination_.reason = SimulatorStatus::kReachedTermination;
    termination_.system = "monitor";
    termination_.message = status.message();
  }
}

void Simulator::RunPublishes(const std::vector<Pending>& events) {
  for (const Pending& p : events) {
    if (!p.event->publish) continue;
    HandleStatus(p.event->publish(*leaves_[p.leaf].context), leaves_[p.leaf], "a publish event");
    ++num_publishes_;
  }
}

void Simulator::EvalWitnesses(Eigen::VectorXd* values) const {
  for (size_t i = 0; i < witnesses_.size(); ++i) {
    (*values)(static_cast<int>(i)) =
        witnesses_[i].second->CalcWitnessValue(*leaves_[witnesses_[i].first].context);
  }
}

void Simulator::CollectWitnesses() {
  witnesses_.clear();
  for (size_t i = 0; i < leaves_.size(); ++i) {
    witness_scratch_.clear();
    leaves_[i].system->GetWitnessFunctions(*leaves_[i].context, &witness_scratch_);
    for (const WitnessFunction* w : witness_scratch_) {
      witnesses_.emplace_back(static_cast<int>(i), w);
    }
  }
  if (witnesses_ != previous_witnesses_) {
    previous_witnesses_ = witnesses_;
    directions_.clear();
    for (const auto& w : witnesses_) directions_.push_back(w.second->direction());
    w_start_.resize(static_cast<int>(witnesses_.size()));
    w_end_.resize(w_start_.size());
    needs_reset_ = true;
  }
}

SimulatorStatus Simulator::AdvanceTo(double t_final) {
  if (!initialized_) Initialize();
  if (terminated_) return termination_;
  if (t_final < context_->get_time()) {
    throw std::invalid_argument("Simulator::AdvanceTo: t_final " + std::to_string(t_final) +
                                " is before the current time " +
                                std::to_string(context_->get_time()));
  }
  int zero_length_steps = 0;
  while (context_->get_time() < t_final) {
    const double t_start = context_->get_time();
    if (context_->change_count() != change_count_after_step_) needs_reset_ = true;

    // 1-2. Updates due now. Without continuous state, witness functions can
    // only change here (and with time): a crossing caused by these updates
    // triggers its event now, at the same time.
    CollectWitnesses();
    const bool discrete_witnesses = num_continuous_ == 0 && !witnesses_.empty();
    if (discrete_witnesses) EvalWitnesses(&w_start_);
    ApplyUpdates();
    pending_updates_.clear();
    if (discrete_witnesses) {
      EvalWitnesses(&w_end_);
      for (size_t i = 0; i < witnesses_.size(); ++i) {
        const int index = static_cast<int>(i);
        if (!witnesses_[i].second->IsTriggered(w_start_(index), w_end_(index))) continue;
        ++num_witness_triggers_;
        const Event& event = witnesses_[i].second->event();
        if (event.kind == EventKind::kPublish) {
          publishes_.assign(1, {witnesses_[i].first, &event});
          RunPublishes(publishes_);
        } else {
          pending_updates_.push_back({witnesses_[i].first, &event});
        }
      }
      if (!pending_updates_.empty()) {
        // Only the witness events: per-step updates already ran this step.
        per_step_swap_.swap(per_step_updates_);
        ApplyUpdates();
        per_step_swap_.swap(per_step_updates_);
        pending_updates_.clear();
      }
    }
    // An update that ends the simulation ends it now, at this time.
    if (terminated_) {
      termination_.time = context_->get_time();
      change_count_after_step_ = context_->change_count();
      return termination_;
    }

    // 3. Integrate to the next timed event or the boundary.
    double t_next = t_final;
    for (const Periodic& p : periodic_) t_next = std::min(t_next, p.next_time());
    CollectWitnesses();
    double t_reached = t_next;
    triggered_.clear();
    if (num_continuous_ > 0) {
      if (needs_reset_) {
        Gather(&x_);
        integrator_->Reset(t_start, x_, directions_);
      }
      t_reached = integrator_->IntegrateTo(t_next, &x_, &triggered_);
      Scatter(t_reached, x_);
    } else {
      // No continuous state: between updates witnesses can only change with
      // time; such crossings are reported at the end of the step.
      if (!witnesses_.empty()) EvalWitnesses(&w_start_);
      context_->SetTime(t_next);
      if (!witnesses_.empty()) {
        EvalWitnesses(&w_end_);
        for (size_t i = 0; i < witnesses_.size(); ++i) {
          const int index = static_cast<int>(i);
          if (witnesses_[i].second->IsTriggered(w_start_(index), w_end_(index))) {
            triggered_.push_back(index);
          }
        }
      }
    }
    needs_reset_ = false;
    ++num_steps_;
    zero_length_steps = (t_reached == t_start) ? zero_length_steps + 1 : 0;
    if (zero_length_steps > 1000) {
      throw std::runtime_error("Simulator: no progress past t = " + std::to_string(t_start) +
                               " after 1000 steps (a witness function keeps triggering: "
                               "Zeno behavior?)");
    }

    // 4. Events at the end of the step.
    publishes_.clear();
    for (Periodic& p : periodic_) {
      if (p.next_time() != t_reached) continue;
      (p.event->kind == EventKind::kPublish ? publishes_ : pending_updates_)
          .push_back({p.leaf, p.event});
      ++p.k;
    }
    for (int index : triggered_) {
      const auto& [leaf, witness] = witnesses_[index];
      ++num_witness_triggers_;
      const Event& event = witness->event();
      if (event.kind == EventKind::kPublish) {
        publishes_.push_back({leaf, &event});
      } else {
        pending_updates_.push_back({leaf, &event});
      }
    }
    for (const Pending& p : per_step_publishes_) publishes_.push_back(p);
    RunPublishes(publishes_);
    change_count_after_step_ = context_->change_count();

    // 5. Monitor.
    RunMonitor();
    if (terminated_) {
      termination_.time = context_->get_time();
      return termination_;
    }
  }
  SimulatorStatus status;
  status.time = context_->get_time();
  return status;
}

}  // namespace hpomdp
