#include "hpomdp/planners/belief_dynamics.h"

#include <stdexcept>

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

std::unique_ptr<BeliefDynamicsWorkspace> BeliefDynamics::MakeWorkspace() const {
  std::unique_ptr<BeliefDynamicsWorkspace> ws = DoMakeWorkspace();
  ws->next = Eigen::VectorXd::Zero(nb_);
  ws->Fb = Eigen::MatrixXd::Zero(nb_, nb_);
  ws->Fu = Eigen::MatrixXd::Zero(nb_, m_);
  ws->mode_weights = Eigen::VectorXd::Zero(num_modes_);
  return ws;
}

std::unique_ptr<BeliefDynamicsWorkspace> BeliefDynamics::DoMakeWorkspace() const {
  return std::make_unique<BeliefDynamicsWorkspace>();
}

void BeliefDynamics::CheckSizes(const char* what, const Eigen::Ref<const Eigen::VectorXd>& b,
                                const Eigen::Ref<const Eigen::VectorXd>& u,
                                const void* ws) const {
  if (b.size() != nb_ || u.size() != m_) {
    throw std::invalid_argument(std::string("BeliefDynamics::") + what + ": belief has size " +
                                std::to_string(b.size()) + " (expected " + std::to_string(nb_) +
                                ") and control has size " + std::to_string(u.size()) +
                                " (expected " + std::to_string(m_) + ")");
  }
  if (ws == nullptr) {
    throw std::invalid_argument(std::string("BeliefDynamics::") + what + ": null workspace");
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

}  // namespace hpomdp
