#include "hpomdp/estimators/filter_math.h"

#include <cmath>
#include <numbers>
#include <type_traits>

#include "hpomdp/framework/math/cholesky.h"
#include "hpomdp/framework/math/lazy_product.h"

namespace hpomdp {

template <class Scalar>
FilterWorkspace<Scalar>::FilterWorkspace(int n, int k)
    : innov(VectorX<Scalar>::Zero(k)),
      y(VectorX<Scalar>::Zero(k)),
      HP(MatrixX<Scalar>::Zero(k, n)),
      S(MatrixX<Scalar>::Zero(k, k)),
      S_chol(MatrixX<Scalar>::Zero(k, k)),
      W_chol(MatrixX<Scalar>::Zero(k, k)),
      K(MatrixX<Scalar>::Zero(n, k)),
      IKH(MatrixX<Scalar>::Zero(n, n)),
      nn(MatrixX<Scalar>::Zero(n, n)),
      nk(MatrixX<Scalar>::Zero(n, k)),
      dev(VectorX<Scalar>::Zero(n)),
      wdev(VectorX<Scalar>::Zero(n)) {}

template <class Scalar>
void PredictAffineMean(const MatrixX<Scalar>& A, const MatrixX<Scalar>& B, const VectorX<Scalar>& c,
                       const VectorX<Scalar>& mu, const VectorX<Scalar>& u, VectorX<Scalar>* x) {
  LazyProductInto<ProductUpdate::kAssign>(A, mu, x);
  LazyProductInto<ProductUpdate::kAdd>(B, u, x);
  *x += c;
}

template <class Scalar>
void PredictCovariance(const MatrixX<Scalar>& F, const MatrixX<Scalar>& Sigma,
                       const MatrixX<Scalar>& V, FilterWorkspace<Scalar>* fw, MatrixX<Scalar>* P) {
  LazyProductInto<ProductUpdate::kAssign>(F, Sigma, &fw->nn);
  LazyProductInto<ProductUpdate::kAssign>(fw->nn, F.transpose(), P);
  *P += V;
}

namespace {

// *cov += w dev dev' (dev = fw->dev). Eigen evaluates the outer product (w dev) dev' as
// wdev = w dev, then column j += dev(j) * wdev; SecondOrderAutoDiff repeats exactly those
// operations in place.
template <class Scalar>
void AddWeightedOuterProduct(const Scalar& w, FilterWorkspace<Scalar>* fw, MatrixX<Scalar>* cov) {
  if constexpr (std::is_same_v<Scalar, SecondOrderAutoDiff>) {
    const Eigen::Index n = fw->dev.size();
    for (Eigen::Index i = 0; i < n; ++i) fw->wdev(i).SetProduct(w, fw->dev(i));
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < n; ++i) (*cov)(i, j).AddProduct(fw->dev(j), fw->wdev(i));
    }
  } else {
    cov->noalias() += w * fw->dev * fw->dev.transpose();
  }
}

}  // namespace

template <class Scalar>
void MomentMatch(ZeroWeightRule rule, const VectorX<Scalar>& w,
                 const std::vector<VectorX<Scalar>>& means,
                 const std::vector<MatrixX<Scalar>>& covs, FilterWorkspace<Scalar>* fw,
                 VectorX<Scalar>* mean, MatrixX<Scalar>* cov) {
  const int Q = static_cast<int>(w.size());
  mean->setZero();
  for (int q = 0; q < Q; ++q) {
    if (SkipsWeight(rule, w(q))) continue;
    for (Eigen::Index i = 0; i < mean->size(); ++i) AddProduct(w(q), means[q](i), &(*mean)(i));
  }
  cov->setZero();
  for (int q = 0; q < Q; ++q) {
    if (SkipsWeight(rule, w(q))) continue;
    fw->dev = means[q] - *mean;
    for (Eigen::Index j = 0; j < cov->cols(); ++j) {
      for (Eigen::Index i = 0; i < cov->rows(); ++i) AddProduct(w(q), covs[q](i, j), &(*cov)(i, j));
    }
    AddWeightedOuterProduct(w(q), fw, cov);
  }
  SymmetrizeInPlace(cov);
}

template <class Scalar>
bool VariancesWithinPrior(const MatrixX<Scalar>& P, const MatrixX<Scalar>& prior, double tol) {
  for (Eigen::Index i = 0; i < prior.rows(); ++i) {
    const double v = ValueOf(P(i, i));
    if (!(v >= -tol && v <= ValueOf(prior(i, i)) + tol)) return false;
  }
  return true;
}

namespace {

// The Cholesky factor of S = H Sigma H' + W into fw->S_chol with pivot j floored at pivot j of W's
// factor (a lower bound of the exact pivot, see FactorInnovationCovariance). False if W has a
// pivot that is not positive.
template <class Scalar>
bool FlooredCholesky(const MatrixX<Scalar>& S, const MatrixX<Scalar>& W,
                     FilterWorkspace<Scalar>* fw) {
  using std::sqrt;
  const int k = static_cast<int>(S.rows());
  MatrixX<Scalar>& L = fw->S_chol;
  MatrixX<Scalar>& LW = fw->W_chol;
  for (int j = 0; j < k; ++j) {
    Scalar dw = W(j, j), d = S(j, j);
    for (int p = 0; p < j; ++p) {
      SubtractProduct(LW(j, p), LW(j, p), &dw);
      SubtractProduct(L(j, p), L(j, p), &d);
    }
    if (!(ValueOf(dw) > 0.0)) return false;
    if (!(ValueOf(d) >= ValueOf(dw))) d = dw;
    const Scalar lw = sqrt(dw), l = sqrt(d);
    LW(j, j) = lw;
    L(j, j) = l;
    for (int i = 0; i < j; ++i) LW(i, j) = L(i, j) = Scalar(0.0);
    for (int i = j + 1; i < k; ++i) {
      Scalar vw = W(i, j), v = S(i, j);
      for (int p = 0; p < j; ++p) {
        SubtractProduct(LW(i, p), LW(j, p), &vw);
        SubtractProduct(L(i, p), L(j, p), &v);
      }
      LW(i, j) = vw / lw;
      L(i, j) = v / l;
    }
  }
  return true;
}

}  // namespace

