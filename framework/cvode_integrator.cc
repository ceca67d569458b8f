#include "hpomdp/framework/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

void Check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string("CVODE: ") + call +
                             " failed: " + CVodeGetReturnFlagName(flag));
  }
}

}  // namespace

struct CvodeIntegrator::Impl {
  IntegrableSystem* system = nullptr;
  int n = 0;
  Method method = Method::kBdf;
  double rtol = 1e-8;
  double atol = 1e-10;
  double max_step = 0.0;
  SUNContext sunctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver solver = nullptr;
  void* mem = nullptr;
  int num_roots = 0;
  std::vector<int> root_info;
  std::vector<int> directions;

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->n);
    Eigen::Map<Eigen::VectorXd> xdot(N_VGetArrayPointer(ydot), self->n);
    try {
      self->system->CalcDerivatives(t, x, xdot);
    } catch (...) {
      return -1;  // unrecoverable; CVODE reports CV_RHSFUNC_FAIL
    }
    return 0;
  }

  static int Roots(sunrealtype t, N_Vector y, sunrealtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), self->n);
    Eigen::Map<Eigen::VectorXd> g(gout, self->num_roots);
    try {
      self->system->CalcWitnesses(t, x, g);
    } catch (...) {
      return -1;
    }
    return 0;
  }

  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (jacobian != nullptr) SUNMatDestroy(jacobian);
    if (y != nullptr) N_VDestroy(y);
    if (sunctx != nullptr) SUNContext_Free(&sunctx);
  }
};

CvodeIntegrator::CvodeIntegrator(IntegrableSystem* system, int num_states, Method method,
                                 double relative_tolerance, double absolute_tolerance,
                                 double max_step_size)
    : impl_(std::make_unique<Impl>()) {
  if (num_states <= 0) throw std::logic_error("CvodeIntegrator: needs continuous state");
  impl_->system = system;
  impl_->n = num_states;
  impl_->method = method;
  impl_->rtol = relative_tolerance;
  impl_->atol = absolute_tolerance;
  impl_->max_step = max_step_size;
  Check(SUNContext_Create(nullptr, &impl_->sunctx), "SUNContext_Create");
  impl_->y = N_VNew_Serial(num_states, impl_->sunctx);
  impl_->mem = CVodeCreate(method == Method::kBdf ? CV_BDF : CV_ADAMS, impl_->sunctx);
  if (impl_->y == nullptr || impl_->mem == nullptr) {
    throw std::runtime_error("CVODE: could not allocate the integrator");
  }
  N_VConst(0.0, impl_->y);
  Check(CVodeInit(impl_->mem, &Impl::Rhs, 0.0, impl_->y), "CVodeInit");
  Check(CVodeSetUserData(impl_->mem, impl_.get()), "CVodeSetUserData");
  Check(CVodeSStolerances(impl_->mem, impl_->rtol, impl_->atol), "CVodeSStolerances");
  impl_->jacobian = SUNDenseMatrix(num_states, num_states, impl_->sunctx);
  impl_->solver = SUNLinSol_Dense(impl_->y, impl_->jacobian, impl_->sunctx);
  Check(CVodeSetLinearSolver(impl_->mem, impl_->solver, impl_->jacobian), "CVodeSetLinearSolver");
  Check(CVodeSetMaxNumSteps(impl_->mem, 1000000), "CVodeSetMaxNumSteps");
  Check(CVodeSetNoInactiveRootWarn(impl_->mem), "CVodeSetNoInactiveRootWarn");
  if (max_step_size > 0) Check(CVodeSetMaxStep(impl_->mem, max_step_size), "CVodeSetMaxStep");
}

CvodeIntegrator::~CvodeIntegrator() = default;

void CvodeIntegrator::Reset(double t0, const Eigen::VectorXd& x0,
                            const std::vector<WitnessDirection>& directions) {
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n) = x0;
  Check(CVodeReInit(impl_->mem, t0, impl_->y), "CVodeReInit");
  const int count = static_cast<int>(directions.size());
  if (count != impl_->num_roots) {
    Check(CVodeRootInit(impl_->mem, count, count > 0 ? &Impl::Roots : nullptr), "CVodeRootInit");
    impl_->num_roots = count;
    impl_->root_info.resize(count);
    impl_->directions.resize(count);
  }
  if (count > 0) {
    for (int i = 0; i < count; ++i) {
      switch (directions[i]) {
        case WitnessDirection::kPositiveThenNonPositive:
          impl_->directions[i] = -1;
          break;
        case WitnessDirection::kNegativeThenNonNegative:
          impl_->directions[i] = 1;
          break;
        case WitnessDirection::kCrossesZero:
          impl_->directions[i] = 0;
          break;
      }
    }
    Check(CVodeSetRootDirection(impl_->mem, impl_->directions.data()), "CVodeSetRootDirection");
  }
}

double CvodeIntegrator::IntegrateTo(double t_target, Eigen::VectorXd* x,
                                    std::vector<int>* triggered) {
  triggered->clear();
  Check(CVodeSetStopTime(impl_->mem, t_target), "CVodeSetStopTime");
  sunrealtype t_reached = 0.0;
  const int flag = CVode(impl_->mem, t_target, impl_->y, &t_reached, CV_NORMAL);
  Check(flag, "CVode");
  *x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->n);
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(impl_->mem, impl_->root_info.data()), "CVodeGetRootInfo");
    for (int i = 0; i < impl_->num_roots; ++i) {
      if (impl_->root_info[i] != 0) triggered->push_back(i);
    }
    return t_reached;
  }
  return t_target;  // CVODE stops exactly at tstop
}

long CvodeIntegrator::num_derivative_evaluations() const {
  long count = 0;
  CVodeGetNumRhsEvals(impl_->mem, &count);
  return count;
}

}  // namespace hpomdp
