#include "hpomdp/planners/direct_transcription.h"

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

namespace hpomdp {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string Dims(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void RequireSize(const Eigen::MatrixXd& M, int rows, int cols, const std::string& name) {
  if (M.rows() != rows || M.cols() != cols) {
    throw std::invalid_argument("DirectPlanner: option " + name + " is " + Dims(M) + ", expected " +
                                std::to_string(rows) + "x" + std::to_string(cols));
  }
}

void RequireSymmetric(const Eigen::MatrixXd& M, const std::string& name) {
  if ((M - M.transpose()).norm() > 1e-12 * (1.0 + M.norm())) {
    throw std::invalid_argument("DirectPlanner: option " + name + " is not symmetric");
  }
}

void RequireBounds(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int size,
                   const std::string& name) {
  for (const Eigen::VectorXd* v : {&lo, &hi}) {
    if (v->size() != 0 && v->size() != size) {
      throw std::invalid_argument("DirectPlanner: option " + name +
                                  (v == &lo ? "_lower" : "_upper") + " has size " +
                                  std::to_string(v->size()) + ", expected " + std::to_string(size) +
                                  " (or empty for unbounded)");
    }
  }
  if (lo.size() && hi.size()) {
    for (int j = 0; j < size; ++j) {
      if (lo(j) > hi(j)) {
        throw std::invalid_argument("DirectPlanner: option " + name + "_lower(" +
                                    std::to_string(j) + ") = " + std::to_string(lo(j)) +
                                    " exceeds " + name + "_upper(" + std::to_string(j) +
                                    ") = " + std::to_string(hi(j)));
      }
    }
  }
}

}  // namespace

DirectTranscription::DirectTranscription(std::shared_ptr<const BeliefDynamics> dynamics,
                                         DirectPlannerOptions options)
    : dynamics_(std::move(dynamics)), options_(std::move(options)) {
  if (!dynamics_) throw std::invalid_argument("DirectPlanner: null belief dynamics");
  n_ = dynamics_->state_size();
  m_ = dynamics_->control_size();
  nb_ = dynamics_->belief_size();
  const DirectProblemOptions& o = options_.problem;
  if (o.horizon < 1 || o.num_segments < 1 || o.horizon % o.num_segments != 0) {
    throw std::invalid_argument("DirectPlanner: option horizon (" + std::to_string(o.horizon) +
                                ") must be a positive multiple of num_segments (" +
                                std::to_string(o.num_segments) + ")");
  }
  M_ = o.num_segments;
  steps_per_segment_ = o.horizon / o.num_segments;
  RequireSize(o.Q, n_, n_, "Q");
  RequireSize(o.R, m_, m_, "R");
  RequireSymmetric(o.Q, "Q");
  RequireSymmetric(o.R, "R");
  if (Eigen::LLT<Eigen::MatrixXd>(o.R).info() != Eigen::Success) {
    throw std::invalid_argument("DirectPlanner: option R is not positive definite");
  }
  if (o.Q_T.rows() == 1 && o.Q_T.cols() == 1) {
    Q_T_ = o.Q_T(0, 0) * Eigen::MatrixXd::Identity(n_, n_);
  } else {
    RequireSize(o.Q_T, n_, n_, "Q_T (or 1x1)");
    Q_T_ = o.Q_T;
  }
  RequireSymmetric(Q_T_, "Q_T");
  Eigen::MatrixXd Lambda;
  if (o.Lambda.rows() == 1 && o.Lambda.cols() == 1) {
    Lambda = o.Lambda(0, 0) * Eigen::MatrixXd::Identity(n_ * n_, n_ * n_);
  } else {
    RequireSize(o.Lambda, n_ * n_, n_ * n_, "Lambda (or 1x1)");
    Lambda = o.Lambda;
  }
  RequireSymmetric(Lambda, "Lambda");
  // s = vec(Sigma) = E s_tri, so s' Lambda s = s_tri' (E' Lambda E) s_tri.
  const int nt = CovarianceEntryCount(n_);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n_ * n_, nt);
  for (int j = 0; j < n_; ++j) {
    for (int i = j; i < n_; ++i) {
      E(j * n_ + i, CovarianceEntryIndex(n_, i, j)) = 1.0;
      E(i * n_ + j, CovarianceEntryIndex(n_, i, j)) = 1.0;
    }
  }
  Lambda_tri_ = E.transpose() * Lambda * E;
  RequireBounds(o.u_lower, o.u_upper, m_, "u");
  RequireBounds(o.x_lower, o.x_upper, n_, "x");
  const DirectSolverOptions& s = options_.solver;
  if (s.max_iterations < 0 || s.acceptable_iterations < 0 || !(s.tolerance > 0) ||
      !(s.constraint_tolerance > 0) || !(s.acceptable_tolerance > 0)) {
    throw std::invalid_argument(
        "DirectPlanner: options max_iterations and acceptable_iterations must be >= 0 and "
        "tolerance, constraint_tolerance, acceptable_tolerance > 0");
  }
  if (s.mumps_mem_percent < 0) {
    throw std::invalid_argument("DirectPlanner: option mumps_mem_percent must be >= 0, got " +
                                std::to_string(s.mumps_mem_percent));
  }
  if (!(s.warm_start_mu_init > 0)) {
    throw std::invalid_argument("DirectPlanner: option warm_start_mu_init must be > 0, got " +
                                std::to_string(s.warm_start_mu_init));
  }
}

