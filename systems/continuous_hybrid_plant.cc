#include "hpomdp/systems/continuous_hybrid_plant.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hpomdp {

ContinuousHybridPlant::ContinuousHybridPlant(HybridModel model, Eigen::VectorXd initial_state)
    : model_(std::move(model)) {
  const int n = model_.num_states();
  if (initial_state.size() != n) {
    throw std::invalid_argument("ContinuousHybridPlant: initial_state has size " +
                                std::to_string(initial_state.size()) + ", the model has " +
                                std::to_string(n) + " states");
  }
  const int Q = model_.num_modes();
  for (int q = 0; q < Q; ++q) {
    const auto& region = model_.mode(q).region;
    if (region && region->kind() == GuardKind::kPredicate) {
      throw std::invalid_argument("ContinuousHybridPlant: the region of mode '" +
                                  model_.mode_name(q) + "' is a predicate (" + region->Describe() +
                                  "); crossings can only be located for boxes and polytopes");
    }
  }
  const int initial_mode = ModeOf(initial_state, "initial_state");
  DeclareVectorInputPort("u", model_.num_inputs());
  DeclareContinuousState(initial_state);
  DeclareDiscreteState(Eigen::VectorXd::Constant(1, initial_mode));
  DeclareVectorOutputPort("state", n, &ContinuousHybridPlant::CalcState, kContinuousStateTicket);
  DeclareVectorOutputPort("mode", 1, &ContinuousHybridPlant::CalcMode, kDiscreteStateTicket);
  // A state set in the context before the simulation starts gets its mode here.
  DeclareInitializationUnrestrictedUpdateEvent(&ContinuousHybridPlant::RecordActiveMode);
  crossings_.resize(Q);
  for (int q = 0; q < Q; ++q) {
    for (int r = 0; r < Q; ++r) {
      if (r == q || model_.HasEdge(q, r)) AddFaceWitnesses(q, r);
    }
  }
}

void ContinuousHybridPlant::AddFaceWitnesses(int q, int r) {
  const auto& region = model_.mode(r).region;
  if (!region) return;  // the default mode is entered by leaving another one
  const GuardSet set = *region;
  const bool entering = (r != q);
  const int n = model_.num_states();
  // Each face is a half-space a'x <= beta of the region.
  struct Face {
    Eigen::VectorXd a;
    double beta;
    std::string label;
  };
  std::vector<Face> faces;
  if (set.kind() == GuardKind::kBox) {
    for (int i = 0; i < n; ++i) {
      for (const bool lower : {true, false}) {
        const double bound = lower ? set.lower()(i) : set.upper()(i);
        if (!std::isfinite(bound)) continue;
        Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
        a(i) = lower ? -1.0 : 1.0;
        std::ostringstream label;
        label << "x[" << i << "] = " << bound;
        faces.push_back({std::move(a), lower ? -bound : bound, label.str()});
      }
    }
  } else {
    for (int j = 0; j < set.A().rows(); ++j) {
      faces.push_back({set.A().row(j).transpose(), set.b()(j), "face " + std::to_string(j)});
    }
  }
  for (Face& face : faces) {
    // Entering: a'x - beta > 0 (outside the face) going to <= 0. Leaving: the reverse.
    const double sign = entering ? 1.0 : -1.0;
    auto calc = [a = face.a, beta = face.beta, sign](const Context& c) {
      return sign * (a.dot(c.get_continuous_state_vector()) - beta);
    };
    Event event;
    event.kind = EventKind::kUnrestrictedUpdate;
    event.trigger = TriggerType::kWitness;
    event.unrestricted_update = [this, q, r, entering, set](const Context& c, State* s) {
      const Eigen::VectorXd& x = c.get_continuous_state_vector();
      if (entering) {
        // The face may have been crossed beside the region: then nothing changes.
        if (set.Contains(x)) s->get_mutable_discrete_state(0)(0) = r;
        return EventStatus::Succeeded();
      }
      const int next = ModeOutside(q, x);
      if (next < 0) {
        std::ostringstream message;
        message << "the state left the region of mode '" << model_.mode_name(q) << "' at x = ["
                << x.transpose() << "] into no region, and the model has no default mode";
        return EventStatus::Failed(message.str());
      }
      s->get_mutable_discrete_state(0)(0) = next;
      return EventStatus::Succeeded();
    };
    crossings_[q].push_back(std::make_unique<WitnessFunction>(
        this, (entering ? "enter " : "leave ") + model_.mode_name(r) + " at " + face.label,
        WitnessDirection::kPositiveThenNonPositive, calc, std::move(event)));
  }
}

int ContinuousHybridPlant::ModeOf(const Eigen::VectorXd& x, const char* what) const {
  try {
    return model_.ActiveMode(x);
  } catch (const std::runtime_error&) {
    std::ostringstream message;
    message << "ContinuousHybridPlant: " << what << " [" << x.transpose()
            << "] lies in no mode's region and the model has no default mode";
    throw std::invalid_argument(message.str());
  }
}

int ContinuousHybridPlant::ModeOutside(int q, const Eigen::VectorXd& x) const {
  // x is on the boundary of q's region, which still contains it (regions are
  // closed): a neighbor that also contains it is the one entered.
  for (int r = 0; r < model_.num_modes(); ++r) {
    if (r == q) continue;
    const auto& region = model_.mode(r).region;
    if (region && region->Contains(x)) return r;
  }
  return model_.default_mode();
}

int ContinuousHybridPlant::GetMode(const Context& context) const {
  ValidateContext(context);
  return static_cast<int>(context.get_discrete_state(0)(0));
}

void ContinuousHybridPlant::SetState(Context* context, const Eigen::VectorXd& x) const {
  ValidateContext(*context);
  if (x.size() != model_.num_states()) {
    throw std::invalid_argument("ContinuousHybridPlant::SetState: state has size " +
                                std::to_string(x.size()) + ", expected " +
                                std::to_string(model_.num_states()));
  }
  const int mode = ModeOf(x, "state");
  context->get_mutable_continuous_state_vector() = x;
  context->get_mutable_discrete_state(0)(0) = mode;
}

void ContinuousHybridPlant::DoCalcTimeDerivatives(const Context& context,
                                                  Eigen::VectorXd* xdot) const {
  const int q = static_cast<int>(context.get_discrete_state(0)(0));
  model_.CalcDynamics(q, context.get_continuous_state_vector(), control_input().Eval(context),
                      xdot);
}

void ContinuousHybridPlant::DoGetWitnessFunctions(
    const Context& context, std::vector<const WitnessFunction*>* witnesses) const {
  const int q = static_cast<int>(context.get_discrete_state(0)(0));
  for (const auto& w : crossings_[q]) witnesses->push_back(w.get());
}

void ContinuousHybridPlant::CalcState(const Context& context, Eigen::VectorXd* x) const {
  *x = context.get_continuous_state_vector();
}

void ContinuousHybridPlant::CalcMode(const Context& context, Eigen::VectorXd* mode) const {
  (*mode)(0) = context.get_discrete_state(0)(0);
}

EventStatus ContinuousHybridPlant::RecordActiveMode(const Context& context, State* state) const {
  const Eigen::VectorXd& x = context.get_continuous_state_vector();
  const int q = model_.ActiveMode(x);  // throws std::runtime_error if x is in no mode
  state->get_mutable_discrete_state(0)(0) = q;
  return EventStatus::Succeeded();
}

}  // namespace hpomdp
