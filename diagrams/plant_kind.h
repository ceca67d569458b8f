#pragma once

/// @file
/// A kind of true plant, as a closed loop runs it: the blocks it adds to the loop's diagram, their
/// step, how a run starts, its recorder and its scenario-file fields. The closed loop
/// (closed_loop.h) has one slot for it; plant_kinds.h finds a kind by the name a scenario gives.

#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <string>

#include "hpomdp/diagrams/plant_recorder.h"
#include "hpomdp/framework/diagram_builder.h"
#include "hpomdp/scenario/plant_format.h"
#include "hpomdp/scenario/scenario.h"

namespace hpomdp {

/// The plant's blocks in a closed loop, as its kind added them.
struct PlantBlocks {
  /// The block whose context holds the plant's state (the one its kind seeds and records).
  const System* block = nullptr;
  /// Where the controller's u (size m) goes.
  const InputPort* control_input = nullptr;
  /// The true state in the planning model's coordinates (size n) and its mode (size 1), for the
  /// sensor: z = H_q(x) + w with the scenario's plant_model.
  const OutputPort* state_output = nullptr;
  const OutputPort* mode_output = nullptr;
};

/// A kind of true plant. Stateless and shared: what differs between loops is in their blocks,
/// and between runs in their contexts.
class PlantKind {
 public:
  virtual ~PlantKind() = default;

  /// The name a scenario file's plant.kind gives.
  virtual std::string name() const = 0;
  /// Its fields in a scenario file; null for `hybrid`, whose fields are the scenario's own.
  virtual std::shared_ptr<const PlantFormat> format() const = 0;

  /// The step T of the loop (simulated seconds): every block of the loop runs once per step.
  virtual double period(const Scenario& scenario) const = 0;

  /// Adds the plant's blocks to *builder, its update at t = offset + k T; the plant's main block
  /// is named "plant" or, for a kind whose plant is a scene of several blocks, named for it.
  virtual PlantBlocks AddBlocks(const Scenario& scenario, double offset,
                                DiagramBuilder* builder) const = 0;

  /// Before a run of the loop whose plant is `blocks` (context *root): seeds the plant's noise
  /// with `noise_seed` (the run's stream for it: MixSeed(run seed, 1), experiments/episode.h)
  /// and, when the scenario draws its true start per run, puts the plant at `true_start` (null
  /// otherwise).
  virtual void StartRun(const PlantBlocks& blocks, const Diagram& diagram, Context* root,
                        uint64_t noise_seed, const Eigen::VectorXd* true_start) const = 0;

  /// What an episode records of it, and how a run ends (plant_recorder.h); by default the
  /// PlantRecorder's defaults.
  virtual const PlantRecorder& recorder() const;
};

}  // namespace hpomdp