DirectTranscriptionWorkspace::DirectTranscriptionWorkspace(const DirectTranscription& problem,
                                                           const Eigen::VectorXd& b0,
                                                           const Eigen::VectorXd& goal)
    : b0_(b0), goal_(goal), step_(problem.dynamics().MakeWorkspace()) {
  const int nb = problem.dynamics().belief_size(), m = problem.dynamics().control_size();
  const int n = problem.dynamics().state_size(), M = problem.num_segments();
  segment = Eigen::VectorXd::Zero(nb);
  segment_b = Eigen::MatrixXd::Zero(nb, nb);
  segment_u = Eigen::MatrixXd::Zero(nb, m);
  phi.assign(M, Eigen::VectorXd::Zero(nb));
  phi_b.assign(M, Eigen::MatrixXd::Zero(nb, nb));
  phi_u.assign(M, Eigen::MatrixXd::Zero(nb, m));
  error_ = Eigen::VectorXd::Zero(n);
  tmp_b_ = Eigen::MatrixXd::Zero(nb, nb);
  tmp_u_ = Eigen::MatrixXd::Zero(nb, m);
  const int d = problem.steps_per_segment(), nz = nb + m;
  segment_hessian = Eigen::MatrixXd::Zero(nz, nz);
  step_b_.assign(M * d, Eigen::VectorXd::Zero(nb));
  step_J_.assign(M * d, Eigen::MatrixXd::Zero(nz, nz));
  step_Fb_.assign(M * d, Eigen::MatrixXd::Zero(nb, nb));
  if (problem.dynamics().has_exact_hessian()) {
    step_H_.assign(M * d, std::vector<Eigen::MatrixXd>(nb, Eigen::MatrixXd::Zero(nz, nz)));
  }
  adjoint_ = Eigen::VectorXd::Zero(nb);
  adjoint_tmp_ = Eigen::VectorXd::Zero(nb);
  HJ_ = Eigen::MatrixXd::Zero(nz, nz);
  block_ = Eigen::MatrixXd::Zero(nz, nz);
  weighted_ = Eigen::MatrixXd::Zero(nz, nz);
  second_order_x_ = Eigen::VectorXd::Zero(problem.num_variables());
}

DirectTranscription::Workspace DirectTranscription::MakeWorkspace(
    const Eigen::VectorXd& b0, const Eigen::VectorXd& goal) const {
  if (b0.size() != nb_ || goal.size() != n_) {
    throw std::invalid_argument("DirectPlanner: initial belief has size " +
                                std::to_string(b0.size()) + " (expected " + std::to_string(nb_) +
                                ") and goal has size " + std::to_string(goal.size()) +
                                " (expected " + std::to_string(n_) + ")");
  }
  if (!b0.allFinite() || !goal.allFinite()) {
    throw std::invalid_argument("DirectPlanner: initial belief or goal is not finite");
  }
  return Workspace(*this, b0, goal);
}

