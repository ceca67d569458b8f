// Scenario files: every error class reported at its file, line, column and field path; the
// writer's round trip. (The shipped walled files against the scenario built in code:
// tests/experiments/compiled_scenarios_test.cc.)
#include "hpomdp/scenario/scenario_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/scenario_fields.h"
#include "hpomdp/scenario/scenario_start.h"
#include "hpomdp/scenario/scenario_summary.h"
#include "hpomdp/scenario/scenario_writer.h"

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

// The messages say what is wrong (issue 26, point 8): an integer or a number out of range is not
// "expected an integer", a quoted number is text, and a control character is shown, not printed
// (a NUL cut the line short).
TEST(ScenarioFileTest, MessagesSayWhatIsWrong) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "max_steps: 200", "max_steps: 9223372036854775807"), "9223372036854775807",
              "goal.max_steps",
              "expected an integer from -2147483647 to 2147483647, got 9223372036854775807 (out of "
              "range)");
  ExpectError(Replace(w, "Q_T: 1e4", "Q_T: 1e400"), "1e400", "planner.Q_T",
              "expected a number, got '1e400', beyond a double's range (magnitude at most "
              "1.8e308)");
  ExpectError(Replace(w, "Q_T: 1e4", "Q_T: -1e400"), "-1e400", "planner.Q_T", "beyond a double's");
  ExpectError(Replace(w, "R: 10", "R: \"10\""), "\"10\"", "planner.R",
              "got the quoted text '10' (a number is written without quotes)");
  ExpectError(Replace(w, "horizon: 20", "horizon: '20'"), "'20'", "planner.horizon",
              "got the quoted text '20'");
  std::string nul = Replace(w, "horizon: 20", "horizon: \"2\\0x\"");
  try {
    ParseScenario(nul, "test.yaml");
    ADD_FAILURE() << "no error";
  } catch (const YamlFileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\0'), std::string::npos);
    EXPECT_NE(what.find("'2\\x00x'"), std::string::npos) << what;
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

// A name is the output folder's (hpomdp-out/<name>): never a path, whatever the file says.
TEST(ScenarioFileTest, ANameCannotChooseAPath) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "name: walled", "name: \"../../etc/x y\""), "\"../../etc", "name",
              "'../../etc/x y' holds a path separator '/'");
  ExpectError(Replace(w, "name: walled", "name: a\\b"), "a\\b", "name",
              "holds a path separator '\\'");
  ExpectError(Replace(w, "name: walled", "name: x y"), "x y", "name", "holds ' '");
  ExpectError(Replace(w, "name: walled", "name: \"..\""), "\"..\"", "name", "starts with '.'");
  ExpectError(Replace(w, "name: walled", "name: a..b"), "a..b", "name", "holds '..'");
  ExpectError(Replace(w, "name: walled", "name: -rf"), "-rf", "name", "starts with '-'");
  ExpectError(Replace(w, "name: walled", "name: \"a\\tb\""), "\"a", "name",
              "holds a control character");
  ExpectError(Replace(w, "name: walled", "name: \"\""), "\"\"", "name", "must not be empty");
  ExpectError(Replace(w, "name: walled", "name: " + std::string(65, 'a')), "aaa", "name",
              "is 65 characters long; at most 64 allowed");
  EXPECT_EQ(
      ParseScenario(Replace(w, "name: walled", "name: " + std::string(64, 'a')), "t.yaml").name,
      std::string(64, 'a'));
  EXPECT_EQ(ParseScenario(Replace(w, "name: walled", "name: Walled_2.v-3"), "t.yaml").name,
            "Walled_2.v-3");
  // Without a `name`, the file's name must be one too.
  const std::string unnamed = Replace(w, "name: walled\n", "");
  EXPECT_EQ(ParseScenario(unnamed, "some/dir/my-walled.yaml").name, "my-walled");
  try {
    ParseScenario(unnamed, "some dir/x y.yaml");
    ADD_FAILURE() << "no error";
  } catch (const YamlFileError& e) {
    EXPECT_EQ(e.file(), "some dir/x y.yaml");
    EXPECT_NE(e.reason().find("the file name gives the scenario name 'x y', which holds ' '"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioFileTest, MixtureStartErrors) {
  const std::string w = WalledText();
  const std::string single = "belief: {mean: [5, 5], covariance: 11.5}";
  auto mixture = [&](const std::string& components) {
    return Replace(w, single, "belief: {components: [" + components + "]}");
  };
  const std::string a = "{weight: 0.5, mean: [5, 5], covariance: 1}";
  ExpectError(mixture(a + ", {weight: 0.4, mean: [6, 6], covariance: 1}"), "[{weight",
              "start.belief.components", "the weights sum to 0.9, not 1");
  ExpectError(mixture(a + ", {weight: 0, mean: [6, 6], covariance: 1}"), "0, mean: [6",
              "start.belief.components[1].weight", "must be > 0");
  ExpectError(mixture(a + ", {weight: 0.5, mean: [6, 16], covariance: 1}"), "[6, 16]",
              "start.belief.components[1].mean", "the belief mean [6, 16] is outside the domain");
  ExpectError(mixture(a + ", {weight: 0.5, mean: [6, 6], covariance: [1, -1]}"), "[1, -1]",
              "start.belief.components[1].covariance", "not positive definite");
  ExpectError(mixture(a + ", {weight: 0.5, mean: [6, 6], covariance: 1, mode: free}"), "mode: free",
              "start.belief.components[1].mode", "unknown key 'mode'");
  ExpectError(mixture(""), "[]}", "start.belief.components", "expected 1 to 16 components, got 0");
  ExpectError(Replace(w, single, "belief: {mean: [5, 5], components: [" + a + "]}"),
              "mean: [5, 5], c", "start.belief.mean",
              "unknown key 'mean' (expected one of: components, mode_probabilities)");
}

TEST(ScenarioFileTest, ModeProbabilityErrors) {
  const std::string w = WalledText();
  auto given = [&](const std::string& p) {
    return Replace(w, "covariance: 11.5}", "covariance: 11.5, mode_probabilities: " + p + "}");
  };
  EXPECT_NO_THROW(ParseScenario(given("derived"), "test.yaml"));
  ExpectError(given("{fre: 1}"), "fre: 1", "start.belief.mode_probabilities.fre",
              "unknown key 'fre' (expected one of: free, wall_left, wall_bottom, goal)");
  ExpectError(given("{free: 0.5, wall_left: 0.4}"), "{free: 0.5", "start.belief.mode_probabilities",
              "the mode probabilities sum to 0.9, not 1");
  ExpectError(given("{free: 1.5, wall_left: -0.5}"), "-0.5",
              "start.belief.mode_probabilities.wall_left", "must be >= 0");
  ExpectError(given("{goal: 0.9, free: 0.1}"), "{goal: 0.9", "start.belief.mode_probabilities",
              "the start belief's most likely mode is the goal mode 'goal'");
  ExpectError(given("maybe"), "maybe", "start.belief.mode_probabilities",
              "expected 'derived' or a map from mode names to probabilities");
}

TEST(ScenarioFileTest, TrueStartErrors) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "true_state: [3.5, 2.0]", "true_state: drawm"), "drawm",
              "start.true_state", "expected a list of 2 numbers or 'drawn', got 'drawm'");
  // A start belief with almost nothing inside the plant's walls cannot be drawn from.
  ExpectError(
      Replace(Replace(w, "true_state: [3.5, 2.0]", "true_state: drawn"), "plant: {kind: hybrid}",
              "plant: {kind: hybrid, walls: {lower: [10, 10], upper: [15, 15]}}"),
      "drawn", "start.true_state", "drawing a true start needs at least 0.01");
  ExpectError(Replace(w, "plant: {kind: hybrid}",
                      "plant: {kind: hybrid, walls: {lower: [4, -2], upper: [15, 15]}}"),
              "[3.5, 2.0]", "start.true_state",
              "the true start [3.5, 2] is outside the plant's walls");
}

