// The table of the scenario format's fields (scenario/scenario_fields.h): every field is read,
// written and compared (set one field of a written file to another value: the comparison names
// that field, and the round trip keeps it), every field has its three functions, and
// docs/scenario-format.md lists exactly the table's keys with its defaults.
#include "hpomdp/scenario/scenario_fields.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "hpomdp/scenario/built_in_scenarios.h"
#include "hpomdp/scenario/insertion_plant_format.h"
#include "hpomdp/scenario/mode_fields.h"
#include "hpomdp/scenario/plant_fields.h"
#include "hpomdp/scenario/scenario_file.h"
#include "hpomdp/scenario/scenario_writer.h"

namespace hpomdp {
namespace {

// The node at `path` ("planner.horizon", "modes.1.A") of `root`, created if absent.
YAML::Node At(YAML::Node root, const std::string& path) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!key.empty() && std::isdigit(static_cast<unsigned char>(key[0]))) {
      node.reset(node[std::stoi(key)]);
    } else {
      node.reset(node[key]);
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

// `scenario` written, with the value at `path` replaced by the YAML `value`, read back.
Scenario WithValue(const Scenario& scenario, const std::string& path, const std::string& value) {
  YAML::Node root = YAML::Load(WriteScenario(scenario));
  At(root, path) = YAML::Load(value);
  YAML::Emitter out;
  out << root;
  return ParseScenario(out.c_str(), "changed.yaml");
}

// One field set to its example: the comparison finds it (the first difference is the field, or in
// the section), and writing and reading the changed scenario keeps every field.
void ExpectReadWrittenAndCompared(const Scenario& base, const std::string& path,
                                  const std::string& example, const std::string& difference) {
  SCOPED_TRACE(path + " = " + example);
  const Scenario changed = WithValue(base, path, example);
  EXPECT_EQ(FirstDifference(base, changed).rfind(difference, 0), 0u)
      << "first difference: '" << FirstDifference(base, changed) << "'";
  const std::string text = WriteScenario(changed);
  const Scenario again = ParseScenario(text, "again.yaml");
  EXPECT_EQ(FirstDifference(changed, again), "");
  EXPECT_EQ(WriteScenario(again), text);
}

TEST(ScenarioFieldsTest, EveryFieldWithAnExampleIsReadWrittenAndCompared) {
  const Scenario walled = MakeScenario("walled");
  int tested = 0;
  for (const auto& row : ScenarioFields().Rows()) {
    if (row.field->example.empty()) continue;
    ExpectReadWrittenAndCompared(walled, row.path, row.field->example, row.path);
    ++tested;
  }
  for (const auto& row : HybridPlantFields().Rows()) {
    if (row.field->example.empty()) continue;
    ExpectReadWrittenAndCompared(walled, "plant." + row.path, row.field->example, "plant");
    ++tested;
  }
  const Scenario insertion = MakeScenario("insertion");
  for (const auto& row : InsertionPlantFormat()->fields().Rows()) {
    ExpectReadWrittenAndCompared(insertion, "plant." + row.path, row.field->example, "plant");
    ++tested;
  }
  EXPECT_GE(tested, 60);
}

// The fields of a mode (modes[i], and the differences of the plant's and the estimator's modes),
// on walled's wall_left: each is found by the mode table's own comparison.
TEST(ScenarioFieldsTest, EveryFieldOfAModeIsReadWrittenAndCompared) {
  const Scenario walled = MakeScenario("walled");
  const int q = walled.model.FindMode("wall_left");
  for (const auto& row : PlanningModeFields().Rows()) {
    if (row.field->example.empty()) continue;
    ExpectReadWrittenAndCompared(walled, "modes." + std::to_string(q) + "." + row.path,
                                 row.field->example, "modes");
    const Scenario changed =
        WithValue(walled, "modes." + std::to_string(q) + "." + row.path, row.field->example);
    EXPECT_EQ(
        PlanningModeFields().FirstDifference({&walled.model.mode(q)}, {&changed.model.mode(q)}),
        row.path);
  }
  for (const char* section : {"plant", "estimator"}) {
    for (const auto& row : ModeDifferenceFields().Rows()) {
      const std::string path = std::string(section) + ".modes.wall_left." + row.path;
      ExpectReadWrittenAndCompared(walled, path, row.field->example, std::string(section));
      const Scenario changed = WithValue(walled, path, row.field->example);
      const HybridModel& model =
          std::string(section) == "plant" ? changed.plant_model : changed.estimator_model;
      EXPECT_EQ(ModeDifferenceFields().FirstDifference({&walled.model.mode(q)}, {&model.mode(q)}),
                row.path);
    }
  }
}

// A field without its reader, writer or comparison is a mistake the table cannot make silently;
// the fields without an example are the ones whose value cannot change alone.
TEST(ScenarioFieldsTest, EveryFieldHasItsFunctionsAndTheExamplesAreAllButAKnownFew) {
  std::set<std::string> without_example;
  auto check = [&](const auto& rows, const std::string& prefix) {
    for (const auto& row : rows) {
      SCOPED_TRACE(prefix + row.path);
      if (row.field->is_section()) {
        EXPECT_FALSE(row.field->fields.empty());
        continue;
      }
      EXPECT_TRUE(row.field->write && row.field->same) << "a leaf needs write and same";
      EXPECT_FALSE(row.field->meaning.empty());
      EXPECT_FALSE(row.field->default_text.empty());
      if (row.field->example.empty()) without_example.insert(prefix + row.path);
    }
  };
  check(ScenarioFields().Rows(), "");
  check(HybridPlantFields().Rows(), "plant.");
  check(PlanningModeFields().Rows(), "modes[i].");
  check(ModeDifferenceFields().Rows(), "<mode>.");
  check(InsertionPlantFormat()->fields().Rows(), "plant(insertion).");
  // Fixed (version), a name other fields refer to (goal.mode, a mode's name), one kind registered
  // (the estimator's, the plant's), sizes every matrix depends on (dimensions), the modes as a
  // whole (their fields are changed one by one above), and the options that a method or a partner
  // key must come with (set through their section's example).
  EXPECT_EQ(without_example, (std::set<std::string>{
                                 "version", "dimensions", "modes", "plant", "estimator.kind",
                                 "estimator.region_mass.method", "estimator.region_mass.samples",
                                 "estimator.region_mass.seed", "goal.mode",
                                 "planner.region_mass.method", "planner.region_mass.samples",
                                 "planner.region_mass.seed", "hierarchical.mode_goals.lower",
                                 "hierarchical.mode_goals.upper", "plant.kind", "modes[i].name"}));
}

// `text` without backticks and surrounding blanks (a default's code font).
std::string Plain(const std::string& text) {
  std::string plain;
  for (char c : text) {
    if (c != '`') plain += c;
  }
  const std::size_t first = plain.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return plain.substr(first, plain.find_last_not_of(' ') - first + 1);
}

// The rows of the tables of docs/scenario-format.md: under each heading, the backticked first
// cell and the last cell (without code font) of every row.
std::map<std::string, std::vector<std::pair<std::string, std::string>>> DocumentedFields() {
  std::ifstream in(HPOMDP_SCENARIO_FORMAT_DOC);
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> tables;
  std::string heading;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#", 0) == 0) {
      heading = line.substr(line.find(' ') + 1);
      continue;
    }
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t end = line.find('`', 3);
    const std::size_t last = line.rfind('|', line.size() - 2);
    tables[heading].emplace_back(line.substr(3, end - 3),
                                 Plain(line.substr(last + 1, line.size() - last - 2)));
  }
  return tables;
}

