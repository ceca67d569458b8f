#include "hpomdp/estimators/guard_monitor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hpomdp/estimators/hybrid_belief.h"

namespace hpomdp {

double GuardMonitor::BoxWitness(const GuardSet& box, const Eigen::VectorXd& x) {
  const Eigen::VectorXd below = box.lower() - x;
  const Eigen::VectorXd above = x - box.upper();
  return below.cwiseMax(above).maxCoeff();
}

GuardMonitor::GuardMonitor(HybridModel model, Input input, TransitionOptions options)
    : model_(std::move(model)), input_(input), transition_(model_, options) {
  const int n = model_.num_states();
  const int Q = model_.num_modes();
  if (input_ == Input::kState) {
    DeclareVectorInputPort("state", n);
    DeclareDiscreteState(Eigen::VectorXd::Constant(1, -1.0));  // recorded mode; -1 before init
    DeclareVectorOutputPort("mode", 1, &GuardMonitor::CalcMode, kInputsTicket);
    DeclareInitializationUnrestrictedUpdateEvent(&GuardMonitor::Initialize);
    // While the recorded mode is q: witnesses for entering each neighbor's box and for leaving
    // q's own box, one per finite face of the box. A face function (x_i - bound, signed) is
    // monotone along straight motion, so CVODE sees its sign change even when a whole passage
    // through a box fits in one integration step; the largest bound violation (BoxWitness) goes
    // + -> - -> + there and such a crossing would be missed. Crossing an entering face counts
    // only where the box contains the state; crossing a face of q's box outward leaves q.
    crossings_.resize(Q);
    for (int q = 0; q < Q; ++q) {
      for (int r = 0; r < Q; ++r) {
        const auto& region = model_.mode(r).region;
        if (!region || region->kind() != GuardKind::kBox) continue;
        if (r != q && !model_.HasEdge(q, r)) continue;
        const bool entering = (r != q);
        const GuardSet box = *region;
        for (int i = 0; i < n; ++i) {
          for (const bool lower_face : {true, false}) {
            const double bound = lower_face ? box.lower()(i) : box.upper()(i);
            if (!std::isfinite(bound)) continue;
            // Positive on the side the crossing comes from: below a lower face when entering,
            // above it when leaving (and the reverse for an upper face).
            const double sign = (lower_face == entering) ? -1.0 : 1.0;
            auto calc = [this, i, bound, sign](const Context& c) {
              return sign * (state_input().Eval(c)(i) - bound);
            };
            Event event;
            event.kind = EventKind::kUnrestrictedUpdate;
            event.trigger = TriggerType::kWitness;
            // Entering r records r; leaving q records the mode found just outside q.
            event.unrestricted_update = [this, q, r, entering, box](const Context& c, State* s) {
              const Eigen::VectorXd& x = state_input().Eval(c);
              if (entering) {
                if (box.Contains(x)) s->get_mutable_discrete_state(0)(0) = r;
              } else {
                s->get_mutable_discrete_state(0)(0) = ModeOutside(q, x);
              }
              return EventStatus::Succeeded();
            };
            std::ostringstream description;
            description << (entering ? "enter " : "leave ") << model_.mode_name(r) << " at x[" << i
                        << "] = " << bound;
            crossings_[q].push_back(std::make_unique<WitnessFunction>(
                this, description.str(), WitnessDirection::kPositiveThenNonPositive, calc,
                std::move(event)));
          }
        }
      }
    }
  } else {
    DeclareAbstractInputPort("belief", HybridBelief(1, n, Q));
    workspace_index_ = DeclareCacheEntry(transition_.MakeWorkspace<double>());
    DeclareVectorOutputPort("confidence", Q, &GuardMonitor::CalcConfidence, kInputsTicket);
  }
}

const InputPort& GuardMonitor::state_input() const {
  if (input_ != Input::kState) {
    throw std::logic_error("GuardMonitor " + GetSystemPathname() +
                           " watches a belief, not a state");
  }
  return get_input_port(0);
}

const InputPort& GuardMonitor::belief_input() const {
  if (input_ != Input::kBelief) {
    throw std::logic_error("GuardMonitor " + GetSystemPathname() +
                           " watches a state, not a belief");
  }
  return get_input_port(0);
}

int GuardMonitor::GetRecordedMode(const Context& context) const {
  ValidateContext(context);
  return static_cast<int>(context.get_discrete_state(0)(0));
}

void GuardMonitor::CalcMode(const Context& context, Eigen::VectorXd* mode) const {
  (*mode)(0) = model_.ActiveMode(state_input().Eval(context));
}

void GuardMonitor::CalcConfidence(const Context& context, Eigen::VectorXd* confidence) const {
  const auto& belief = belief_input().Eval<HybridBelief>(context);
  auto& ws = get_mutable_cache_value<RegionMassWorkspace<double>>(context, workspace_index_);
  confidence->setZero();
  Eigen::VectorXd masses(model_.num_modes());
  for (int l = 0; l < belief.num_components(); ++l) {
    transition_.CalcModeMasses<double>(belief.mean(l), belief.covariance(l), &ws, &masses);
    *confidence += belief.weight(l) * masses;
  }
}

void GuardMonitor::DoGetWitnessFunctions(const Context& context,
                                         std::vector<const WitnessFunction*>* witnesses) const {
  if (input_ != Input::kState) return;
  const int q = static_cast<int>(context.get_discrete_state(0)(0));
  if (q < 0) return;
  for (const auto& w : crossings_[q]) witnesses->push_back(w.get());
}

int GuardMonitor::ModeOutside(int q, const Eigen::VectorXd& x) const {
  // x is on the boundary of q's region, which still contains it (regions are
  // closed): look for a neighbor that also contains it, else the default mode.
  for (int r = 0; r < model_.num_modes(); ++r) {
    if (r == q) continue;
    const auto& region = model_.mode(r).region;
    if (region && region->Contains(x)) return r;
  }
  return model_.default_mode() >= 0 ? model_.default_mode() : q;
}

EventStatus GuardMonitor::RecordMode(const Context& context, State* state) const {
  state->get_mutable_discrete_state(0)(0) = model_.ActiveMode(state_input().Eval(context));
  return EventStatus::Succeeded();
}

EventStatus GuardMonitor::Initialize(const Context& context, State* state) const {
  return RecordMode(context, state);
}

}  // namespace hpomdp