TEST(ScenarioFileTest, RegionMassErrors) {
  const std::string w = WalledText();
  auto planner = [&](const std::string& mass) {
    return Replace(w, "  horizon: 20", "  region_mass: " + mass + "\n  horizon: 20");
  };
  auto estimator = [&](const std::string& mass) {
    return Replace(w, "plant: {kind: hybrid}",
                   "plant: {kind: hybrid}\nestimator: {region_mass: " + mass + "}");
  };
  EXPECT_NO_THROW(ParseScenario(planner("{method: fixed_samples, samples: 50}"), "test.yaml"));
  // Monte-Carlo masses are gpb1's; the default kind (imm) computes its own transitions.
  EXPECT_NO_THROW(ParseScenario(Replace(w, "plant: {kind: hybrid}",
                                        "plant: {kind: hybrid}\nestimator: {kind: gpb1, "
                                        "region_mass: {method: monte_carlo, samples: 50}}"),
                                "test.yaml"));
  ExpectError(estimator("{method: monte_carlo, samples: 50}"), "monte_carlo, samples: 50}",
              "estimator.region_mass.method",
              "the monte_carlo region-mass estimator is not supported");
  ExpectError(planner("{method: monte_carlo}"), "monte_carlo", "planner.region_mass.method",
              "the planners need a deterministic estimator");
  ExpectError(estimator("{method: exakt}"), "exakt", "estimator.region_mass.method",
              "unknown method 'exakt' (exact, fixed_samples, monte_carlo)");
  ExpectError(estimator("{samples: 50}"), "50}", "estimator.region_mass.samples",
              "used by method fixed_samples or monte_carlo only, not exact");
  ExpectError(estimator("{method: monte_carlo, seed: 4}"), "4}", "estimator.region_mass.seed",
              "used by method fixed_samples only, not monte_carlo");
  ExpectError(estimator("{method: fixed_samples, samples: 0}"), "0}",
              "estimator.region_mass.samples", "must be >= 1");
  ExpectError(planner("{method: fixed_samples, samples: 20000}"), "20000",
              "planner.region_mass.samples", "at most 10000 supported");
  ExpectError(estimator("{method: fixed_samples, lattice_points: 64}"), "64}",
              "estimator.region_mass.lattice_points",
              "used by method exact only, not fixed_samples");
  ExpectError(planner("{lattice_points: 0.5}"), "0.5}", "planner.region_mass.lattice_points",
              "expected an integer");
  ExpectError(estimator("{method: exact, lattice: 9}"), "lattice:", "estimator.region_mass.lattice",
              "unknown key 'lattice'");
}