void DirectTranscription::CalcBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  constexpr double kInf = 2e19;
  lower->setConstant(num_variables(), -kInf);
  upper->setConstant(num_variables(), kInf);
  const DirectProblemOptions& o = options_.problem;
  for (int i = 0; i < M_; ++i) {
    if (o.u_lower.size()) lower->segment(control_index(i), m_) = o.u_lower;
    if (o.u_upper.size()) upper->segment(control_index(i), m_) = o.u_upper;
    if (o.x_lower.size()) lower->segment(knot_index(i + 1), n_) = o.x_lower;
    if (o.x_upper.size()) upper->segment(knot_index(i + 1), n_) = o.x_upper;
    // Variances are nonnegative; as bounds, Ipopt keeps every trial point
    // strictly inside, so the dynamics never see a negative variance.
    for (int j = 0; j < n_; ++j) {
      (*lower)(knot_index(i + 1) + n_ + CovarianceEntryIndex(n_, j, j)) = 0.0;
    }
  }
}

double DirectTranscription::CalcObjective(const double* x, Workspace* ws) const {
  const int nt = nb_ - n_;
  double f = 0.0;
  for (int i = 0; i < M_; ++i) {
    Eigen::Map<const Eigen::VectorXd> u(x + control_index(i), m_);
    f += u.dot(options_.problem.R * u);
    ws->error_ = Eigen::Map<const Eigen::VectorXd>(x + knot_index(i + 1), n_) - ws->goal_;
    f += ws->error_.dot(options_.problem.Q * ws->error_);
  }
  f += ws->error_.dot(Q_T_ * ws->error_);  // ws->error_ is the final knot's error
  Eigen::Map<const Eigen::VectorXd> s(x + knot_index(M_) + n_, nt);
  f += s.dot(Lambda_tri_ * s);
  return f;
}

void DirectTranscription::CalcObjectiveGradient(const double* x, Workspace* ws,
                                                double* grad) const {
  const int nt = nb_ - n_;
  Eigen::Map<Eigen::VectorXd> g(grad, num_variables());
  g.setZero();
  for (int i = 0; i < M_; ++i) {
    Eigen::Map<const Eigen::VectorXd> u(x + control_index(i), m_);
    g.segment(control_index(i), m_).noalias() = 2.0 * options_.problem.R * u;
    ws->error_ = Eigen::Map<const Eigen::VectorXd>(x + knot_index(i + 1), n_) - ws->goal_;
    g.segment(knot_index(i + 1), n_).noalias() = 2.0 * options_.problem.Q * ws->error_;
  }
  g.segment(knot_index(M_), n_).noalias() += 2.0 * Q_T_ * ws->error_;
  Eigen::Map<const Eigen::VectorXd> s(x + knot_index(M_) + n_, nt);
  g.segment(knot_index(M_) + n_, nt).noalias() = 2.0 * Lambda_tri_ * s;
}

void DirectTranscription::CalcSegment(const Eigen::Ref<const Eigen::VectorXd>& b,
                                      const Eigen::Ref<const Eigen::VectorXd>& u, bool derivatives,
                                      Workspace* ws) const {
  ws->segment = b;
  if (!derivatives) {
    for (int k = 0; k < steps_per_segment_; ++k) {
      dynamics_->Calc(ws->segment, u, &ws->step_);
      ws->segment = ws->step_.next;
    }
    return;
  }
  // Phi_b = Fb_{d-1} ... Fb_0, Phi_u = sum_k Fb_{d-1} ... Fb_{k+1} Fu_k.
  ws->segment_b.setIdentity();
  ws->segment_u.setZero();
  for (int k = 0; k < steps_per_segment_; ++k) {
    dynamics_->CalcDiff(ws->segment, u, &ws->step_);
    ws->tmp_b_.noalias() = ws->step_.Fb * ws->segment_b;
    ws->segment_b = ws->tmp_b_;
    ws->tmp_u_.noalias() = ws->step_.Fb * ws->segment_u;
    ws->segment_u = ws->tmp_u_ + ws->step_.Fu;
    ws->segment = ws->step_.next;
  }
}

bool DirectTranscription::shares_second_order_pass() const {
  return options_.solver.hessian == DirectPlannerHessian::kSecondOrder &&
         dynamics_->has_exact_hessian();
}

bool DirectTranscription::SecondOrderDataAt(const double* x, const Workspace& ws) const {
  return ws.second_order_valid_ &&
         ws.second_order_x_ == Eigen::Map<const Eigen::VectorXd>(x, num_variables());
}

