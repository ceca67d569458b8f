#pragma once

/// @file
/// What an episode records of the true plant at each step, and how a run of it ends: the part of
/// a plant kind (plant_kind.h) that the episode's step loop (experiments/episode.h) calls.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "hpomdp/diagrams/episode_step.h"
#include "hpomdp/framework/context.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

struct ClosedLoop;  // closed_loop.h

/// A column of the CSV log that a plant kind adds after the columns every run has
/// (docs/outputs.md): its name, and how a value (EpisodeStep::plant_values) is written; null:
/// as a number.
struct PlantColumn {
  std::string name;
  std::string (*format)(double value) = nullptr;
};

/// How a run ended: the true final state's error (the task's: the goal's for most plants) and
/// whether the run succeeded.
struct PlantRunEnd {
  Eigen::VectorXd final_error;
  bool success = false;
};

/// The recorder of a plant kind. The defaults are a plant whose true state and mode are the
/// outputs of its PlantBlocks, with no columns of its own, that succeeds when the termination
/// test held and the true state is within the goal tolerance. Stateless; one serves every run.
class PlantRecorder {
 public:
  virtual ~PlantRecorder() = default;

  /// The kind's own CSV columns (EpisodeStep::plant_values holds one value each).
  virtual std::vector<PlantColumn> columns() const { return {}; }

  /// Whether the CSV log has the plan's and the observation's columns filled (plan_index,
  /// planned_mean, planned_cov, z); true by default.
  virtual bool logs_plan() const { return true; }

  /// The plant's part of step `step` of the loop: s->true_state, s->true_mode and
  /// s->plant_values, from the loop's context `root`; s->control is already recorded.
  virtual void Record(const ClosedLoop& loop, const Context& root, int step, EpisodeStep* s) const;

  /// After the loop's last step (the termination test held when `terminated`): appends the steps
  /// of a scripted phase of the task, if the kind has one, to *trajectory (which ends with the
  /// loop's last step), and says how the run ended.
  virtual PlantRunEnd Finish(const Scenario& scenario, const ClosedLoop& loop, const Context& root,
                             bool terminated, std::vector<EpisodeStep>* trajectory) const;
};

}  // namespace hpomdp
