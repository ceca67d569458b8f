#pragma once

#include <Eigen/Dense>

#include "hpomdp/diagrams/plant_kind.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/systems/insertion/insertion_scene.h"

namespace hpomdp {

/// The values of an insertion run's step beyond EpisodeStep's (whose true_state is the tip's
/// (x, y) and true_mode the contact's mode, InsertionContactMode): the CSV log's columns true_z,
/// contact, seated, phase, motion_x, motion_y, motion_z (EpisodeStep::plant_values, in order).
struct InsertionStepValues {
  /// The tip's height (cm), the scene's contact code (InsertionContact) and seated flag.
  double z = 0.0;
  int contact = 0;
  bool seated = false;
  /// 1: localization (the closed loop), 2: the move above the hole and the insertion.
  int phase = 1;
  /// The hand's motion commanded during the step (the scene's input; zero at the start).
  Eigen::Vector3d motion = Eigen::Vector3d::Zero();

  /// The values of `step` of an insertion run.
  static InsertionStepValues Of(const EpisodeStep& step);
  /// As EpisodeStep::plant_values.
  Eigen::VectorXd Values() const;
};

/// Plant kind `insertion`: the Bullet scene of the paper's Domain II (InsertionScene, "scene") as
/// the true plant of a planar scenario (docs/insertion.md), its config an InsertionTask. The
/// planar control u goes to the hand's motion (u, 0) ("to_motion"); the sensor reads the tip's
/// (x, y) ("planar") in the mode of the scene's contact reading ("contact_mode"). Its step is the
/// scene's step_period; it has no noise of its own. Its recorder logs the scene's columns
/// (InsertionStepValues) and, once the localization's termination test held, runs the task's
/// second phase on the scene alone: lift, move above the hole, move down (docs/insertion.md). A
/// run succeeds when the gear is seated; its final error is the tip's (x, y) minus the hole's
/// centre.
class InsertionPlantKind final : public PlantKind {
 public:
  std::string name() const override { return "insertion"; }
  std::shared_ptr<const PlantFormat> format() const override { return InsertionPlantFormat(); }
  double period(const Scenario& scenario) const override;
  PlantBlocks AddBlocks(const Scenario& scenario, double offset,
                        DiagramBuilder* builder) const override;
  /// A drawn true start puts the tip there, at the task's localization_z.
  void StartRun(const PlantBlocks& blocks, const Diagram& diagram, Context* root,
                uint64_t noise_seed, const Eigen::VectorXd* true_start) const override;
  const PlantRecorder& recorder() const override;

  /// The scene of a loop built with this kind.
  static const InsertionScene& Scene(const PlantBlocks& blocks);
};

}  // namespace hpomdp
