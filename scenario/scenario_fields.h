#pragma once

/// @file
/// The scenario file format's fields, declared once (docs/scenario-format.md, "The fields"):
/// ParseScenario reads a file by this table, WriteScenario writes one by it, two scenarios are
/// compared by it, and the docs' field list is checked against it.

#include <string>

#include "hpomdp/scenario/field_table.h"
#include "hpomdp/scenario/scenario.h"
#include "hpomdp/systems/hybrid/hybrid_model.h"

namespace hpomdp {

/// A scenario being read: the fields read so far, and what the later ones need.
struct ScenarioReading : Scenario {
  /// The file being read (the default name is its name without folder and extension).
  std::string file;
  /// The dimensions, read before the modes make the model.
  int states = 0, inputs = 0, outputs = 0;
};

/// The scenario format's table: the top-level fields and their sections, in the order they are
/// read, written and documented.
using ScenarioTable = FieldTable<Scenario, ScenarioReading>;
const ScenarioTable& ScenarioFields();

/// A mode's fields as the table of modes[i] reads and writes them: the mode, and for the
/// differences of the true plant's or the estimator's mode, the planning model's mode it changes
/// (a key is written only where the two differ).
struct ModeView {
  const ModeSpec* mode = nullptr;
  const ModeSpec* base = nullptr;
};
/// A mode being read: its sizes, and the mode whose fields an absent key keeps (null: the
/// format's defaults).
struct ModeReading {
  ModeSpec mode;
  int states = 0, inputs = 0, outputs = 0;
  const ModeSpec* base = nullptr;
};
using ModeTable = FieldTable<ModeView, ModeReading>;
/// modes[i]: name, A, B, c, C, d, V, W, region.
const ModeTable& PlanningModeFields();
/// A mode's differences (plant.modes.<name>, estimator.modes.<name>): A, B, c, C, d, V, W.
const ModeTable& ModeDifferenceFields();

/// The scenario's first differing field (its path in the file, e.g. "planner.horizon"), or ""
/// when the two are the same in every field the format has.
std::string FirstDifference(const Scenario& a, const Scenario& b);

}  // namespace hpomdp
