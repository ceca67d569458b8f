#include "hpomdp/planners/linear_gaussian_belief_dynamics.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace hpomdp {

namespace {

std::string Dims(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void Require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("LinearGaussianBeliefDynamics: " + message);
}

}  // namespace

// The model's buffers in its workspaces, sized by the constructor.
struct LinearGaussianBeliefDynamics::Buffers {
  Buffers(int n, int k)
      : mean(n),
        Sigma(n, n),
        Sigma_prior(n, n),
        S(k, k),
        CSigma(k, n),
        Kt(k, n),
        IKC(n, n),
        G(n, n),
        Sigma_post(n, n),
        S_llt(Eigen::MatrixXd::Identity(k, k)),  // sizes the LLT
        SiC(k, n),
        H(n, n),
        Wsym(n, n),
        Y(n, n),
        PH(n, n),
        YPH(n, n),
        P(CovarianceEntryCount(n), Eigen::MatrixXd::Zero(n, n)) {}

  Eigen::VectorXd mean;
  Eigen::MatrixXd Sigma, Sigma_prior, S, CSigma, Kt, IKC, G, Sigma_post;
  // Second derivatives: S^-1 C, H = C' S^-1 C, the symmetric weight matrix, Y = (I-KC)' W (I-KC),
  // products, and per covariance entry P = A D A'.
  Eigen::LLT<Eigen::MatrixXd> S_llt;
  Eigen::MatrixXd SiC, H, Wsym, Y, PH, YPH;
  std::vector<Eigen::MatrixXd> P;
};

LinearGaussianBeliefDynamics::LinearGaussianBeliefDynamics(Eigen::MatrixXd A, Eigen::MatrixXd B,
                                                           Eigen::VectorXd c, Eigen::MatrixXd C,
                                                           Eigen::MatrixXd W, Eigen::MatrixXd V)
    : BeliefDynamics(static_cast<int>(A.rows()), static_cast<int>(B.cols()), 1),
      A_(std::move(A)),
      B_(std::move(B)),
      c_(std::move(c)),
      C_(std::move(C)),
      W_(std::move(W)),
      V_(std::move(V)) {
  const int n = state_size();
  Require(A_.cols() == n, "A is " + Dims(A_) + ", must be square");
  Require(B_.rows() == n, "B is " + Dims(B_) + ", must have " + std::to_string(n) + " rows");
  Require(c_.size() == n,
          "c has size " + std::to_string(c_.size()) + ", expected " + std::to_string(n));
  Require(C_.cols() == n && C_.rows() >= 1,
          "C is " + Dims(C_) + ", must have " + std::to_string(n) + " columns");
  const int k = static_cast<int>(C_.rows());
  Require(W_.rows() == k && W_.cols() == k,
          "W is " + Dims(W_) + ", expected " + std::to_string(k) + "x" + std::to_string(k));
  Require(V_.rows() == n && V_.cols() == n,
          "V is " + Dims(V_) + ", expected " + std::to_string(n) + "x" + std::to_string(n));
  Require((W_ - W_.transpose()).norm() <= 1e-12 * (1.0 + W_.norm()), "W is not symmetric");
  Require((V_ - V_.transpose()).norm() <= 1e-12 * (1.0 + V_.norm()), "V is not symmetric");
  Require(Eigen::LLT<Eigen::MatrixXd>(W_).info() == Eigen::Success, "W is not positive definite");
}

std::any LinearGaussianBeliefDynamics::DoMakeBuffers() const {
  return Buffers(state_size(), static_cast<int>(C_.rows()));
}

void LinearGaussianBeliefDynamics::Step(const Eigen::Ref<const Eigen::VectorXd>& b,
                                        const Eigen::Ref<const Eigen::VectorXd>& u,
                                        BeliefDynamicsWorkspace* ws, Buffers* buf) const {
  const int n = state_size();
  UnpackBelief<double>(b, n, &buf->mean, &buf->Sigma);
  ws->next.head(n).noalias() = A_ * buf->mean;
  ws->next.head(n).noalias() += B_ * u;
  ws->next.head(n) += c_;
  buf->Sigma_prior.noalias() = A_ * buf->Sigma * A_.transpose();
  buf->Sigma_prior += V_;
  buf->CSigma.noalias() = C_ * buf->Sigma_prior;
  buf->S.noalias() = buf->CSigma * C_.transpose();
  buf->S += W_;
  buf->S_llt.compute(buf->S);
  if (buf->S_llt.info() != Eigen::Success) {
    throw std::runtime_error(
        "LinearGaussianBeliefDynamics: innovation covariance C Sigma C' + W is not positive "
        "definite (the belief covariance is not positive semi-definite)");
  }
  buf->Kt = buf->CSigma;  // K' = S^-1 C Sigma-
  buf->S_llt.solveInPlace(buf->Kt);
  buf->IKC.setIdentity();
  buf->IKC.noalias() -= buf->Kt.transpose() * C_;
  buf->Sigma_post.noalias() = buf->IKC * buf->Sigma_prior;
  PackBelief<double>(ws->next.head(n), 0.5 * (buf->Sigma_post + buf->Sigma_post.transpose()),
                     ws->next);
  ws->mode_weights(0) = 1.0;
}