void DirectTranscription::CalcSegments(const double* x, bool derivatives, Workspace* ws) const {
  const Clock::time_point start = Clock::now();
  const bool second_order = derivatives && shares_second_order_pass();
  if (second_order) ws->second_order_valid_ = false;
  try {
    for (int i = 0; i < M_; ++i) {
      Eigen::Map<const Eigen::VectorXd> u(x + control_index(i), m_);
      Eigen::Map<const Eigen::VectorXd> b(i == 0 ? ws->b0_.data() : x + knot_index(i), nb_);
      if (second_order) {
        ForwardSecondOrder(b, u, i * steps_per_segment_, ws);
      } else {
        CalcSegment(b, u, derivatives, ws);
      }
      ws->phi[i] = ws->segment;
      if (derivatives) {
        ws->phi_b[i] = ws->segment_b;
        ws->phi_u[i] = ws->segment_u;
      }
    }
  } catch (...) {
    (derivatives ? ws->derivatives_time_s : ws->dynamics_time_s) += Seconds(Clock::now() - start);
    throw;
  }
  if (second_order) {
    ws->second_order_x_ = Eigen::Map<const Eigen::VectorXd>(x, num_variables());
    ws->second_order_valid_ = true;
  }
  (derivatives ? ws->derivatives_time_s : ws->dynamics_time_s) += Seconds(Clock::now() - start);
}

void DirectTranscription::FillConstraints(const double* x, const Workspace& ws, double* g) const {
  for (int i = 0; i < M_; ++i) {
    Eigen::Map<Eigen::VectorXd>(g + i * nb_, nb_) =
        Eigen::Map<const Eigen::VectorXd>(x + knot_index(i + 1), nb_) - ws.phi[i];
  }
}

void DirectTranscription::JacobianStructure(int* rows, int* cols) const {
  // Row block i: -Phi_u (dense nb x m) in u_i's columns, -Phi_b (dense nb x nb)
  // in b_i's columns (i >= 1), identity in b_{i+1}'s columns.
  int k = 0;
  for (int i = 0; i < M_; ++i) {
    for (int a = 0; a < nb_; ++a) {
      const int row = i * nb_ + a;
      for (int c = 0; c < m_; ++c, ++k) {
        rows[k] = row;
        cols[k] = control_index(i) + c;
      }
      if (i >= 1) {
        for (int c = 0; c < nb_; ++c, ++k) {
          rows[k] = row;
          cols[k] = knot_index(i) + c;
        }
      }
      rows[k] = row;
      cols[k] = knot_index(i + 1) + a;
      ++k;
    }
  }
}

void DirectTranscription::FillJacobian(const Workspace& ws, double* values) const {
  int k = 0;
  for (int i = 0; i < M_; ++i) {
    for (int a = 0; a < nb_; ++a) {
      for (int c = 0; c < m_; ++c) values[k++] = -ws.phi_u[i](a, c);
      if (i >= 1) {
        for (int c = 0; c < nb_; ++c) values[k++] = -ws.phi_b[i](a, c);
      }
      values[k++] = 1.0;
    }
  }
}

int DirectTranscription::hessian_nonzeros() const {
  const int nt = nb_ - n_;
  return M_ * (m_ * (m_ + 1) / 2 + n_ * (n_ + 1) / 2) + nt * (nt + 1) / 2;
}

namespace {

// Visits the lower triangle of the objective's block-diagonal Hessian.
template <class F>
void ForEachHessianEntry(int n, int m, int nb, int M, const std::function<int(int)>& control_index,
                         const std::function<int(int)>& knot_index, F&& f) {
  const int nt = nb - n;
  for (int i = 0; i < M; ++i) {
    const int cu = control_index(i), cb = knot_index(i + 1);
    for (int c = 0; c < m; ++c)
      for (int r = c; r < m; ++r) f(cu + r, cu + c, 0, r, c, i);
    for (int c = 0; c < n; ++c)
      for (int r = c; r < n; ++r) f(cb + r, cb + c, 1, r, c, i);
  }
  const int cs = knot_index(M) + n;
  for (int c = 0; c < nt; ++c)
    for (int r = c; r < nt; ++r) f(cs + r, cs + c, 2, r, c, M - 1);
}

}  // namespace

void DirectTranscription::HessianStructure(int* rows, int* cols) const {
  int k = 0;
  ForEachHessianEntry(
      n_, m_, nb_, M_, [this](int i) { return control_index(i); },
      [this](int i) { return knot_index(i); },
      [&](int row, int col, int, int, int, int) {
        rows[k] = row;
        cols[k] = col;
        ++k;
      });
}

