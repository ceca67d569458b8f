#pragma once

/// @file
/// Leaves of a FieldTable made from the member they hold: `get` is a generic lambda returning a
/// reference to the member (`[](auto& s) -> auto& { return s.goal_radius; }`), so that one
/// declaration serves the reader (on the Reading), the writer and the comparison (on the T). An
/// absent key keeps the member's value (the struct's default, or what an earlier field derived).

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hpomdp/scenario/field_readers.h"
#include "hpomdp/scenario/field_table.h"

namespace hpomdp {

/// What a leaf's key, meaning, default and example are (FieldTable::Field). An empty default_text
/// of NumberField or IntegerField is the member's value in a default-constructed T: the default is
/// written once, in the struct.
struct FieldDoc {
  std::string key, meaning, default_text, example;
};

/// A number read by `read` (ReadPositive, ReadNonNegative, or any double(const YamlField&)), in the
/// table `Table` (a FieldTable).
template <class Table, class Get, class Read>
typename Table::Field NumberField(FieldDoc doc, Get get, Read read) {
  using T = typename Table::Value;
  using Reading = typename Table::ReadingType;
  const T defaults{};
  return {.key = std::move(doc.key),
          .meaning = std::move(doc.meaning),
          .default_text = doc.default_text.empty() ? FormatNumber(get(defaults)) : doc.default_text,
          .example = std::move(doc.example),
          .read =
              [get, read](const YamlField* v, const YamlField*, Reading* r) {
                if (v) get(*r) = read(*v);
              },
          .write = [get](const T& t, YAML::Emitter* out) { WriteNumber(out, get(t)); },
          .same = [get](const T& a, const T& b) { return SameValue(get(a), get(b)); }};
}

/// An integer of at least `least` and at most `most` (a limit of scenario_limits.h when given).
template <class Table, class Get>
typename Table::Field IntegerField(FieldDoc doc, Get get, int least,
                                   int most = std::numeric_limits<int>::max()) {
  using T = typename Table::Value;
  using Reading = typename Table::ReadingType;
  const T defaults{};
  return {
      .key = std::move(doc.key),
      .meaning = std::move(doc.meaning),
      .default_text = doc.default_text.empty() ? std::to_string(get(defaults)) : doc.default_text,
      .example = std::move(doc.example),
      .read =
          [get, least, most](const YamlField* v, const YamlField*, Reading* r) {
            if (v) get(*r) = ReadIntWithin(*v, least, most);
          },
      .write = [get](const T& t, YAML::Emitter* out) { *out << get(t); },
      .same = [get](const T& a, const T& b) { return get(a) == get(b); }};
}

/// A section of `fields`; absent, it is an error when `required`, else its fields' defaults.
/// `check` runs after its fields are read (with a null map when the section is absent).
template <class Table>
typename Table::Field SectionField(
    std::string key, std::string meaning, std::vector<typename Table::Field> fields, bool required,
    std::function<void(const YamlField*, typename Table::ReadingType*)> check = {}) {
  return {.key = std::move(key),
          .meaning = std::move(meaning),
          .default_text = required ? "required" : "defaults below",
          .fields = std::move(fields),
          .required = required,
          .check = std::move(check)};
}

/// A required leaf's value: `value`, or an error at `map` naming the missing key.
inline const YamlField& RequiredValue(const YamlField* value, const YamlField* map,
                                      const std::string& key) {
  if (value == nullptr) {
    if (map == nullptr) throw std::logic_error("RequiredValue: '" + key + "' has no map");
    map->Get(key);  // throws "missing required key"
  }
  return *value;
}

}  // namespace hpomdp
