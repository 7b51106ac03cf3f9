#include "marionette/groot2/bt_json.h"

#include <Eigen/Core>

#include <vector>

namespace marionette::groot2 {
namespace {

template <typename T>
bool TryArray(const bt::Value& v, nlohmann::json& out) {
  if (const auto* p = v.ObjectPtr<std::vector<T>>()) {
    out = nlohmann::json::array();
    for (const auto& x : *p) out.push_back(static_cast<T>(x));
    return true;
  }
  return false;
}

template <typename Vector>
bool TryEigen(const bt::Value& v, nlohmann::json& out) {
  if (const auto* p = v.ObjectPtr<Vector>()) {
    out = nlohmann::json::array();
    for (Eigen::Index i = 0; i < p->size(); ++i) out.push_back((*p)[i]);
    return true;
  }
  return false;
}

}  // namespace

nlohmann::json ValueToJson(const bt::Value& value) {
  switch (value.kind()) {
    case bt::Value::Kind::kEmpty: return nullptr;
    case bt::Value::Kind::kInt:
      if (value.IsType<bool>()) return value.int_value() != 0;
      if (value.IsType<bt::NodeStatus>()) return bt::ToString(static_cast<bt::NodeStatus>(value.int_value()));
      return value.int_value();
    case bt::Value::Kind::kUInt: return value.uint_value();
    case bt::Value::Kind::kDouble: return value.double_value();
    case bt::Value::Kind::kString: return value.string_value();
    case bt::Value::Kind::kObject: break;
  }
  nlohmann::json out;
  if (TryArray<double>(value, out) || TryArray<int>(value, out) || TryArray<std::string>(value, out) ||
      TryArray<bool>(value, out) || TryEigen<Eigen::VectorXd>(value, out) || TryEigen<Eigen::Vector2d>(value, out) ||
      TryEigen<Eigen::Vector3d>(value, out) || TryEigen<Eigen::Vector4d>(value, out))
    return out;
  return "<" + bt::DemangledTypeName(value.type()) + ">";
}

nlohmann::json BlackboardToJson(const bt::Blackboard& blackboard) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, entry] : blackboard.entries()) out[key] = ValueToJson(entry->value);
  return out;
}

}  // namespace marionette::groot2
