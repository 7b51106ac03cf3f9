#include "marionette/core/bt/value.h"

#include <cxxabi.h>

#include <cstdlib>
#include <map>
#include <typeindex>

namespace marionette::bt {

const char* ToString(NodeStatus status) {
  switch (status) {
    case NodeStatus::kIdle: return "IDLE";
    case NodeStatus::kRunning: return "RUNNING";
    case NodeStatus::kSuccess: return "SUCCESS";
    case NodeStatus::kFailure: return "FAILURE";
    case NodeStatus::kSkipped: return "SKIPPED";
  }
  return "";
}

const char* ToString(NodeType type) {
  switch (type) {
    case NodeType::kAction: return "Action";
    case NodeType::kCondition: return "Condition";
    case NodeType::kControl: return "Control";
    case NodeType::kDecorator: return "Decorator";
    case NodeType::kSubTree: return "SubTree";
    case NodeType::kUndefined: break;
  }
  return "Undefined";
}

const char* ToString(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput: return "Input";
    case PortDirection::kOutput: return "Output";
    case PortDirection::kInOut: return "InOut";
  }
  return "InOut";
}

std::string DemangledTypeName(const std::type_info& type) {
  // The names BehaviorTree.CPP (and so Groot2) uses for the common types.
  static const std::map<std::type_index, const char*> kNames = {
      {typeid(std::string), "std::string"},
      {typeid(NodeStatus), "BT::NodeStatus"},
      {typeid(AnyTypeAllowed), "BT::AnyTypeAllowed"},
      {typeid(Value), "BT::Any"},
      {typeid(std::nullptr_t), "std::nullptr_t"},
      {typeid(std::vector<double>), "std::vector<double, std::allocator<double> >"},
      {typeid(std::vector<int>), "std::vector<int, std::allocator<int> >"},
      {typeid(std::vector<std::string>), "std::vector<std::string, std::allocator<std::string> >"},
  };
  if (const auto it = kNames.find(type); it != kNames.end()) return it->second;
  int status = 0;
  char* demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string out = (status == 0 && demangled != nullptr) ? demangled : type.name();
  std::free(demangled);
  return out;
}

namespace detail {
void ThrowConversionError(std::string_view text, const char* type_name) {
  throw RuntimeError("Can't convert string [" + std::string(text) + "] to " + type_name);
}
}  // namespace detail

bool StringConverter<bool>::Convert(std::string_view text) {
  if (text == "1" || text == "true" || text == "TRUE" || text == "True") return true;
  if (text == "0" || text == "false" || text == "FALSE" || text == "False") return false;
  throw RuntimeError("convertFromString(): invalid bool conversion of [" + std::string(text) + "]");
}

NodeStatus StringConverter<NodeStatus>::Convert(std::string_view text) {
  for (NodeStatus s : {NodeStatus::kIdle, NodeStatus::kRunning, NodeStatus::kSuccess, NodeStatus::kFailure,
                       NodeStatus::kSkipped})
    if (text == ToString(s)) return s;
  throw RuntimeError("Cannot convert this to NodeStatus: " + std::string(text));
}

std::vector<std::string_view> SplitString(std::string_view text, char delimiter) {
  std::vector<std::string_view> parts;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t next = text.find(delimiter, pos);
    if (next == std::string_view::npos) next = text.size();
    parts.push_back(text.substr(pos, next - pos));
    pos = next + 1;
  }
  return parts;
}

void Value::CopyInto(Value& dst) const {
  if (dst.empty()) {
    dst = *this;
    return;
  }
  // Same stored kind: the value changes, dst's declared type stays.
  if (kind_ == dst.kind_ && kind_ != Kind::kObject) {
    switch (kind_) {
      case Kind::kInt: dst.i_ = i_; break;
      case Kind::kUInt: dst.u_ = u_; break;
      case Kind::kDouble: dst.d_ = d_; break;
      case Kind::kString: dst.s_ = s_; break;
      default: break;
    }
    return;
  }
  if (kind_ == Kind::kObject && dst.kind_ == Kind::kObject && *type_ == *dst.type_) {
    dst.obj_ = obj_;
    return;
  }
  if (IsNumber() && dst.IsNumber()) {
    switch (dst.kind_) {
      case Kind::kInt: dst.i_ = Cast<int64_t>(); return;
      case Kind::kUInt: dst.u_ = Cast<uint64_t>(); return;
      case Kind::kDouble: dst.d_ = Cast<double>(); return;
      default: break;
    }
  }
  throw RuntimeError("Any::copyInto fails");
}

Expected<std::string> Value::ToText() const {
  switch (kind_) {
    case Kind::kString: return s_;
    case Kind::kInt: return std::to_string(i_);
    case Kind::kUInt: return std::to_string(u_);
    case Kind::kDouble: return std::to_string(d_);
    case Kind::kEmpty: return Expected<std::string>::Error("Any::cast failed because it is empty");
    case Kind::kObject: break;
  }
  return Expected<std::string>::Error("[Any::convert]: no known safe conversion between [" +
                                      DemangledTypeName(type()) + "] and [std::string]");
}

}  // namespace marionette::bt
