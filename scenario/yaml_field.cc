#include "hpomdp/scenario/yaml_field.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace hpomdp {

namespace {

std::string Position(const std::string& file, int line, int column) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// `text` for a message: a control character (a NUL would end the printed line) as \xNN.
std::string Printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else {
      constexpr char kHex[] = "0123456789ABCDEF";
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    }
  }
  return out;
}

// What a node is, for messages ("got a map").
std::string Describe(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsNull()) return "nothing";
  const std::string& s = node.Scalar();
  return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'";
}

// How ParseNumber failed.
enum class NumberText { kNumber, kNotANumber, kOutOfRange };

// YAML 1.2 core schema numbers: decimal, exponent, .inf/-.inf/.nan (any case of the letters). A
// number beyond a double's range (1e400) is kOutOfRange, not infinity.
NumberText ParseNumber(std::string s, double* value) {
  if (s.empty()) return NumberText::kNotANumber;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.erase(0, 1);
  }
  if (s == ".inf" || s == ".Inf" || s == ".INF") {
    *value = negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    return NumberText::kNumber;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    *value = std::numeric_limits<double>::quiet_NaN();
    return NumberText::kNumber;
  }
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.')) {
    return NumberText::kNotANumber;
  }
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), *value);
  if (end != s.data() + s.size()) return NumberText::kNotANumber;
  if (error == std::errc::result_out_of_range) {
    // from_chars leaves a tiny number (1e-400) out of range too: that one is 0.
    const std::size_t exponent = s.find_first_of("eE");
    if (exponent == std::string::npos || s.find('-', exponent) == std::string::npos) {
      return NumberText::kOutOfRange;
    }
    *value = 0;
  } else if (error != std::errc()) {
    return NumberText::kNotANumber;
  }
  if (negative) *value = -*value;
  return NumberText::kNumber;
}

}  // namespace

YamlFileError::YamlFileError(const std::string& file, int line, int column,
                             const std::string& field, const std::string& reason)
    : std::invalid_argument(Printable(Position(file, line, column) + ": " +
                                      (field.empty() ? "" : field + ": ") + reason)),
      file_(file),
      line_(line),
      column_(column),
      field_(Printable(field)),
      reason_(Printable(reason)) {}

YamlField::YamlField(YAML::Node node, YAML::Mark mark, std::string path,
                     std::shared_ptr<const std::string> file)
    : node_(std::move(node)), mark_(mark), path_(std::move(path)), file_(std::move(file)) {}

YamlField YamlField::Parse(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line < 0 ? 1 : e.mark.line + 1;
    const int column = e.mark.column < 0 ? 1 : e.mark.column + 1;
    throw YamlFileError(file, line, column, "", "YAML syntax: " + e.msg);
  }
  YAML::Mark mark = root.Mark();
  if (mark.line < 0) mark = YAML::Mark();
  return YamlField(root, mark, "", name);
}

YamlField YamlField::Child(YAML::Node node, YAML::Mark mark, std::string path) const {
  if (mark.line < 0) mark = mark_;
  return YamlField(std::move(node), mark, std::move(path), file_);
}

void YamlField::Fail(const std::string& reason) const {
  throw YamlFileError(*file_, line(), column(), path_, reason);
}

void YamlField::ExpectKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) Fail("expected a map, got " + Describe(node_));
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YamlField key = Child(it->first, it->first.Mark(), path_);
    if (!it->first.IsScalar()) key.Fail("a key must be a name, got " + Describe(it->first));
    const std::string& name = it->first.Scalar();
    const std::string where = path_.empty() ? name : path_ + "." + name;
    if (!seen.insert(name).second) {
      Child(it->first, it->first.Mark(), where).Fail("key given twice");
    }
    bool known = false;
    for (const auto& a : allowed) known = known || a == name;
    if (!known) {
      Child(it->first, it->first.Mark(), where)
          .Fail("unknown key '" + name + "' (expected one of: " + Join(allowed) + ")");
    }
  }
}

std::optional<YamlField> YamlField::Find(const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a map, got " + Describe(node_));
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return Child(it->second, it->second.Mark(), path_.empty() ? key : path_ + "." + key);
    }
  }
  return std::nullopt;
}

bool YamlField::Has(const std::string& key) const { return Find(key).has_value(); }

YamlField YamlField::Get(const std::string& key) const {
  auto field = Find(key);
  if (!field) Fail("missing required key '" + key + "'");
  return *field;
}

