#include "hpomdp/planners/ipopt/ipopt_solve.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hpomdp/framework/thread_cpu_time.h"

namespace hpomdp {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// MUMPS (the linear solver of Debian's Ipopt 3.11) keeps global state and is not
// thread-safe, and Ipopt 3.11 has no lock of its own around it.
std::mutex& IpoptMutex() {
  static std::mutex mutex;
  return mutex;
}

// The process-wide Ipopt lock of one solve: held while Ipopt's own code runs (MUMPS included),
// released inside the NLP callbacks (belief dynamics, derivatives, Hessian: only this solve's
// workspace), so that the callbacks of one solve run in parallel with another solve's Ipopt
// code. Sums the time spent waiting for it.
class IpoptLock {
 public:
  IpoptLock() : lock_(IpoptMutex(), std::defer_lock) { Acquire(); }
  void Acquire() {
    const Clock::time_point before = Clock::now();
    lock_.lock();
    wait_s_ += Seconds(Clock::now() - before);
  }
  void Release() { lock_.unlock(); }
  double wait_s() const { return wait_s_; }

 private:
  std::unique_lock<std::mutex> lock_;
  double wait_s_ = 0.0;
};

// Releases the lock for the scope of a callback, re-acquires it on exit (exceptions included);
// does nothing without a lock (a solve alone in a worker process).
class Unlocked {
 public:
  explicit Unlocked(IpoptLock* lock) : lock_(lock) {
    if (lock_ != nullptr) lock_->Release();
  }
  ~Unlocked() {
    if (lock_ != nullptr) lock_->Acquire();
  }
  Unlocked(const Unlocked&) = delete;
  Unlocked& operator=(const Unlocked&) = delete;

 private:
  IpoptLock* lock_;
};

const char* StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "Unknown_Ipopt_Status";
}

using Duals = IpoptDuals;

