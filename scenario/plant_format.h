#pragma once

/// @file
/// The file part of a kind of true plant: the fields a scenario file's `plant: {kind: <name>, ...}`
/// has for it, read into the kind's own config (a value type), written and compared. The blocks
/// the kind builds from its config are its PlantKind (diagrams/plant_kind.h), which names this
/// format; the two are one kind, split where the file format ends, as Drake keeps a system's
/// serializable config apart from the function that adds the system to a diagram.

#include <yaml-cpp/yaml.h>

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hpomdp/scenario/field_table.h"
#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// The fields of one plant kind. Kind `hybrid` (the planning model, walls and mode differences:
/// plant_fields.h) is the scenario's own and has no PlantFormat.
class PlantFormat {
 public:
  virtual ~PlantFormat() = default;

  /// The kind's name, as `plant.kind` gives it.
  virtual const std::string& kind() const = 0;
  /// One line for `hpomdp check` and the docs.
  virtual const std::string& description() const = 0;
  /// Reads the kind's fields of the plant section `plant` (its keys: `kind` and the kind's own)
  /// into the kind's config; `scenario` holds what the file's earlier fields said (the dimensions,
  /// the model, the domain). Throws YamlFileError at the field.
  virtual std::any Read(const YamlField* plant, const ScenarioReading& scenario) const = 0;
  /// Writes the kind's own fields of `config` (the caller writes `kind`).
  virtual void Write(const std::any& config, YAML::Emitter* out) const = 0;
  /// The first of the kind's fields (a path under `plant`) that differs between two configs, or
  /// "" when none does.
  virtual std::string FirstDifference(const std::any& a, const std::any& b) const = 0;
  /// The kind's own fields, for the docs: key, meaning and default.
  virtual std::vector<std::pair<std::string, std::string>> Documented() const = 0;
};

/// A PlantFormat whose config `Config` is read, written and compared by a FieldTable. `check`
/// (optional) checks the plant section against the scenario read so far (e.g. its dimensions),
/// throwing YamlFileError at the section.
template <class Config>
class TablePlantFormat final : public PlantFormat {
 public:
  using Table = FieldTable<Config>;
  using Check = std::function<void(const YamlField& plant, const ScenarioReading& scenario)>;

  TablePlantFormat(std::string kind, std::string description, Table fields, Check check = {})
      : kind_(std::move(kind)),
        description_(std::move(description)),
        fields_(std::move(fields)),
        check_(std::move(check)) {}

  const std::string& kind() const override { return kind_; }
  const std::string& description() const override { return description_; }
  const Table& fields() const { return fields_; }

  std::any Read(const YamlField* plant, const ScenarioReading& scenario) const override {
    if (check_ && plant != nullptr) check_(*plant, scenario);
    Config config;
    fields_.Read(plant, &config, {"kind"});
    return config;
  }
  void Write(const std::any& config, YAML::Emitter* out) const override {
    fields_.Write(std::any_cast<const Config&>(config), out);
  }
  std::string FirstDifference(const std::any& a, const std::any& b) const override {
    return fields_.FirstDifference(std::any_cast<const Config&>(a),
                                   std::any_cast<const Config&>(b));
  }
  std::vector<std::pair<std::string, std::string>> Documented() const override {
    std::vector<std::pair<std::string, std::string>> rows;
    for (const auto& f : fields_.fields()) rows.emplace_back(f.key, f.default_text);
    return rows;
  }

 private:
  std::string kind_, description_;
  Table fields_;
  Check check_;
};

/// Every registered plant format: the built-in ones (insertion_plant_format.h) and those a program
/// registered, in registration order.
std::vector<std::shared_ptr<const PlantFormat>> PlantFormats();

/// The format of the plant kind `kind`, or null when none is registered (kind `hybrid` has none).
std::shared_ptr<const PlantFormat> FindPlantFormat(std::string_view kind);

/// Registers a program's own plant format, so that scenario files can name its kind (a
/// PlantKind's registration does it: diagrams/plant_kinds.h). Thread-safe; a program registers its
/// kinds before it reads the files that name them. Throws std::invalid_argument when the kind is
/// `hybrid` or already registered.
void RegisterPlantFormat(std::shared_ptr<const PlantFormat> format);

}  // namespace hpomdp
