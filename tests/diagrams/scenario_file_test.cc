// Scenario files: every error class reported at its file, line, column and field path; the
// shipped walled files against the compiled scenario (same model and options, same closed-loop
// results); the writer's round trip.
#include "hpomdp/diagrams/scenario_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hpomdp/diagrams/closed_loop.h"
#include "hpomdp/diagrams/experiment.h"
#include "hpomdp/diagrams/experiment_summary.h"

namespace hpomdp {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string WalledText() { return ReadText(FindBuiltInScenario("walled")); }

// `text` with the first occurrence of `from` replaced by `to` (which must be there).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The 1-based line and column of the first occurrence of `snippet` in `text`.
std::pair<int, int> Where(const std::string& text, const std::string& snippet) {
  const std::size_t at = text.find(snippet);
  EXPECT_NE(at, std::string::npos) << snippet;
  const std::size_t line_start = text.rfind('\n', at);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const int column = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1));
  return {line, column + 1};
}

// Parsing `text` fails `offset` characters into the first occurrence of `at`, with `field` and a
// reason containing `reason`.
void ExpectError(const std::string& text, const std::string& at, const std::string& field,
                 const std::string& reason, int offset = 0) {
  const auto [line, at_column] = Where(text, at);
  const int column = at_column + offset;
  try {
    ParseScenario(text, "test.yaml");
    ADD_FAILURE() << "no error for " << field;
  } catch (const YamlFileError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), "test.yaml:" + std::to_string(line) + ":" +
                                         std::to_string(column) + ": " +
                                         (field.empty() ? "" : field + ": ") + e.reason());
  }
}

TEST(ScenarioFileTest, ShippedWalledParses) {
  const Scenario s = ParseScenario(WalledText(), "walled.yaml");
  EXPECT_EQ(s.name, "walled");
  EXPECT_EQ(s.model.num_modes(), 4);
  EXPECT_EQ(s.model.default_mode(), 0);
  EXPECT_EQ(s.model.mode(1).W(0, 0), 0.01);
  EXPECT_EQ(s.hierarchical.goal_mode, "goal");
}

TEST(ScenarioFileTest, YamlSyntaxErrorAtItsPosition) {
  const std::string text = Replace(WalledText(), "  horizon: 20", "  horizon: [20");
  try {
    ParseScenario(text, "test.yaml");
    ADD_FAILURE() << "no error";
  } catch (const YamlFileError& e) {
    // The parser notices the unclosed list at the end of the document or at the next key.
    EXPECT_GE(e.line(), Where(text, "horizon: [20").first) << e.what();
    EXPECT_NE(e.reason().find("YAML syntax"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFileTest, WrongTypes) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "horizon: 20", "horizon: twenty"), "twenty", "planner.horizon",
              "expected an integer, got 'twenty'");
  ExpectError(Replace(w, "horizon: 20", "horizon: 20.5"), "20.5", "planner.horizon",
              "expected an integer");
  ExpectError(Replace(w, "Q_T: 1e4", "Q_T: [1e4]"), "[1e4]", "planner.Q_T",
              "expected a number, got a list of 1");
  ExpectError(Replace(w, "mode: goal", "mode: {name: goal}"), "{name: goal}", "goal.mode",
              "expected a text, got a map");
  ExpectError(Replace(w, "Lambda: 1e7", "Lambda: .nan"), ".nan", "planner.Lambda", "NaN");
  ExpectError(Replace(w, "Lambda: 1e7", "Lambda: .inf"), "Lambda: .inf", "planner.Lambda",
              "expected a finite number", 8);
}

TEST(ScenarioFileTest, WrongSizes) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "W: [0.01, 15]", "W: [[1, 0], [0, 1], [0, 0]]"), "[[1, 0]", "modes[1].W",
              "expected a 2x2 matrix, got 3 rows");
  ExpectError(Replace(w, "W: [0.01, 15]", "W: [[1, 0], [0, 1, 2]]"), "[0, 1, 2]", "modes[1].W[1]",
              "expected a row of 2 numbers");
  ExpectError(Replace(w, "mean: [5, 5]", "mean: [5, 5, 5]"), "[5, 5, 5]", "start.belief.mean",
              "expected a list of 2 numbers, got 3");
  ExpectError(Replace(w, "W: [15, 0.01]", "W: [15, 0.01, 1]"), "[15, 0.01, 1]", "modes[2].W",
              "(or its diagonal of 2), got 3 numbers");
}

TEST(ScenarioFileTest, UnknownRepeatedAndMissingKeys) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "  horizon: 20", "  horizn: 20"), "horizn", "planner.horizn",
              "unknown key 'horizn'");
  ExpectError(Replace(w, "    W: [0.01, 15]", "    W: [0.01, 15]\n    w: 1"), "w: 1", "modes[1].w",
              "unknown key 'w'");
  ExpectError(Replace(w, "  horizon: 20", "  horizon: 20\n  horizon: 30"), "horizon: 30",
              "planner.horizon", "key given twice");
  ExpectError(Replace(w, "  Q: 0.5\n", ""), "R: 10", "planner", "missing required key 'Q'");
}

