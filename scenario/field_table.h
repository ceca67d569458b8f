#pragma once

/// @file
/// FieldTable: the fields of a YAML file format declared once. The reader (the keys a map accepts,
/// what an absent key means, every value's checks), the writer, the comparison of two values and
/// the documentation's field list all come from one table (docs/scenario-format.md lists the
/// rows of the scenario's; a test checks that the page and the table agree).

#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/scenario/yaml_field.h"

namespace hpomdp {

/// The table of a format read into a `Reading` (the value under construction and whatever the
/// reader needs beside it, e.g. sizes read earlier) and written and compared from a `T`. A field
/// is a leaf (one value: read, write, same) or a section (a map of further fields).
template <class T, class Reading = T>
class FieldTable {
 public:
  using Value = T;
  using ReadingType = Reading;

  struct Field {
    /// The key in its map.
    std::string key{};
    /// One line for the docs: what the value is.
    std::string meaning{};
    /// What an absent key means (the docs' default column); "required" for a key that must be
    /// given.
    std::string default_text{};
    /// A YAML value the field accepts that differs from the shipped scenarios' value (or a
    /// derived default), so that a test can set it and see it read, written and compared; empty
    /// when no value of its own can be set without others (the test then skips it).
    std::string example{};

    /// A leaf: reads `value` (null when the key is absent) of the map `map` (null when the
    /// section is absent) into *reading, checks it, and throws YamlFileError at the value (or
    /// at the map for a missing key).
    std::function<void(const YamlField* value, const YamlField* map, Reading*)> read{};
    /// A leaf: writes the value (its key is written by the table).
    std::function<void(const T&, YAML::Emitter*)> write{};
    /// A leaf: true when the value is the same in both.
    std::function<bool(const T&, const T&)> same{};
    /// Whether the key is written at all (an optional key holding nothing); null: always.
    std::function<bool(const T&)> written{};

    /// A section: its fields, in the order they are read, written and documented.
    std::vector<Field> fields{};
    /// A section: absent is an error at the map that lacks it.
    bool required = false;
    /// A section: written as a flow map ({a: 1, b: 2}).
    bool flow = false;
    /// A section: checks across its fields, after they are read (`map` null when absent).
    std::function<void(const YamlField* map, Reading*)> check{};

    bool is_section() const { return !read; }
  };

  /// One field with its path ("planner.horizon"), in table order.
  struct Row {
    std::string path;
    const Field* field;
  };

  explicit FieldTable(std::vector<Field> fields) : fields_(std::move(fields)) {}

  const std::vector<Field>& fields() const { return fields_; }

  /// Reads the map `map` (null: absent) into *reading: its keys must be the table's (or in
  /// `also_allowed`, keys its caller reads), then every field in table order.
  void Read(const YamlField* map, Reading* reading,
            const std::vector<std::string>& also_allowed = {}) const {
    ReadFields(fields_, map, reading, also_allowed);
  }

  /// Writes the fields of `value` into the map being emitted (the caller opens and closes it).
  void Write(const T& value, YAML::Emitter* out) const { WriteFields(fields_, value, out); }

  /// The path of the first field that differs between a and b, or "" when every field is the same.
  std::string FirstDifference(const T& a, const T& b) const {
    for (const Row& row : Rows()) {
      if (!row.field->is_section() && !row.field->same(a, b)) return row.path;
    }
    return "";
  }

  /// Every field, sections before their fields, in table order.
  std::vector<Row> Rows() const {
    std::vector<Row> rows;
    AddRows(fields_, "", &rows);
    return rows;
  }

  /// The keys of a list of fields, in order.
  static std::vector<std::string> Keys(const std::vector<Field>& fields) {
    std::vector<std::string> keys;
    for (const Field& f : fields) keys.push_back(f.key);
    return keys;
  }

 private:
  static void ReadFields(const std::vector<Field>& fields, const YamlField* map, Reading* reading,
                         const std::vector<std::string>& also_allowed = {}) {
    if (map != nullptr) {
      std::vector<std::string> keys = also_allowed;
      for (const Field& f : fields) keys.push_back(f.key);
      map->ExpectKeys(keys);
    }
    for (const Field& f : fields) {
      std::optional<YamlField> value;
      if (map != nullptr) value = map->Find(f.key);
      if (!f.is_section()) {
        f.read(value ? &*value : nullptr, map, reading);
        continue;
      }
      if (f.required && !value && map != nullptr) map->Get(f.key);  // "missing required key"
      ReadFields(f.fields, value ? &*value : nullptr, reading);
      if (f.check) f.check(value ? &*value : nullptr, reading);
    }
  }

  static void WriteFields(const std::vector<Field>& fields, const T& value, YAML::Emitter* out) {
    for (const Field& f : fields) {
      if (f.written && !f.written(value)) continue;
      *out << YAML::Key << f.key << YAML::Value;
      if (!f.is_section()) {
        f.write(value, out);
        continue;
      }
      if (f.flow) *out << YAML::Flow;
      *out << YAML::BeginMap;
      WriteFields(f.fields, value, out);
      *out << YAML::EndMap;
    }
  }

  static void AddRows(const std::vector<Field>& fields, const std::string& prefix,
                      std::vector<Row>* rows) {
    for (const Field& f : fields) {
      const std::string path = prefix.empty() ? f.key : prefix + "." + f.key;
      rows->push_back({path, &f});
      if (f.is_section()) AddRows(f.fields, path, rows);
    }
  }

  std::vector<Field> fields_;
};

}  // namespace hpomdp
