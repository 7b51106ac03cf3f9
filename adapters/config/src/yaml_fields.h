#pragma once
// Reading validated fields from a YAML file with errors "FILE:LINE: field: problem" — shared by
// the configuration readers of this adapter (private header).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace marionette {

class YamlFields {
 public:
  explicit YamlFields(std::filesystem::path path) : path_(std::move(path)) {}
  const std::filesystem::path& path() const { return path_; }

  // The file's top-level mapping; throws for a missing file, malformed YAML or another root.
  YAML::Node LoadRoot() const {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_.string());
    } catch (const YAML::BadFile&) {
      throw std::invalid_argument(path_.string() + ": cannot open file");
    } catch (const YAML::ParserException& e) {
      throw std::invalid_argument(path_.string() + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
    }
    if (!root.IsMap()) throw std::invalid_argument(path_.string() + ": expected a YAML mapping at the top level");
    return root;
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw std::invalid_argument(path_.string() + ":" + std::to_string(line) + ": " + field + ": " + message);
  }

  YAML::Node Required(const YAML::Node& parent, const std::string& key, const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node) Fail(parent, field, "missing (expected a value for '" + key + "')");
    return node;
  }

  enum class Sign { kAny, kNonNegative, kPositive };

  double Number(const YAML::Node& node, const std::string& field, Sign sign = Sign::kAny) const {
    double v = 0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, field, "'" + Scalar(node) + "' is not a number");
    }
    if (!std::isfinite(v)) Fail(node, field, "must be finite");
    if (sign == Sign::kPositive && !(v > 0)) Fail(node, field, "is " + Scalar(node) + ", expected a number > 0");
    if (sign == Sign::kNonNegative && !(v >= 0)) Fail(node, field, "is " + Scalar(node) + ", expected a number >= 0");
    return v;
  }

  // A scalar text value; `non_empty` also rejects "".
  std::string String(const YAML::Node& node, const std::string& field, bool non_empty = false) const {
    if (!node.IsScalar() || (non_empty && node.Scalar().empty())) Fail(node, field, non_empty ? "expected a name" : "expected a text value");
    return node.Scalar();
  }

  Eigen::VectorXd Vector(const YAML::Node& node, const std::string& field, std::size_t size, Sign sign = Sign::kAny) const {
    if (!node.IsSequence() || node.size() != size)
      Fail(node, field, "expected a list of " + std::to_string(size) + " numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (std::size_t i = 0; i < size; ++i)
      v[static_cast<Eigen::Index>(i)] = Number(node[i], field + "[" + std::to_string(i) + "]", sign);
    return v;
  }

  // Visits every key of `node` (a mapping), failing on keys not in `known`.
  template <typename F>
  void Keys(const YAML::Node& node, const std::string& field, const std::string& known, F&& each) const {
    if (!node.IsMap()) Fail(node, field, "expected a mapping (" + known + ")");
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      if (!each(key, item.second)) Fail(item.first, field, "unknown key '" + key + "' (expected " + known + ")");
    }
  }
  static std::string Scalar(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : std::string("<non-scalar>"); }

 private:
  std::filesystem::path path_;
};

}  // namespace marionette
