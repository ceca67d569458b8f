#include "hpomdp/planners/blqr.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hpomdp/framework/math/cholesky.h"

namespace hpomdp {

namespace {

std::string Dims(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

[[noreturn]] void Fail(const std::string& message) {
  throw std::invalid_argument("Blqr: " + message);
}

void Require(bool ok, const std::string& message) {
  if (!ok) Fail(message);
}

bool Symmetric(const Eigen::MatrixXd& M) {
  return (M - M.transpose()).norm() <= 1e-12 * (1.0 + M.norm());
}

}  // namespace

Blqr::Blqr(Eigen::MatrixXd Q, Eigen::MatrixXd R, Eigen::MatrixXd Q_final, Eigen::VectorXd u_lower,
           Eigen::VectorXd u_upper)
    : Q_(std::move(Q)),
      R_(std::move(R)),
      Q_final_(std::move(Q_final)),
      u_lower_(std::move(u_lower)),
      u_upper_(std::move(u_upper)) {
  const int n = static_cast<int>(Q_.rows()), m = static_cast<int>(R_.rows());
  Require(n >= 1 && Q_.cols() == n, "Q is " + Dims(Q_) + ", must be square and non-empty");
  Require(m >= 1 && R_.cols() == m, "R is " + Dims(R_) + ", must be square and non-empty");
  Require(Q_final_.rows() == n && Q_final_.cols() == n,
          "Q_final is " + Dims(Q_final_) + ", expected " + Dims(Q_));
  Require(Symmetric(Q_) && Symmetric(R_) && Symmetric(Q_final_),
          "Q, R and Q_final must be symmetric");
  Require(Eigen::LLT<Eigen::MatrixXd>(R_).info() == Eigen::Success, "R is not positive definite");
  Require(u_lower_.size() == 0 || u_lower_.size() == m,
          "u_lower has size " + std::to_string(u_lower_.size()) + ", expected " +
              std::to_string(m) + " or 0");
  Require(u_upper_.size() == 0 || u_upper_.size() == m,
          "u_upper has size " + std::to_string(u_upper_.size()) + ", expected " +
              std::to_string(m) + " or 0");
  if (u_lower_.size() && u_upper_.size()) {
    Require((u_lower_.array() <= u_upper_.array()).all(), "u_lower exceeds u_upper");
  }
}

// The size checks of the per-step calls build their messages only on failure.
void Blqr::CheckGainInputs(const std::vector<Eigen::MatrixXd>& A,
                           const std::vector<Eigen::MatrixXd>& B, const BlqrGains* gains) const {
  const int n = state_size(), m = control_size();
  const int T = static_cast<int>(A.size());
  if (gains == nullptr) Fail("null gains");
  if (static_cast<int>(B.size()) != T) {
    Fail("got " + std::to_string(T) + " A matrices but " + std::to_string(B.size()) +
         " B matrices");
  }
  for (int t = 0; t < T; ++t) {
    if (A[t].rows() != n || A[t].cols() != n) {
      Fail("A[" + std::to_string(t) + "] is " + Dims(A[t]) + ", expected " + Dims(Q_));
    }
    if (B[t].rows() != n || B[t].cols() != m) {
      Fail("B[" + std::to_string(t) + "] is " + Dims(B[t]) + ", expected " + std::to_string(n) +
           "x" + std::to_string(m));
    }
  }
}

void Blqr::ComputeGains(const std::vector<Eigen::MatrixXd>& A,
                        const std::vector<Eigen::MatrixXd>& B, BlqrGains* gains) const {
  CheckGainInputs(A, B, gains);
  const int n = state_size(), m = control_size();
  const int T = static_cast<int>(A.size());
  gains->K.resize(T);
  gains->P.resize(T + 1);
  gains->P[T] = Q_final_;
  BlqrGains& g = *gains;
  g.PB_.resize(n, m);
  g.PA_.resize(n, n);
  g.S_.resize(m, m);
  g.BtPA_.resize(m, n);
  g.AmBK_.resize(n, n);
  g.AtP_.resize(n, n);
  for (int t = T - 1; t >= 0; --t) {
    const Eigen::MatrixXd& P = gains->P[t + 1];
    g.PB_.noalias() = P * B[t];
    g.PA_.noalias() = P * A[t];
    g.S_ = R_;
    g.S_.noalias() += B[t].transpose() * g.PB_;
    g.llt_.compute(g.S_);
    if (g.llt_.info() != Eigen::Success) {
      throw std::runtime_error("Blqr: R + B' P B is not positive definite at step " +
                               std::to_string(t));
    }
    g.BtPA_.noalias() = B[t].transpose() * g.PA_;
    gains->K[t].resize(m, n);
    gains->K[t] = g.BtPA_;
    g.llt_.solveInPlace(gains->K[t]);
    g.AmBK_ = A[t];
    g.AmBK_.noalias() -= B[t] * gains->K[t];
    Eigen::MatrixXd& Pt = gains->P[t];
    Pt.resize(n, n);
    Pt = Q_;
    g.AtP_.noalias() = A[t].transpose() * P;
    Pt.noalias() += g.AtP_ * g.AmBK_;
    // Round-off makes Pt slightly asymmetric; the exact recursion is symmetric.
    SymmetrizeInPlace(&Pt);
  }
}

void Blqr::CalcControl(const BlqrGains& gains, int t, const Eigen::Ref<const Eigen::VectorXd>& mu,
                       const Eigen::Ref<const Eigen::VectorXd>& mu_nom,
                       const Eigen::Ref<const Eigen::VectorXd>& u_nom, Eigen::VectorXd* u) const {
  const int n = state_size(), m = control_size();
  if (t < 0 || t >= gains.horizon()) {
    Fail("step " + std::to_string(t) + " is outside the gains' horizon [0, " +
         std::to_string(gains.horizon()) + ")");
  }
  if (mu.size() != n || mu_nom.size() != n || u_nom.size() != m || u == nullptr) {
    Fail("CalcControl: mean, nominal mean (size " + std::to_string(n) +
         ") or nominal control (size " + std::to_string(m) + ") has the wrong size");
  }
  if (n > kMaxStates) Fail("CalcControl: at most 32 states");
  u->resize(m);
  *u = u_nom;
  // The deviation on the stack: a heap temporary per control otherwise.
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1> deviation = mu - mu_nom;
  u->noalias() -= gains.K[t] * deviation;
  for (int j = 0; j < m; ++j) {
    if (u_lower_.size()) (*u)(j) = std::max((*u)(j), u_lower_(j));
    if (u_upper_.size()) (*u)(j) = std::min((*u)(j), u_upper_(j));
  }
}

}  // namespace hpomdp