// Ipopt's view of the DirectTranscription: caches the segment values and
// Jacobians per point (Ipopt's new_x), turns exceptions of the belief dynamics
// (e.g. a trial point with an indefinite covariance) into evaluation errors,
// which make Ipopt shorten its step.
class IpoptAdapter final : public Ipopt::TNLP {
 public:
  IpoptAdapter(const DirectTranscription& problem, DirectTranscription::Workspace* ws,
               Eigen::VectorXd x_init, IpoptLock* lock)
      : problem_(problem), ws_(*ws), x_init_(std::move(x_init)), x_(x_init_), lock_(lock) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = problem_.jacobian_nonzeros();
    nnz_h_lag = gauss_newton()   ? problem_.hessian_nonzeros()
                : second_order() ? problem_.lagrangian_hessian_nonzeros()
                                 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    Eigen::VectorXd lo, hi;
    problem_.CalcBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
    Eigen::Map<Eigen::VectorXd>(g_l, m).setZero();
    Eigen::Map<Eigen::VectorXd>(g_u, m).setZero();
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (!init_x || ((init_z || init_lambda) && duals_ == nullptr)) return false;
    Eigen::Map<Eigen::VectorXd>(x, n) = x_init_;
    if (init_z) {
      Eigen::Map<Eigen::VectorXd>(z_L, n) = duals_->lower;
      Eigen::Map<Eigen::VectorXd>(z_U, n) = duals_->upper;
    }
    if (init_lambda) Eigen::Map<Eigen::VectorXd>(lambda, m) = duals_->constraints;
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    const Unlocked unlocked(lock_);
    obj_value = problem_.CalcObjective(x, &ws_);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    const Unlocked unlocked(lock_);
    problem_.CalcObjectiveGradient(x, &ws_, grad_f);
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
              Ipopt::Number* g) override {
    const Unlocked unlocked(lock_);
    if (new_x) values_valid_ = derivatives_valid_ = false;
    if (!values_valid_ && !Evaluate(x, /*derivatives=*/false)) return false;
    problem_.FillConstraints(x, ws_, g);
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      problem_.JacobianStructure(iRow, jCol);
      return true;
    }
    const Unlocked unlocked(lock_);
    if (new_x) values_valid_ = derivatives_valid_ = false;
    if (!derivatives_valid_ && !Evaluate(x, /*derivatives=*/true)) return false;
    problem_.FillJacobian(ws_, values);
    return true;
  }

  // Gauss-Newton: the objective's exact Hessian; the multipliers (constraint
  // curvature) are left out. Second order: the Hessian of the Lagrangian. Not
  // called with the limited-memory option.
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (gauss_newton()) {
      if (values == nullptr) {
        problem_.HessianStructure(iRow, jCol);
      } else {
        problem_.FillObjectiveHessian(obj_factor, values);
      }
      return true;
    }
    if (!second_order()) return false;
    if (values == nullptr) {
      problem_.LagrangianHessianStructure(iRow, jCol);
      return true;
    }
    const Unlocked unlocked(lock_);
    try {
      problem_.FillLagrangianHessian(x, obj_factor, lambda, &ws_, values);
    } catch (const std::exception& e) {
      if (first_error_.empty()) first_error_ = e.what();
      return false;
    }
    const int nnz = problem_.lagrangian_hessian_nonzeros();
    return Eigen::Map<const Eigen::VectorXd>(values, nnz).allFinite();
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    solution_duals_.lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    solution_duals_.upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    solution_duals_.constraints = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    cost_ = obj_value;
  }

  bool gauss_newton() const {
    return problem_.options().solver.hessian == DirectPlannerHessian::kGaussNewton;
  }
  bool second_order() const {
    return problem_.options().solver.hessian == DirectPlannerHessian::kSecondOrder;
  }
  const Eigen::VectorXd& solution() const { return x_; }
  const Duals& solution_duals() const { return solution_duals_; }
  void set_duals(const Duals* duals) { duals_ = duals; }
  double cost() const { return cost_; }
  const std::string& first_error() const { return first_error_; }

 private:
  bool Evaluate(const double* x, bool derivatives) {
    bool ok = true;
    try {
      problem_.CalcSegments(x, derivatives, &ws_);
      for (int i = 0; i < problem_.num_segments() && ok; ++i) {
        ok = ws_.phi[i].allFinite() &&
             (!derivatives || (ws_.phi_b[i].allFinite() && ws_.phi_u[i].allFinite()));
      }
      if (!ok && first_error_.empty()) first_error_ = "belief dynamics returned a non-finite value";
    } catch (const std::exception& e) {
      if (first_error_.empty()) first_error_ = e.what();
      ok = false;
    }
    values_valid_ = ok;
    derivatives_valid_ = ok && derivatives;
    return ok;
  }

  const DirectTranscription& problem_;
  DirectTranscription::Workspace& ws_;
  Eigen::VectorXd x_init_, x_;
  bool values_valid_ = false;
  bool derivatives_valid_ = false;
  double cost_ = 0.0;
  std::string first_error_;
  IpoptLock* lock_;
  const Duals* duals_ = nullptr;
  Duals solution_duals_;
};

void SetIpoptOptions(const DirectSolverOptions& o, bool warm, bool duals,
                     Ipopt::OptionsList* opts) {
  opts->SetIntegerValue("print_level", o.print_level);
  opts->SetStringValue("sb", "yes");
  if (o.hessian == DirectPlannerHessian::kLimitedMemory) {
    opts->SetStringValue("hessian_approximation", "limited-memory");
  }
  opts->SetNumericValue("tol", o.tolerance);
  opts->SetNumericValue("constr_viol_tol", o.constraint_tolerance);
  opts->SetIntegerValue("max_iter", o.max_iterations);
  opts->SetNumericValue("acceptable_tol", o.acceptable_tolerance);
  opts->SetIntegerValue("acceptable_iter", o.acceptable_iterations);
  if (warm) opts->SetNumericValue("mu_init", o.warm_start_mu_init);
  if (duals) {
    opts->SetStringValue("warm_start_init_point", "yes");
    opts->SetNumericValue("warm_start_bound_push", 1e-6);
    opts->SetNumericValue("warm_start_mult_bound_push", 1e-6);
  }
  opts->SetIntegerValue("mumps_mem_percent", o.mumps_mem_percent);
  if (o.derivative_test) {
    opts->SetStringValue("derivative_test", "first-order");
    opts->SetNumericValue("derivative_test_tol", 1e-5);
  }
}