void DirectTranscription::FillObjectiveHessian(double obj_factor, double* values) const {
  int k = 0;
  ForEachHessianEntry(
      n_, m_, nb_, M_, [this](int i) { return control_index(i); },
      [this](int i) { return knot_index(i); },
      [&](int, int, int block, int r, int c, int i) {
        double h = 0.0;
        if (block == 0) h = 2.0 * options_.problem.R(r, c);
        if (block == 1) h = 2.0 * options_.problem.Q(r, c) + (i == M_ - 1 ? 2.0 * Q_T_(r, c) : 0.0);
        if (block == 2) h = 2.0 * Lambda_tri_(r, c);
        values[k++] = obj_factor * h;
      });
}

void DirectTranscription::ForwardSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& b,
                                             const Eigen::Ref<const Eigen::VectorXd>& u, int slot,
                                             Workspace* ws) const {
  ws->segment = b;
  ws->block_.setIdentity();
  for (int k = 0; k < steps_per_segment_; ++k) {
    ws->step_J_[slot + k] = ws->block_;
    dynamics_->CalcSecondOrder(ws->segment, u, &ws->step_);
    ws->step_Fb_[slot + k] = ws->step_.Fb;
    for (int r = 0; r < nb_; ++r) ws->step_H_[slot + k][r] = ws->step_.output_hessians[r];
    ws->HJ_.topRows(nb_).noalias() = ws->step_.Fb * ws->block_.topRows(nb_);
    ws->HJ_.topRightCorner(nb_, m_) += ws->step_.Fu;
    ws->block_.topRows(nb_) = ws->HJ_.topRows(nb_);
    ws->segment = ws->step_.next;
  }
  ws->segment_b = ws->block_.topLeftCorner(nb_, nb_);
  ws->segment_u = ws->block_.topRightCorner(nb_, m_);
}

void DirectTranscription::BackwardSecondOrder(const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                              int slot, Workspace* ws) const {
  ws->segment_hessian.setZero();
  ws->adjoint_ = lambda;
  for (int k = steps_per_segment_ - 1; k >= 0; --k) {
    ws->weighted_.setZero();  // d^2 (a_{k+1}' f) = sum_r a_{k+1}(r) d^2 f_r
    for (int r = 0; r < nb_; ++r) {
      if (ws->adjoint_(r) != 0.0) ws->weighted_ += ws->adjoint_(r) * ws->step_H_[slot + k][r];
    }
    ws->HJ_.noalias() = ws->weighted_ * ws->step_J_[slot + k];
    ws->segment_hessian.noalias() += ws->step_J_[slot + k].transpose() * ws->HJ_;
    ws->adjoint_tmp_.noalias() = ws->step_Fb_[slot + k].transpose() * ws->adjoint_;
    ws->adjoint_ = ws->adjoint_tmp_;
  }
}

void DirectTranscription::CalcSegmentHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                             const Eigen::Ref<const Eigen::VectorXd>& u,
                                             const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                             Workspace* ws) const {
  if (dynamics_->has_exact_hessian()) {
    ws->second_order_valid_ = false;  // slot 0 .. d - 1 now hold this segment
    ForwardSecondOrder(b, u, 0, ws);
    BackwardSecondOrder(lambda, 0, ws);
    return;
  }
  // Forward: b_k, J_k = [[d b_k / d b, d b_k / d u], [0, I]] and Fb_k of every step.
  ws->segment = b;
  ws->block_.setIdentity();
  for (int k = 0; k < steps_per_segment_; ++k) {
    ws->step_b_[k] = ws->segment;
    ws->step_J_[k] = ws->block_;
    dynamics_->CalcDiff(ws->segment, u, &ws->step_);
    ws->step_Fb_[k] = ws->step_.Fb;
    ws->HJ_.topRows(nb_).noalias() = ws->step_.Fb * ws->block_.topRows(nb_);
    ws->HJ_.topRightCorner(nb_, m_) += ws->step_.Fu;
    ws->block_.topRows(nb_) = ws->HJ_.topRows(nb_);
    ws->segment = ws->step_.next;
  }
  // Backward: second-order adjoint.
  ws->segment_hessian.setZero();
  ws->adjoint_ = lambda;
  for (int k = steps_per_segment_ - 1; k >= 0; --k) {
    dynamics_->CalcWeightedHessian(ws->step_b_[k], u, ws->adjoint_, &ws->step_);
    ws->HJ_.noalias() = ws->step_.hessian * ws->step_J_[k];
    ws->segment_hessian.noalias() += ws->step_J_[k].transpose() * ws->HJ_;
    ws->adjoint_tmp_.noalias() = ws->step_Fb_[k].transpose() * ws->adjoint_;
    ws->adjoint_ = ws->adjoint_tmp_;
  }
}