std::vector<std::string> YamlField::Keys() const {
  if (!node_.IsMap()) Fail("expected a map, got " + Describe(node_));
  std::vector<std::string> keys;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar()) keys.push_back(it->first.Scalar());
  }
  return keys;
}

int YamlField::Size() const {
  if (!node_.IsSequence()) Fail("expected a list, got " + Describe(node_));
  return static_cast<int>(node_.size());
}

YamlField YamlField::Item(int i) const {
  if (i < 0 || i >= Size()) Fail("no item " + std::to_string(i));
  const YAML::Node item = node_[static_cast<std::size_t>(i)];
  return Child(item, item.Mark(), path_ + "[" + std::to_string(i) + "]");
}

double YamlField::NumberOrFail(const std::string& what, bool allow_infinite) const {
  if (!node_.IsScalar()) Fail("expected " + what + ", got " + Describe(node_));
  double value = 0;
  const NumberText parsed = ParseNumber(node_.Scalar(), &value);
  if (parsed == NumberText::kOutOfRange) {
    Fail("expected " + what + ", got " + Describe(node_) +
         ", beyond a double's range (magnitude at most 1.8e308)");
  }
  if (parsed == NumberText::kNotANumber) Fail("expected " + what + ", got " + Describe(node_));
  // A quoted scalar is text in YAML ("10" is not 10); yaml-cpp tags it "!".
  if (node_.Tag() == "!") {
    Fail("expected " + what + ", got the quoted text " + Describe(node_) +
         " (a number is written without quotes)");
  }
  if (std::isnan(value)) Fail("expected " + what + ", got NaN");
  if (std::isinf(value) && !allow_infinite) Fail("expected a finite number, got " + node_.Scalar());
  return value;
}

double YamlField::Double(bool allow_infinite) const {
  return NumberOrFail("a number", allow_infinite);
}

int YamlField::Int() const {
  const double value = NumberOrFail("an integer", false);
  if (value != std::floor(value)) Fail("expected an integer, got " + node_.Scalar());
  if (std::abs(value) > std::numeric_limits<int>::max()) {
    Fail("expected an integer from -" + std::to_string(std::numeric_limits<int>::max()) + " to " +
         std::to_string(std::numeric_limits<int>::max()) + ", got " + node_.Scalar() +
         " (out of range)");
  }
  return static_cast<int>(value);
}

bool YamlField::Bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  Fail("expected true or false, got " + Describe(node_));
}

std::string YamlField::String() const {
  if (!node_.IsScalar()) Fail("expected a text, got " + Describe(node_));
  return node_.Scalar();
}

Eigen::VectorXd YamlField::Vector(int n, bool allow_infinite) const {
  const std::string what = "a list of " + std::to_string(n) + " numbers";
  if (node_.IsScalar()) return Eigen::VectorXd::Constant(n, NumberOrFail(what, allow_infinite));
  if (!node_.IsSequence()) Fail("expected " + what + ", got " + Describe(node_));
  if (Size() != n) Fail("expected " + what + ", got " + std::to_string(Size()));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = Item(i).NumberOrFail("a number", allow_infinite);
  return v;
}

Eigen::MatrixXd YamlField::Matrix(int rows, int cols) const {
  const std::string what = "a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
  const bool square = rows == cols;
  if (node_.IsScalar()) {
    if (!square) Fail("expected " + what + " (a single number is only for a square matrix)");
    return NumberOrFail("a number", false) * Eigen::MatrixXd::Identity(rows, cols);
  }
  if (!node_.IsSequence()) Fail("expected " + what + ", got " + Describe(node_));
  const bool nested = Size() > 0 && node_[0].IsSequence();
  if (!nested) {
    if (!square) Fail("expected " + what + " as a list of " + std::to_string(rows) + " rows");
    if (Size() != rows) {
      Fail("expected " + what + " (or its diagonal of " + std::to_string(rows) + "), got " +
           std::to_string(Size()) + " numbers");
    }
    return Vector(rows).asDiagonal();
  }
  if (Size() != rows) Fail("expected " + what + ", got " + std::to_string(Size()) + " rows");
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i) {
    const YamlField row = Item(i);
    if (!row.is_sequence() || row.Size() != cols) {
      row.Fail("expected a row of " + std::to_string(cols) + " numbers, got " +
               Describe(row.node_));
    }
    for (int j = 0; j < cols; ++j) M(i, j) = row.Item(j).NumberOrFail("a number", false);
  }
  return M;
}

std::string FormatNumber(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (std::isnan(value)) return ".nan";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatVector(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + FormatNumber(v(i));
  return out + "]";
}

}  // namespace hpomdp
