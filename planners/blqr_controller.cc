#include "hpomdp/planners/blqr_controller.h"

#include <stdexcept>

namespace hpomdp {

BlqrController::BlqrController(HybridModel model, BlqrControllerOptions options)
    : model_(std::move(model)),
      blqr_(options.Q, options.R, options.Q_final, options.u_lower, options.u_upper) {
  if (!model_.all_affine()) {
    throw std::invalid_argument("BlqrController: the model must have affine modes");
  }
  const int n = model_.num_states();
  const int m = model_.num_inputs();
  DeclareAbstractInputPort("belief", HybridBelief(1, n, model_.num_modes()));
  DeclareAbstractInputPort("plan", BeliefPlan{});
  DeclareVectorInputPort("plan_step", 1);
  DeclareDiscreteState(Eigen::VectorXd::Zero(m));
  workspace_index_ = DeclareCacheEntry(Workspace{});
  DeclareVectorOutputPort("u", m, &BlqrController::CalcControl, kDiscreteStateTicket);
  DeclarePeriodicDiscreteUpdateEvent(options.period, options.offset, &BlqrController::Update);
}

EventStatus BlqrController::Update(const Context& context, DiscreteValues* next) const {
  const auto& plan = plan_input().Eval<BeliefPlan>(context);
  const int t0 = static_cast<int>(plan_step_input().Eval(context)(0));
  Eigen::VectorXd& u = next->get_mutable_value(0);
  if (t0 < 0 || t0 >= plan.horizon()) {
    u.setZero();
    return EventStatus::Succeeded();
  }
  const int remaining = plan.horizon() - t0;
  auto& ws = get_mutable_cache_value<Workspace>(context, workspace_index_);
  ws.A.resize(remaining);
  ws.B.resize(remaining);
  for (int i = 0; i < remaining; ++i) {
    const AffineDynamics& f = model_.affine_dynamics(plan.MostLikelyMode(t0 + i));
    ws.A[i] = f.A;
    ws.B[i] = f.B;
  }
  blqr_.ComputeGains(ws.A, ws.B, &ws.gains);
  const auto& belief = belief_input().Eval<HybridBelief>(context);
  belief.CalcMixtureMean(&ws.mean);  // into the workspace: no temporary per step
  blqr_.CalcControl(ws.gains, 0, ws.mean, plan.means[t0], plan.controls[t0], &u);
  return EventStatus::Succeeded();
}

void BlqrController::CalcControl(const Context& context, Eigen::VectorXd* u) const {
  *u = context.get_discrete_state(0);
}

}  // namespace hpomdp