int DirectTranscription::lagrangian_hessian_nonzeros() const {
  const int nz = nb_ + m_;
  return m_ * (m_ + 1) / 2 + (M_ - 1) * nz * (nz + 1) / 2 + nb_ * (nb_ + 1) / 2;
}

namespace {

// Lower triangle of a dense square block, column by column.
template <class F>
void ForEachLowerEntry(int size, F&& f) {
  for (int c = 0; c < size; ++c)
    for (int r = c; r < size; ++r) f(r, c);
}

}  // namespace

void DirectTranscription::LagrangianHessianStructure(int* rows, int* cols) const {
  int k = 0;
  auto block = [&](int offset, int size) {
    ForEachLowerEntry(size, [&](int r, int c) {
      rows[k] = offset + r;
      cols[k] = offset + c;
      ++k;
    });
  };
  block(control_index(0), m_);
  for (int i = 1; i < M_; ++i) block(knot_index(i), nb_ + m_);
  block(knot_index(M_), nb_);
}

void DirectTranscription::FillLagrangianHessian(const double* x, double obj_factor,
                                                const double* lambda, Workspace* ws,
                                                double* values) const {
  const Clock::time_point start = Clock::now();
  int k = 0;
  auto emit = [&](const Eigen::Ref<const Eigen::MatrixXd>& B) {
    ForEachLowerEntry(static_cast<int>(B.rows()), [&](int r, int c) { values[k++] = B(r, c); });
  };
  try {
    // With exact dynamics every segment's forward pass goes to its own slots (reused when the
    // last CalcSegments with derivatives was at this x).
    const bool exact = dynamics_->has_exact_hessian();
    const bool reuse = exact && SecondOrderDataAt(x, *ws);
    if (exact && !reuse) ws->second_order_valid_ = false;
    for (int i = 0; i < M_; ++i) {  // block [b_i; u_i]: -d2(lambda_i' Phi) + objective
      Eigen::Map<const Eigen::VectorXd> u(x + control_index(i), m_);
      Eigen::Map<const Eigen::VectorXd> b(i == 0 ? ws->b0_.data() : x + knot_index(i), nb_);
      Eigen::Map<const Eigen::VectorXd> lambda_i(lambda + i * nb_, nb_);
      if (exact) {
        if (!reuse) ForwardSecondOrder(b, u, i * steps_per_segment_, ws);
        BackwardSecondOrder(lambda_i, i * steps_per_segment_, ws);
      } else {
        CalcSegmentHessian(b, u, lambda_i, ws);
      }
      ws->block_ = -ws->segment_hessian;
      ws->block_.bottomRightCorner(m_, m_) += (2.0 * obj_factor) * options_.problem.R;
      if (i == 0) {
        emit(ws->block_.bottomRightCorner(m_, m_));
      } else {
        ws->block_.topLeftCorner(n_, n_) += (2.0 * obj_factor) * options_.problem.Q;
        emit(ws->block_);
      }
    }
  } catch (...) {
    ws->hessian_time_s += Seconds(Clock::now() - start);
    throw;
  }
  if (dynamics_->has_exact_hessian() && !ws->second_order_valid_) {
    ws->second_order_x_ = Eigen::Map<const Eigen::VectorXd>(x, num_variables());
    ws->second_order_valid_ = true;
  }
  ws->block_.setZero();  // b_M: objective only
  ws->block_.topLeftCorner(n_, n_) = (2.0 * obj_factor) * (options_.problem.Q + Q_T_);
  ws->block_.block(n_, n_, nb_ - n_, nb_ - n_) = (2.0 * obj_factor) * Lambda_tri_;
  emit(ws->block_.topLeftCorner(nb_, nb_));
  ws->hessian_time_s += Seconds(Clock::now() - start);
}

}  // namespace hpomdp