TEST(ScenarioFileTest, WallsAndLimitsErrors) {
  const std::string w = WalledText();
  ExpectError(Replace(w, "plant: {kind: hybrid}",
                      "plant: {kind: hybrid, walls: {lower: [-2, -2], upper: [15, -3]}}"),
              "[15, -3]", "plant.walls.upper", "upper[1] = -3 is not above lower[1] = -2");
  ExpectError(Replace(w, "plant: {kind: hybrid}",
                      "plant: {kind: hybrid}\nestimator: {limits: {lower: [6, -2]}}"),
              "[5, 5], covariance: 11.5", "start.belief.mean",
              "the belief mean [5, 5] is outside the estimator's limits");
  ExpectError(Replace(w, "plant: {kind: hybrid}",
                      "plant: {kind: hybrid}\nestimator: {limits: {lower: [.inf, -2]}}"),
              "{lower: [.inf", "estimator.limits", "upper[0] = .inf is not above lower[0] = .inf");
  ExpectError(Replace(w, "plant: {kind: hybrid}", "plant: {kind: hybrid}\nestimator: {limit: 1}"),
              "limit:", "estimator.limit",
              "unknown key 'limit' (expected one of: kind, limits, region_mass, modes)");
  // Without a default mode, walls that let the plant leave the domain are refused.
  const std::string two_modes = R"(dimensions: {states: 1, inputs: 1, outputs: 1}
domain: {lower: [0], upper: [10]}
modes:
  - {name: a, W: 1, region: {box: {upper: [5]}}}
  - {name: b, W: 1, region: {box: {lower: [5]}}}
plant: {kind: hybrid, walls: {lower: [-1], upper: [10]}}
start: {belief: {mean: [1], covariance: 1}, true_state: [1]}
goal: {point: [8], mode: b}
planner: {Q: 1, R: 1}
)";
  ExpectError(two_modes, "{lower: [-1]", "plant.walls", "the walls reach outside the domain");
  EXPECT_NO_THROW(ParseScenario(Replace(two_modes, "[-1]", "[0]"), "test.yaml"));
}

// Load, write, load: the same scenario, for every shipped file; and the written text is a fixed
// point of the writer.
TEST(ScenarioFileTest, RoundTrip) {
  for (const std::string& name : BuiltInScenarioNames()) {
    SCOPED_TRACE(name);
    const Scenario first = MakeScenario(name);
    const std::string text = WriteScenario(first);
    const Scenario second = ParseScenario(text, name + ".written.yaml");
    EXPECT_EQ(FirstDifference(first, second), "");
    EXPECT_EQ(WriteScenario(second), text);
  }
}

// Every field beyond version 1's first form: a mixture start with given mode probabilities, a
// drawn true start, the plant's walls, the estimator's limits and both region-mass estimators.
const char* kEveryNewField = R"(dimensions: {states: 2, inputs: 2, outputs: 2}
domain: {lower: [-2, -2], upper: [15, 15]}
modes:
  - name: free
    W: 15
  - name: wall_left
    W: [0.01, 15]
    region: {box: {lower: [-.inf, -.inf], upper: [-1.9, .inf]}}
  - name: goal
    W: 15
    region: {box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}
plant:
  kind: hybrid
  walls: {lower: [-1, -.inf], upper: [14, 14]}
