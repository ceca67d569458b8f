#pragma once

// What a reference filter (ExactPosterior, ParticleFilter) says about the state at one step: the
// posterior mean and covariance of x_t and the posterior mode probabilities P(q_t = j | z_1..t).

#include <Eigen/Core>

namespace hpomdp::testing {

struct ReferenceBelief {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd mode_probabilities;
};

}  // namespace hpomdp::testing
