#pragma once

#include <Eigen/Dense>
#include <vector>

namespace hpomdp {

/// Time-varying gains of a finite-horizon discrete LQR: K_t, t = 0..T-1, and
/// the cost-to-go matrices P_t, t = 0..T (P_T = Q_final). Also holds the
/// recursion's scratch, so recomputing gains of the same sizes allocates nothing.
struct BlqrGains {
  std::vector<Eigen::MatrixXd> K;
  std::vector<Eigen::MatrixXd> P;
  int horizon() const { return static_cast<int>(K.size()); }

 private:
  friend class Blqr;
  Eigen::MatrixXd PB_, PA_, S_, BtPA_, AmBK_, AtP_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

/// The math of the belief-space LQR (B-LQR, paper 4.4): a time-varying
/// finite-horizon discrete LQR around a nominal belief trajectory, with per-step
/// linearizations (A_t, B_t) of the most likely mode's dynamics. For
/// x_{t+1} = A_t x_t + B_t u_t and cost sum x' Q x + u' R u + x_T' Q_final x_T,
/// the Riccati recursion is
///   K_t = (R + B_t' P_{t+1} B_t)^-1 B_t' P_{t+1} A_t,
///   P_t = Q + A_t' P_{t+1} (A_t - B_t K_t),   P_T = Q_final,
/// and the feedback law is u = u_nom_t - K_t (mu - mu_nom_t), clamped to limits.
class Blqr {
 public:
  /// Q (n x n, symmetric PSD), R (m x m, symmetric PD), Q_final (n x n); control
  /// limits of size m each, or empty for unbounded. Throws std::invalid_argument.
  Blqr(Eigen::MatrixXd Q, Eigen::MatrixXd R, Eigen::MatrixXd Q_final, Eigen::VectorXd u_lower = {},
       Eigen::VectorXd u_upper = {});

  int state_size() const { return static_cast<int>(Q_.rows()); }
  int control_size() const { return static_cast<int>(R_.rows()); }

  /// Runs the Riccati recursion backward over T = A.size() steps. Writes
  /// gains->K and gains->P (reusing their storage when already sized).
  /// Throws std::invalid_argument when the sequences' lengths or sizes
  /// disagree, std::runtime_error when R + B' P B is not positive definite.
  void ComputeGains(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                    BlqrGains* gains) const;

  /// u = u_nom - K_t (mu - mu_nom), each entry clamped to [u_lower, u_upper].
  void CalcControl(const BlqrGains& gains, int t, const Eigen::Ref<const Eigen::VectorXd>& mu,
                   const Eigen::Ref<const Eigen::VectorXd>& mu_nom,
                   const Eigen::Ref<const Eigen::VectorXd>& u_nom, Eigen::VectorXd* u) const;

 private:
  // Largest state size CalcControl handles without the heap.
  static constexpr int kMaxStates = 32;
  void CheckGainInputs(const std::vector<Eigen::MatrixXd>& A, const std::vector<Eigen::MatrixXd>& B,
                       const BlqrGains* gains) const;
  Eigen::MatrixXd Q_, R_, Q_final_;
  Eigen::VectorXd u_lower_, u_upper_;
};

}  // namespace hpomdp