template <class Fields>
std::vector<std::pair<std::string, std::string>> KeysAndDefaults(const Fields& fields) {
  std::vector<std::pair<std::string, std::string>> rows;
  for (const auto& f : fields) rows.emplace_back(f.key, Plain(f.default_text));
  return rows;
}

template <class Fields>
const auto& SectionFields(const Fields& fields, const std::string& key) {
  for (const auto& f : fields) {
    if (f.key == key) return f.fields;
  }
  throw std::logic_error("no section " + key);
}

TEST(ScenarioFieldsTest, TheDocsListEveryFieldWithItsDefault) {
  const auto docs = DocumentedFields();
  const auto& top = ScenarioFields().fields();
  const auto& hierarchical = SectionFields(top, "hierarchical");
  const std::map<std::string, std::vector<std::pair<std::string, std::string>>> expected = {
      {"Top level", KeysAndDefaults(top)},
      {"`modes[i]`", KeysAndDefaults(PlanningModeFields().fields())},
      {"`plant`", KeysAndDefaults(HybridPlantFields().fields())},
      {"`estimator`", KeysAndDefaults(SectionFields(top, "estimator"))},
      {"`region_mass` (in `estimator` and in `planner`)",
       KeysAndDefaults(SectionFields(SectionFields(top, "planner"), "region_mass"))},
      {"`start`", KeysAndDefaults(SectionFields(top, "start"))},
      {"`goal`", KeysAndDefaults(SectionFields(top, "goal"))},
      {"`planner`", KeysAndDefaults(SectionFields(top, "planner"))},
      {"`hierarchical`", KeysAndDefaults(hierarchical)},
      {"`hierarchical.mode_goals`", KeysAndDefaults(SectionFields(hierarchical, "mode_goals"))},
      {"`plant` of kind `insertion`", KeysAndDefaults(InsertionPlantFormat()->fields().fields())},
  };
  for (const auto& [heading, rows] : expected) {
    SCOPED_TRACE(heading);
    ASSERT_TRUE(docs.count(heading)) << "no table under the heading '" << heading << "'";
    EXPECT_EQ(docs.at(heading), rows);
  }
}

}  // namespace
}  // namespace hpomdp