template <class Scalar>
bool FactorInnovationCovariance(const MatrixX<Scalar>& H, const MatrixX<Scalar>& Sigma,
                                const MatrixX<Scalar>& W, FilterWorkspace<Scalar>* fw) {
  const int k = static_cast<int>(H.rows());
  LazyProductInto<ProductUpdate::kAssign>(H, Sigma, &fw->HP);
  LazyProductInto<ProductUpdate::kAssign>(fw->HP, H.transpose(), &fw->S);
  fw->S += W;
  SymmetrizeInPlace(&fw->S);
  SemidefiniteCholesky(fw->S, k, &fw->S_chol);
  for (int i = 0; i < k; ++i) {
    if (!(ValueOf(fw->S_chol(i, i)) > 0.0)) return FlooredCholesky(fw->S, W, fw);
  }
  return true;
}

template <class Scalar>
Scalar GaussianLogLikelihood(LogLikelihoodForm form, FilterWorkspace<Scalar>* fw) {
  using std::log;
  const int k = static_cast<int>(fw->innov.size());
  const MatrixX<Scalar>& L = fw->S_chol;
  for (int i = 0; i < k; ++i) {  // forward substitution L y = innov
    Scalar v = fw->innov(i);
    for (int j = 0; j < i; ++j) SubtractProduct(L(i, j), fw->y(j), &v);
    fw->y(i) = v / L(i, i);
  }
  if (form == LogLikelihoodForm::kWithoutConstant) {
    Scalar ll = -0.5 * fw->y.squaredNorm();
    for (int i = 0; i < k; ++i) ll -= log(L(i, i));
    return ll;
  }
  Scalar maha(0.0), log_det(0.0);
  for (int i = 0; i < k; ++i) maha += fw->y(i) * fw->y(i);
  for (int i = 0; i < k; ++i) log_det += 2.0 * log(L(i, i));
  return -0.5 * (maha + log_det + k * std::log(2.0 * std::numbers::pi));
}

template <class Scalar>
void JosephUpdate(const VectorX<Scalar>& mu, const MatrixX<Scalar>& Sigma, const MatrixX<Scalar>& H,
                  const MatrixX<Scalar>& W, FilterWorkspace<Scalar>* fw, VectorX<Scalar>* mean,
                  MatrixX<Scalar>* cov) {
  // K = Sigma H' S^{-1}: K' = S^{-1} (H Sigma).
  CholeskySolveInPlace(fw->S_chol, static_cast<int>(H.rows()), &fw->HP);
  fw->K = fw->HP.transpose();
  *mean = mu;
  LazyProductInto<ProductUpdate::kAdd>(fw->K, fw->innov, mean);
  // Joseph form (I - K H) Sigma (I - K H)' + K W K'.
  fw->IKH.setIdentity();
  LazyProductInto<ProductUpdate::kSubtract>(fw->K, H, &fw->IKH);
  LazyProductInto<ProductUpdate::kAssign>(fw->IKH, Sigma, &fw->nn);
  LazyProductInto<ProductUpdate::kAssign>(fw->nn, fw->IKH.transpose(), cov);
  LazyProductInto<ProductUpdate::kAssign>(fw->K, W, &fw->nk);
  LazyProductInto<ProductUpdate::kAdd>(fw->nk, fw->K.transpose(), cov);
}

#define HPOMDP_INSTANTIATE_FILTER_MATH(S)                                                         \
  template struct FilterWorkspace<S>;                                                             \
  template void PredictAffineMean<S>(const MatrixX<S>&, const MatrixX<S>&, const VectorX<S>&,     \
                                     const VectorX<S>&, const VectorX<S>&, VectorX<S>*);          \
  template void PredictCovariance<S>(const MatrixX<S>&, const MatrixX<S>&, const MatrixX<S>&,     \
                                     FilterWorkspace<S>*, MatrixX<S>*);                           \
  template void MomentMatch<S>(ZeroWeightRule, const VectorX<S>&, const std::vector<VectorX<S>>&, \
                               const std::vector<MatrixX<S>>&, FilterWorkspace<S>*, VectorX<S>*,  \
                               MatrixX<S>*);                                                      \
  template bool VariancesWithinPrior<S>(const MatrixX<S>&, const MatrixX<S>&, double);            \
  template bool FactorInnovationCovariance<S>(const MatrixX<S>&, const MatrixX<S>&,               \
                                              const MatrixX<S>&, FilterWorkspace<S>*);            \
  template S GaussianLogLikelihood<S>(LogLikelihoodForm, FilterWorkspace<S>*);                    \
  template void JosephUpdate<S>(const VectorX<S>&, const MatrixX<S>&, const MatrixX<S>&,          \
                                const MatrixX<S>&, FilterWorkspace<S>*, VectorX<S>*, MatrixX<S>*);

HPOMDP_INSTANTIATE_FILTER_MATH(double)
HPOMDP_INSTANTIATE_FILTER_MATH(AutoDiff)
HPOMDP_INSTANTIATE_FILTER_MATH(SecondOrderAutoDiff)
#undef HPOMDP_INSTANTIATE_FILTER_MATH

}  // namespace hpomdp