void LinearGaussianBeliefDynamics::DoCalc(const Eigen::Ref<const Eigen::VectorXd>& b,
                                          const Eigen::Ref<const Eigen::VectorXd>& u,
                                          BeliefDynamicsWorkspace* ws) const {
  Step(b, u, ws, &buffers<Buffers>(ws));
}

void LinearGaussianBeliefDynamics::DoCalcDiff(const Eigen::Ref<const Eigen::VectorXd>& b,
                                              const Eigen::Ref<const Eigen::VectorXd>& u,
                                              BeliefDynamicsWorkspace* ws) const {
  Buffers& buf = buffers<Buffers>(ws);
  Step(b, u, ws, &buf);
  const int n = state_size();
  buf.G.noalias() = buf.IKC * A_;
  ws->Fb.setZero();
  ws->Fu.setZero();
  ws->Fb.topLeftCorner(n, n) = A_;
  ws->Fu.topRows(n) = B_;
  // Column for covariance entry (i, j): dSigma = E_ij + E_ji (i != j) or E_ii,
  // so dSigma+ = g_i g_j' + g_j g_i' (or g_i g_i'), g_i = G's column i.
  const Eigen::MatrixXd& G = buf.G;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const int col = n + CovarianceEntryIndex(n, i, j);
      for (int s = 0; s < n; ++s) {
        for (int r = s; r < n; ++r) {
          double d = G(r, i) * G(s, j);
          if (i != j) d += G(r, j) * G(s, i);
          ws->Fb(n + CovarianceEntryIndex(n, r, s), col) = d;
        }
      }
    }
  }
}

void LinearGaussianBeliefDynamics::DoCalcWeightedHessian(const Eigen::Ref<const Eigen::VectorXd>& b,
                                                         const Eigen::Ref<const Eigen::VectorXd>& u,
                                                         const Eigen::Ref<const Eigen::VectorXd>& w,
                                                         BeliefDynamicsWorkspace* ws) const {
  Buffers& buf = buffers<Buffers>(ws);
  Step(b, u, ws, &buf);
  const int n = state_size();
  buf.SiC = C_;
  buf.S_llt.solveInPlace(buf.SiC);
  buf.H.noalias() = C_.transpose() * buf.SiC;
  // w' vech(X) = trace(Wsym X) for a symmetric X, Wsym = (Wlow + Wlow') / 2.
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      const double wij = w(n + CovarianceEntryIndex(n, i, j));
      buf.Wsym(i, j) = buf.Wsym(j, i) = i == j ? wij : 0.5 * wij;
    }
  }
  buf.PH.noalias() = buf.Wsym * buf.IKC;  // scratch
  buf.Y.noalias() = buf.IKC.transpose() * buf.PH;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {  // P = A D A', D = E_ij + E_ji (or E_ii)
      Eigen::MatrixXd& P = buf.P[CovarianceEntryIndex(n, i, j)];
      P.noalias() = A_.col(i) * A_.col(j).transpose();
      if (i != j) P.noalias() += A_.col(j) * A_.col(i).transpose();
    }
  }
  // w' d2Sigma+[Da, Db] = -trace(Y (Pa H Pb + Pb H Pa)) = -2 trace(Y Pa H Pb).
  ws->hessian.setZero();
  const int nt = CovarianceEntryCount(n);
  for (int a = 0; a < nt; ++a) {
    buf.PH.noalias() = buf.P[a] * buf.H;
    buf.YPH.noalias() = buf.Y * buf.PH;
    for (int c = 0; c <= a; ++c) {
      const double h = -2.0 * buf.YPH.transpose().cwiseProduct(buf.P[c]).sum();
      ws->hessian(n + a, n + c) = ws->hessian(n + c, n + a) = h;
    }
  }
}

void LinearGaussianBeliefDynamics::DoCalcModeWeights(const Eigen::Ref<const Eigen::VectorXd>&,
                                                     Eigen::VectorXd* w) const {
  (*w)(0) = 1.0;
}

}  // namespace hpomdp
