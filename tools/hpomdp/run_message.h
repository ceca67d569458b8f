#pragma once

#include <string>

#include "hpomdp/experiments/episode.h"

namespace hpomdp {

/// One finished run as it travels from the process that ran it to the one that writes the outputs
/// (docs/scaling.md): the run's record and its output files, already rendered.
struct RunMessage {
  /// Index of the planner in the experiment's order (hierarchical before direct for "both").
  int planner = 0;
  /// The run's record: the EpisodeResult fields that summary.json and the progress report read
  /// (run, seed, error, terminated, success, steps, replans, failed_replans, the plan times,
  /// wall_time_s, final_error, final_max_cov_eig, mode_sequence and the first plan's
  /// hierarchical.mode_sequence), bit for bit; no trajectory and no plans (RecordFields,
  /// episode.h).
  EpisodeResult record;
  /// The run's CSV log, as the writing process would render it.
  std::string csv;
  /// The planner's figure when this run is the figure's run (--figure-run), else empty.
  std::string figure_svg;
};

/// A RunMessage as bytes (CBOR: every double exactly, NaN and infinities included; portable
/// across byte orders).
std::string EncodeRunMessage(const RunMessage& message);

/// The RunMessage of EncodeRunMessage's bytes. Throws std::runtime_error naming the field when
/// the bytes are not one.
RunMessage DecodeRunMessage(const std::string& bytes);

}  // namespace hpomdp
