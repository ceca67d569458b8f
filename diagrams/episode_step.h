#pragma once

#include <Eigen/Dense>

namespace hpomdp {

/// The closed loop's values at time t = step: the start for step 0, otherwise the end of the step
/// from t = step - 1 to t = step (docs/outputs.md, "The CSV log"). The plant's part (the true
/// state, its mode and the values of its kind's own columns) comes from its kind's recorder
/// (plant_recorder.h), the rest from the loop's blocks.
struct EpisodeStep {
  int step = 0;
  /// The true state in the planning model's coordinates, and its mode.
  Eigen::VectorXd true_state;
  int true_mode = 0;
  Eigen::VectorXd belief_mean;
  Eigen::MatrixXd belief_covariance;
  Eigen::VectorXd mode_probabilities;
  /// Control applied from t = step - 1 to t = step (zero at step 0).
  Eigen::VectorXd control;
  int replans = 0;
  /// Index of the plan the controller followed from t = step - 1 (0 = the first plan, i = the
  /// i-th replan); -1 at step 0.
  int plan_index = -1;
  /// The belief that plan expected at t = step (its nominal mean and covariance); empty at step 0
  /// (and after a failed replan of a used-up plan, which expects nothing further).
  Eigen::VectorXd planned_mean;
  Eigen::MatrixXd planned_covariance;
  /// The observation z measured from this step's true state (empty at step 0).
  Eigen::VectorXd observation;
  /// The values of the plant kind's own columns (PlantRecorder::columns), one each; empty for a
  /// kind without any.
  Eigen::VectorXd plant_values;
};

}  // namespace hpomdp