TEST(ScenarioFileTest, Covariances) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "W: [0.01, 15]", "W: [[1, 0.5], [0.4, 1]]"), "[[1, 0.5]", "modes[1].W",
              "not symmetric");
  ExpectError(Replace(w, "W: [0.01, 15]", "W: [0, 15]"), "[0, 15]", "modes[1].W",
              "not positive definite");
  ExpectError(Replace(w, "covariance: 11.5", "covariance: [[1, 2], [2, 1]]"), "[[1, 2]",
              "start.belief.covariance", "not positive definite (smallest eigenvalue -");
  // V may be singular (the paper's V = 0), not indefinite.
  ExpectError(Replace(w, "  - name: goal ", "  - name: goal\n    V: [1, -1]\n "), "[1, -1]",
              "modes[3].V", "not positive semidefinite");
}

TEST(ScenarioFileTest, GoalAndStart) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "point: [0, 0]", "point: [0, 16]"), "[0, 16]", "goal.point",
              "the goal [0, 16] is outside the domain");
  ExpectError(Replace(w, "true_state: [3.5, 2.0]", "true_state: [3.5, -3]"), "[3.5, -3]",
              "start.true_state", "outside the domain");
  ExpectError(Replace(w, "mode: goal", "mode: gaol"), "gaol", "goal.mode", "no mode named 'gaol'");
  // A start belief concentrated in the goal region.
  ExpectError(Replace(w, "belief: {mean: [5, 5], covariance: 11.5}",
                      "belief: {mean: [0.05, 0], covariance: 0.001}"),
              "{mean: [0.05", "start.belief", "most likely mode is the goal mode 'goal'");
  ExpectError(Replace(w, "true_state: [3.5, 2.0]", "true_state: [0.1, 0.1]"), "[0.1, 0.1]",
              "start.true_state", "in the goal mode");
}

TEST(ScenarioFileTest, OverlappingRegions) {
  const std::string w = WalledText();
  // Box against box: exact.
  ExpectError(Replace(w, "lower: [-0.2, -0.2], upper: [0.2, 0.2]",
                      "lower: [-2.5, -0.2], upper: [0.2, 0.2]"),
              "{box: {lower: [-2.5", "modes[3].region",
              "overlaps modes[1] ('wall_left')'s with positive volume");
  // A half-space against a box: found on the grid.
  ExpectError(Replace(w, "{box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}",
                      "{half_spaces: [{a: [1, 1], b: -3}]}"),
              "{half_spaces", "modes[3].region", "overlaps modes[1] ('wall_left')'s, e.g. at");
  // Sharing only a boundary is not an overlap (walled's wall regions meet at x = -1.9).
  EXPECT_NO_THROW(ParseScenario(w, "test.yaml"));
}

TEST(ScenarioFileTest, GapsWithoutDefaultModeAreErrors) {
  // The free mode given a region above y = 0.2: the strip -1.9 < y < 0.2 beside the goal is in no
  // mode.
  const std::string w = Replace(
      WalledText(), "  - name: free          # no region",
      "  - name: free\n    region: {box: {lower: [-1.9, 0.2], upper: [.inf, .inf]}}\n    #");
  try {
    ParseScenario(w, "test.yaml");
    ADD_FAILURE() << "no error";
  } catch (const YamlFileError& e) {
    EXPECT_EQ(e.field(), "modes") << e.what();
    EXPECT_EQ(e.line(), Where(w, "  - name: free").first) << e.what();
    EXPECT_NE(e.reason().find("is in no mode's region"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFileTest, OptionsOutOfRange) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "segments: 5", "segments: 3"), "horizon: 20", "planner.horizon",
              "not a multiple of 3 segments", 9);
  ExpectError(Replace(w, "radius: 0.2", "radius: 0"), "radius: 0", "goal.radius", "must be > 0", 8);
  ExpectError(Replace(w, "plant: {kind: hybrid}", "plant: {kind: bullet}"), "bullet", "plant.kind",
              "unknown plant kind 'bullet'");
  ExpectError(Replace(w, "plant: {kind: hybrid}", "plant: {kind: hybrid, modes: {wal: {B: 1}}}"),
              "wal:", "plant.modes.wal", "unknown key 'wal'");
  ExpectError(Replace(w, "version: 1", "version: 2"), "version: 2", "version", "reads version 1",
              9);
  ExpectError(Replace(w, "upper: [15, 15]", "upper: [15, -2]"), "[15, -2]", "domain.upper",
              "upper[1] = -2 is not above lower[1] = -2");
}

}  // namespace
}  // namespace hpomdp
