#pragma once

/// @file
/// Scenario files: a hybrid planning problem in YAML (docs/scenario-format.md), read into a
/// Scenario with every problem reported as "file:line:column: field.path: reason". The writer is
/// scenario_writer.h, the built-in scenarios built_in_scenarios.h.

#include <cstddef>
#include <string>

#include "hpomdp/scenario/scenario.h"
#include "hpomdp/scenario/yaml_field.h"

namespace hpomdp {

/// The version of the format this library reads and writes (the file's optional `version`).
inline constexpr int kScenarioFormatVersion = 1;

/// Reads a scenario from the YAML `text`; `file` names it in messages. Throws YamlFileError (an
/// std::invalid_argument) at the first problem: a YAML syntax error, a wrong type or size, an
/// unknown or repeated key, a covariance that is not symmetric or not (semi)definite, overlapping
/// mode regions, part of the domain in no mode, a goal or start outside the domain, a start whose
/// most likely mode is the goal mode, an option out of range. Nothing is planned or run.
Scenario ParseScenario(const std::string& text, const std::string& file);

/// The largest scenario file LoadScenarioFile reads, in bytes (16 MiB; the shipped ones are under
/// 10 KiB).
inline constexpr std::size_t kMaxScenarioFileBytes = std::size_t{16} << 20;

/// Reads the scenario file at `path` (messages name the path as given). Only a regular file of at
/// most kMaxScenarioFileBytes is read: a missing file, a directory, a device or FIFO (/dev/zero,
/// a pipe, never opened), a larger file or one that cannot be opened is an std::invalid_argument
/// naming the path and the reason.
Scenario LoadScenarioFile(const std::string& path);

}  // namespace hpomdp