// One Ipopt solve of the request in this process, from a workspace of its own. `lock`: the
// process-wide Ipopt lock, held on entry and released inside the callbacks; null when the solve
// is alone in its process.
IpoptOutcome RunIpopt(const DirectTranscription& problem, const IpoptRequest& request,
                      IpoptLock* lock) {
  IpoptOutcome out;
  DirectTranscription::Workspace ws = problem.MakeWorkspace(request.b0, request.goal);
  const bool duals = request.duals.constraints.size() > 0;
  Ipopt::SmartPtr<IpoptAdapter> nlp = new IpoptAdapter(problem, &ws, request.x0, lock);
  nlp->set_duals(duals ? &request.duals : nullptr);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  SetIpoptOptions(problem.options().solver, request.warm, duals, Ipopt::GetRawPtr(app->Options()));
  std::istringstream extra_options(problem.options().solver.ipopt_options);
  Ipopt::ApplicationReturnStatus status = app->Initialize(extra_options);
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> s = app->Statistics();
  BeliefPlanStats& stats = out.stats;
  if (Ipopt::IsValid(s)) {
    stats.iterations = s->IterationCount();
    s->NumberOfEvaluations(stats.objective_evaluations, stats.constraint_evaluations,
                           stats.gradient_evaluations, stats.jacobian_evaluations,
                           stats.hessian_evaluations);
  }
  out.status = status;
  stats.status = StatusName(status);
  stats.dynamics_time_s = ws.dynamics_time_s;
  stats.derivatives_time_s = ws.derivatives_time_s;
  stats.hessian_time_s = ws.hessian_time_s;
  if (lock != nullptr) stats.lock_wait_s = lock->wait_s();
  out.x = nlp->solution();
  out.duals = nlp->solution_duals();
  out.cost = nlp->cost();
  out.first_error = nlp->first_error();
  return out;
}

// Counts a solve that runs Ipopt in this process for its lifetime; alone() says whether no other
// was running when it started (DirectPlannerProcess::kAuto uses a worker when one was).
class SolveHere {
 public:
  SolveHere() : before_(Count().fetch_add(1)) {}
  ~SolveHere() { Count().fetch_sub(1); }
  SolveHere(const SolveHere&) = delete;
  SolveHere& operator=(const SolveHere&) = delete;
  bool alone() const { return before_ == 0; }

 private:
  static std::atomic<int>& Count() {
    static std::atomic<int> count{0};
    return count;
  }
  const int before_;
};

}  // namespace

// A worker is forked under the Ipopt lock, so that it starts with no solve inside MUMPS; the lock
// is released at once in this process, and the worker solves alone.
IpoptOutcome SolveWithIpopt(const DirectTranscription& problem, ChildProcessPool* workers,
                            IpoptRequest request) {
  const DirectPlannerProcess where = problem.options().solver.solver_process;
  if (where != DirectPlannerProcess::kChildProcess) {
    const SolveHere here;
    if (where == DirectPlannerProcess::kThisProcess || here.alone() ||
        !ChildProcessPool::ForkIsSafeBesideOtherThreads()) {
      IpoptLock lock;
      return RunIpopt(problem, request, &lock);
    }
  }
  std::optional<IpoptLock> lock;
  IpoptOutcome outcome = DecodeIpoptOutcome(workers->Call(
      EncodeIpoptRequest(request), [&] { lock.emplace(); }, [&] { lock->Release(); }));
  outcome.stats.lock_wait_s = lock ? lock->wait_s() : 0.0;
  outcome.stats.child_process_solves = 1;
  return outcome;
}

ChildProcessPool::Serve ServeIpoptSolves(std::shared_ptr<const DirectTranscription> problem) {
  return [problem](const std::string& bytes) {
    const double cpu_before = ThreadCpuSeconds();
    IpoptOutcome outcome = RunIpopt(*problem, DecodeIpoptRequest(bytes), /*lock=*/nullptr);
    outcome.stats.child_cpu_time_s = ThreadCpuSeconds() - cpu_before;
    std::string answer = EncodeIpoptOutcome(outcome);
    if (problem->options().solver.print_level > 0) std::fflush(stdout);  // Ipopt's log, once
    return answer;
  };
}

}  // namespace hpomdp
