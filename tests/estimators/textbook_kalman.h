#pragma once

// The textbook Kalman filter of a linear-Gaussian model, written out, as an independent number for
// the reference filters' tests: x+ = A x + B u + c + v, v ~ N(0, V); z = C x + d + w, w ~ N(0, W).

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

namespace hpomdp::testing {

struct LinearGaussianModel {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd c;
  Eigen::MatrixXd C;
  Eigen::VectorXd d;
  Eigen::MatrixXd V, W;
};

struct KalmanStep {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  double log_evidence = 0.0;  // log p(z_1..t)
};

// Steps 0..T: predict with u_t, update with z_{t+1}; the evidence adds log N(z; C x^- + d, S).
inline std::vector<KalmanStep> TextbookKalman(const LinearGaussianModel& s, Eigen::VectorXd mean,
                                              Eigen::MatrixXd covariance,
                                              const std::vector<Eigen::VectorXd>& controls,
                                              const std::vector<Eigen::VectorXd>& measurements) {
  std::vector<KalmanStep> steps = {{mean, covariance, 0.0}};
  double log_evidence = 0.0;
  for (size_t t = 0; t < controls.size(); ++t) {
    mean = s.A * mean + s.B * controls[t] + s.c;
    covariance = s.A * covariance * s.A.transpose() + s.V;
    const Eigen::MatrixXd S = s.C * covariance * s.C.transpose() + s.W;
    const Eigen::VectorXd innovation = measurements[t] - s.C * mean - s.d;
    const Eigen::MatrixXd K = covariance * s.C.transpose() * S.inverse();
    log_evidence += -0.5 * innovation.dot(S.inverse() * innovation) -
                    0.5 * std::log((2.0 * std::numbers::pi * S).determinant());
    mean += K * innovation;
    covariance = (Eigen::MatrixXd::Identity(mean.size(), mean.size()) - K * s.C) * covariance;
    covariance = 0.5 * (covariance + covariance.transpose()).eval();
    steps.push_back({mean, covariance, log_evidence});
  }
  return steps;
}

}  // namespace hpomdp::testing
