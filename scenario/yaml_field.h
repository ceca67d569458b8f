#pragma once

/// @file
/// Typed reading of a YAML document (parsed by yaml-cpp) with positioned errors: every value is
/// read through a YamlField, which knows its file, line, column and field path, so a bad value is
/// reported as "walled.yaml:14:7: modes[2].W: expected a 2x2 matrix, got 3 rows".

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace hpomdp {

/// Bad input in a YAML file. what() is "file:line:column: field.path: reason" (line and column
/// 1-based; the field path is left out when the problem is the file itself).
class YamlFileError : public std::invalid_argument {
 public:
  YamlFileError(const std::string& file, int line, int column, const std::string& field,
                const std::string& reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_, column_;
  std::string field_, reason_;
};

/// One node of a parsed YAML document, with where it is (file, position, field path). Value type;
/// every accessor throws YamlFileError at this node's (or, for a missing key, its map's) position.
class YamlField {
 public:
  /// Parses `text` (the contents of `file`) and returns its root. Throws YamlFileError on a YAML
  /// syntax error, at the parser's position.
  static YamlField Parse(const std::string& text, const std::string& file);

  const std::string& path() const { return path_; }
  int line() const { return mark_.line + 1; }
  int column() const { return mark_.column + 1; }
  bool is_null() const { return node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }

  /// Throws YamlFileError at this field with `reason`.
  [[noreturn]] void Fail(const std::string& reason) const;

  // ---- maps ----
  /// Requires a map whose keys are all in `allowed` (an unknown or repeated key is an error at the
  /// key, listing the allowed ones).
  void ExpectKeys(const std::vector<std::string>& allowed) const;
  bool Has(const std::string& key) const;
  /// The value of `key`; a missing key is an error at this map.
  YamlField Get(const std::string& key) const;
  /// The value of `key`, or nullopt when the key is absent.
  std::optional<YamlField> Find(const std::string& key) const;
  /// The keys of a map, in file order.
  std::vector<std::string> Keys() const;

  // ---- sequences ----
  /// Requires a sequence; its length.
  int Size() const;
  YamlField Item(int i) const;

  // ---- scalars ----
  /// A finite number, or +-infinity when `allow_infinite` (YAML's .inf, -.inf).
  double Double(bool allow_infinite = false) const;
  int Int() const;
  bool Bool() const;
  std::string String() const;

  // ---- Eigen ----
  /// A vector of size n: a list of n numbers, or one number for all n entries.
  Eigen::VectorXd Vector(int n, bool allow_infinite = false) const;
  /// A rows x cols matrix: a list of rows (each a list of cols numbers); for a square matrix also a
  /// number s (s I) or a list of rows numbers (the diagonal).
  Eigen::MatrixXd Matrix(int rows, int cols) const;

 private:
  YamlField(YAML::Node node, YAML::Mark mark, std::string path,
            std::shared_ptr<const std::string> file);
  YamlField Child(YAML::Node node, YAML::Mark mark, std::string path) const;
  double NumberOrFail(const std::string& what, bool allow_infinite) const;

  YAML::Node node_;
  YAML::Mark mark_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
};

/// A number as YAML text, in the shortest form that reads back to the same double (std::to_chars);
/// infinities as .inf and -.inf.
std::string FormatNumber(double value);
/// A vector as a YAML flow list, e.g. "[3.5, 2]".
std::string FormatVector(const Eigen::VectorXd& v);

}  // namespace hpomdp
