// contact_consistency_report: the consistency of estimator kinds on the scripted contact sequences
// against the reference filters, as Markdown tables (tests/estimators/consistency_harness.h).
//
//   contact_consistency_report KIND... [--seeds N] [--first-seed S] [--particles N]
//                              [--sequence NAME] [--steps]
//
// One table per kind, one row per sequence; --sequence runs only the named sequence (repeatable),
// --steps adds a table per sequence with one row per step.

#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hpomdp/estimators/estimator_kinds.h"
#include "tests/estimators/consistency_harness.h"
#include "tests/estimators/consistency_summary.h"
#include "tests/estimators/scripted_sequences.h"

namespace {

using hpomdp::testing::ConsistencyOptions;
using hpomdp::testing::ScriptedSequence;

struct Arguments {
  std::vector<std::string> kinds;
  std::vector<std::string> sequences;
  ConsistencyOptions options;
  bool steps = false;
};

long Number(const std::string& flag, const char* text) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || value < 1) {
    throw std::invalid_argument(flag + " needs a positive whole number, got '" + text + "'");
  }
  return value;
}

Arguments Parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--steps") {
      a.steps = true;
    } else if ((arg == "--seeds" || arg == "--first-seed" || arg == "--particles" ||
                arg == "--sequence") &&
               !has_value) {
      throw std::invalid_argument(arg + " needs a value");
    } else if (arg == "--seeds") {
      a.options.num_seeds = static_cast<int>(Number(arg, argv[++i]));
    } else if (arg == "--first-seed") {
      a.options.first_seed = static_cast<uint64_t>(Number(arg, argv[++i]));
    } else if (arg == "--particles") {
      a.options.particle_filter.num_particles = static_cast<int>(Number(arg, argv[++i]));
    } else if (arg == "--sequence") {
      a.sequences.push_back(argv[++i]);
    } else if (arg.starts_with("--")) {
      throw std::invalid_argument("unknown option " + arg);
    } else {
      hpomdp::FindEstimatorKind(arg);  // throws, listing the kinds, if unknown
      a.kinds.push_back(arg);
    }
  }
  if (a.kinds.empty()) throw std::invalid_argument("name at least one estimator kind");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments a = Parse(argc, argv);
    std::vector<ScriptedSequence> sequences;
    if (a.sequences.empty()) {
      sequences = hpomdp::testing::ScriptedSequences();
    } else {
      for (const std::string& name : a.sequences) {
        sequences.push_back(hpomdp::testing::FindScriptedSequence(name));
      }
    }
    std::vector<hpomdp::testing::SequenceRun> runs;
    for (const ScriptedSequence& sequence : sequences) {
      runs.push_back(hpomdp::testing::RunSequence(sequence, a.kinds, a.options));
    }
    std::cout << a.options.num_seeds << " seeds from " << a.options.first_seed
              << "; outside 99 %: seeds whose truth is outside the belief's 99 % ellipse; sd "
                 "ratio: ours / reference (sds below 0.01 raised to it); true mode missed: "
                 "seed-steps where the reference gives the true mode >= 0.99 and the kind < 0.9, "
                 "of those where the reference does; each figure at its worst step (t) / over "
                 "all steps.\n";
    for (const std::string& kind : a.kinds) {
      std::cout << "\n## " << kind << "\n\n" << hpomdp::testing::MarkdownTable(runs, kind);
      if (!a.steps) continue;
      for (const hpomdp::testing::SequenceRun& run : runs) {
        std::cout << "\n### " << kind << ": " << run.sequence << "\n\n"
                  << hpomdp::testing::MarkdownStepTable(run, kind);
      }
    }
    for (const hpomdp::testing::SequenceRun& run : runs) {
      for (size_t k = 0; k < run.kinds.size(); ++k) {
        for (const std::string& failure : run.failures[k]) {
          std::cout << "failure of " << run.kinds[k] << " on " << run.sequence << ": " << failure
                    << "\n";
        }
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "contact_consistency_report: " << e.what() << "\n";
    return 2;
  }
}
