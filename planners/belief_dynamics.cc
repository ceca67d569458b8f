#include "hpomdp/planners/belief_dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace hpomdp {

BeliefDynamics::BeliefDynamics(int state_size, int control_size, int num_modes)
    : n_(state_size), m_(control_size), nb_(BeliefVectorSize(state_size)), num_modes_(num_modes) {
  if (state_size < 1 || control_size < 1 || num_modes < 1) {
    throw std::invalid_argument("BeliefDynamics: state size " + std::to_string(state_size) +
                                ", control size " + std::to_string(control_size) +
                                " and mode count " + std::to_string(num_modes) +
                                " must all be at least 1");
  }
}

std::string BeliefDynamics::mode_name(int q) const {
  if (q < 0 || q >= num_modes_) {
    throw std::invalid_argument("BeliefDynamics::mode_name: mode " + std::to_string(q) +
                                " is out of range [0, " + std::to_string(num_modes_) + ")");
  }
  return "mode" + std::to_string(q);
}

BeliefDynamicsWorkspace::BeliefDynamicsWorkspace(int belief_size, int control_size, int num_modes,
                                                 std::any buffers)
    : next(Eigen::VectorXd::Zero(belief_size)),
      Fb(Eigen::MatrixXd::Zero(belief_size, belief_size)),
      Fu(Eigen::MatrixXd::Zero(belief_size, control_size)),
      mode_weights(Eigen::VectorXd::Zero(num_modes)),
      hessian(Eigen::MatrixXd::Zero(belief_size + control_size, belief_size + control_size)),
      output_hessians(belief_size, hessian),
      buffers_(std::move(buffers)),
      fd_b_(Eigen::VectorXd::Zero(belief_size)),
      fd_u_(Eigen::VectorXd::Zero(control_size)),
      fd_grad_(Eigen::VectorXd::Zero(belief_size + control_size)),
      fd_center_(Eigen::VectorXd::Zero(belief_size + control_size)),
      unit_(Eigen::VectorXd::Zero(belief_size)) {}

BeliefDynamicsWorkspace BeliefDynamics::MakeWorkspace() const {
  return BeliefDynamicsWorkspace(nb_, m_, num_modes_, DoMakeBuffers());
}

std::any BeliefDynamics::DoMakeBuffers() const { return {}; }

void BeliefDynamics::CheckSizes(const char* what, const Eigen::Ref<const Eigen::VectorXd>& b,
                                const Eigen::Ref<const Eigen::VectorXd>& u,
                                const BeliefDynamicsWorkspace* ws) const {
  if (b.size() != nb_ || u.size() != m_) {
    throw std::invalid_argument(std::string("BeliefDynamics::") + what + ": belief has size " +
                                std::to_string(b.size()) + " (expected " + std::to_string(nb_) +
                                ") and control has size " + std::to_string(u.size()) +
                                " (expected " + std::to_string(m_) + ")");
  }
  if (ws == nullptr) {
    throw std::invalid_argument(std::string("BeliefDynamics::") + what + ": null workspace");
  }
  if (ws->next.size() != nb_ || ws->Fu.cols() != m_ || ws->mode_weights.size() != num_modes_) {
    throw std::logic_error(std::string("BeliefDynamics::") + what +
                           ": workspace not made by this model's MakeWorkspace()");
  }
}

void BeliefDynamics::Calc(const Eigen::Ref<const Eigen::VectorXd>& b,
                          const Eigen::Ref<const Eigen::VectorXd>& u,
                          BeliefDynamicsWorkspace* ws) const {
  CheckSizes("Calc", b, u, ws);
  DoCalc(b, u, ws);
}

void BeliefDynamics::CalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                              const Eigen::Ref<const Eigen::VectorXd>& u,
                              BeliefDynamicsWorkspace* ws) const {
  CheckSizes("CalcDiff", b, u, ws);
  DoCalcDiff(b, u, ws);
}

void BeliefDynamics::CalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>& b,
                                     Eigen::VectorXd* w) const {
  if (b.size() != nb_ || w == nullptr) {
    throw std::invalid_argument("BeliefDynamics::CalcModeWeights: belief has size " +
                                std::to_string(b.size()) + " (expected " + std::to_string(nb_) +
                                ")");
  }
  w->resize(num_modes_);
  DoCalcModeWeights(b, w);
}

void BeliefDynamics::CalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                         const Eigen::Ref<const Eigen::VectorXd>& u,
                                         const Eigen::Ref<const Eigen::VectorXd>& w,
                                         BeliefDynamicsWorkspace* ws) const {
  CheckSizes("CalcWeightedHessian", b, u, ws);
  if (w.size() != nb_) {
    throw std::invalid_argument("BeliefDynamics::CalcWeightedHessian: weight has size " +
                                std::to_string(w.size()) + " (expected " + std::to_string(nb_) +
                                ")");
  }
  DoCalcWeightedHessian(b, u, w, ws);
}

void BeliefDynamics::CalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                                     const Eigen::Ref<const Eigen::VectorXd>& u,
                                     BeliefDynamicsWorkspace* ws) const {
  CheckSizes("CalcSecondOrder", b, u, ws);
  DoCalcSecondOrder(b, u, ws);
}

void BeliefDynamics::DoCalcSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                                       const Eigen::Ref<const Eigen::VectorXd>& u,
                                       BeliefDynamicsWorkspace* ws) const {
  for (int r = 0; r < nb_; ++r) {
    ws->unit_.setUnit(r);
    DoCalcWeightedHessian(b, u, ws->unit_, ws);
    ws->output_hessians[r] = ws->hessian;
  }
  DoCalcDiff(b, u, ws);
}

void BeliefDynamics::DoCalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                           const Eigen::Ref<const Eigen::VectorXd>& u,
                                           const Eigen::Ref<const Eigen::VectorXd>& w,
                                           BeliefDynamicsWorkspace* ws) const {
  constexpr double kRelativeStep = 1e-7;
  const int nz = nb_ + m_;
  DoCalcDiff(b, u, ws);  // the gradient at (b, u)
  ws->fd_center_.head(nb_).noalias() = ws->Fb.transpose() * w;
  ws->fd_center_.tail(m_).noalias() = ws->Fu.transpose() * w;
  for (int k = 0; k < nz; ++k) {
    const double z = k < nb_ ? b(k) : u(k - nb_);
    const double h = kRelativeStep * (1.0 + std::abs(z));  // > 0: a variance only grows
    ws->fd_b_ = b;
    ws->fd_u_ = u;
    if (k < nb_) {
      ws->fd_b_(k) += h;
    } else {
      ws->fd_u_(k - nb_) += h;
    }
    DoCalcDiff(ws->fd_b_, ws->fd_u_, ws);
    ws->fd_grad_.head(nb_).noalias() = ws->Fb.transpose() * w;
    ws->fd_grad_.tail(m_).noalias() = ws->Fu.transpose() * w;
    ws->hessian.col(k) = (ws->fd_grad_ - ws->fd_center_) / h;
  }
  for (int j = 0; j < nz; ++j) {
    for (int i = j + 1; i < nz; ++i) {
      ws->hessian(i, j) = ws->hessian(j, i) = 0.5 * (ws->hessian(i, j) + ws->hessian(j, i));
    }
  }
}

}  // namespace hpomdp