estimator:
  kind: gpb1
  limits: {lower: [-3, -3]}
  region_mass: {method: monte_carlo, samples: 250}
start:
  belief:
    components:
      - {weight: 0.3, mean: [5, 5], covariance: [[2, 0.5], [0.5, 1]]}
      - {weight: 0.7, mean: [8, 1.5], covariance: 0.1}
    mode_probabilities: {free: 0.9, wall_left: 0.1}
  true_state: drawn
goal: {point: [0, 0], mode: goal}
planner:
  Q: 0.5
  R: 10
  region_mass: {method: fixed_samples, samples: 40, seed: 9}
)";

// check's summary states the goal tolerance and the control bounds (issue 26, point 10).
TEST(ScenarioFileTest, SummaryShowsTheToleranceAndTheControlBounds) {
  const std::string corridor = ScenarioSummary(MakeScenario("corridor"));
  EXPECT_NE(corridor.find("success within 0.3 of the goal"), std::string::npos) << corridor;
  EXPECT_NE(corridor.find("controls: [-1.5, -1.5] to [1.5, 1.5]\n"), std::string::npos) << corridor;
  const std::string walled = ScenarioSummary(MakeScenario("walled"));
  EXPECT_NE(walled.find("controls: unbounded\n"), std::string::npos) << walled;
}

TEST(ScenarioFileTest, RoundTripOfEveryNewField) {
  const Scenario first = ParseScenario(kEveryNewField, "every.yaml");
  const std::string summary = ScenarioSummary(first);
  for (const char* part :
       {"(a mixture of 2)", "(mode probabilities given)", "true start drawn per run",
        "plant walls [-1, -.inf] to [14, 14]; estimator limits [-3, -3] to [.inf, .inf]",
        "region masses: planner fixed_samples (40), estimator monte_carlo (250)"}) {
    EXPECT_NE(summary.find(part), std::string::npos) << part << " not in\n" << summary;
  }
  EXPECT_EQ(first.belief_components.size(), 2u);
  EXPECT_TRUE(first.draw_true_start);
  EXPECT_EQ(first.start_mode_probabilities, Eigen::Vector3d(0.9, 0.1, 0));
  EXPECT_EQ(first.estimator_region_mass.estimator, MassEstimator::kMonteCarlo);
  EXPECT_EQ(first.estimator_region_mass.num_samples, 250);
  EXPECT_EQ(first.planner_region_mass.base_seed, 9u);
  EXPECT_EQ(first.plant_lower(0), -1);
  EXPECT_TRUE(std::isinf(first.plant_lower(1)));
  EXPECT_TRUE(std::isinf(first.estimator_upper(0)));
  const std::string text = WriteScenario(first);
  const Scenario second = ParseScenario(text, "every.written.yaml");
  EXPECT_EQ(FirstDifference(first, second), "");
  EXPECT_EQ(WriteScenario(second), text);
  for (const char* line :
       {"  true_state: drawn\n", "    mode_probabilities: {free: 0.9, wall_left: 0.1}\n",
        "  region_mass: {method: monte_carlo, samples: 250}\n",
        "  region_mass: {method: fixed_samples, samples: 40, seed: 9}\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
}

// The writer makes the documented defaults visible: a minimal file, written out, shows them.
TEST(ScenarioFileTest, WriterShowsTheDefaults) {
  const std::string minimal = R"(dimensions: {states: 1, inputs: 1, outputs: 1}
domain: {lower: [0], upper: [10]}
modes:
  - name: free
    W: 2
  - name: goal
    region: {box: {lower: [4], upper: [6]}}
    W: 2
start: {belief: {mean: [1], covariance: 1}, true_state: [1]}
goal: {point: [5], mode: goal}
planner: {Q: 1, R: 1}
)";
  const Scenario s = ParseScenario(minimal, "dir/minimal.yaml");
  EXPECT_EQ(s.name, "minimal");
  const std::string text = WriteScenario(s);
  for (const char* line :
       {"    A: 1\n", "    c: [0]\n", "    V: 0\n", "  horizon: 20\n", "  segments: 5\n",
        "  Q_T: 10000\n", "  Lambda: 1e+07\n", "  max_steps: 200\n", "  radius: 0.2\n",
        "  max_candidates: 128\n", "    confidence_covariance: 1\n", "    tie_break_point: [5]\n",
        "  epsilon: 1e-06\n", "    mode_probabilities: derived\n",
        "  region_mass: {method: exact, lattice_points: 4096}\n", "  walls:\n    lower: [0]\n",
        "  limits:\n    lower: [0]\n    upper: [10]\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
  EXPECT_EQ(s.plant_model.mode(1).W, s.model.mode(1).W);
}

}  // namespace
}  // namespace hpomdp
