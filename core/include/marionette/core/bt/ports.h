#pragma once
// Declared ports of a node type: name, direction, C++ type (with its text converter), optional
// default (as text, like the XML attribute it replaces) and a description. A node type lists
// them in `static PortsList ProvidedPorts()`; the loader checks XML attributes against them.
//
//   static PortsList ProvidedPorts() {
//     return {InputPort<double>("speed", 0.1, "m/s"), OutputPort<Eigen::Vector3d>("target")};
//   }

#include <map>
#include <string>
#include <utility>

#include "marionette/core/bt/value.h"

namespace marionette::bt {

struct PortInfo {
  PortDirection direction = PortDirection::kInput;
  TypeInfo type;
  bool has_default = false;
  std::string default_value;  // text, e.g. "1", "true", "{key}"
  std::string description;
};

using PortsList = std::map<std::string, PortInfo>;

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> MakePort(PortDirection direction, std::string name, std::string description = "") {
  PortInfo info;
  info.direction = direction;
  info.type = TypeInfo::Create<T>();
  info.description = std::move(description);
  return {std::move(name), std::move(info)};
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(std::string name, std::string description = "") {
  return MakePort<T>(PortDirection::kInput, std::move(name), std::move(description));
}

// With a default: a value of T, or text (such as "{key}") used as if written in the XML.
template <typename T, typename Default>
std::pair<std::string, PortInfo> InputPort(std::string name, const Default& default_value, std::string description) {
  auto port = MakePort<T>(PortDirection::kInput, std::move(name), std::move(description));
  port.second.has_default = true;
  port.second.default_value = ToPortString(default_value);
  return port;
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(std::string name, std::string description = "") {
  return MakePort<T>(PortDirection::kOutput, std::move(name), std::move(description));
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(std::string name, std::string description = "") {
  return MakePort<T>(PortDirection::kInOut, std::move(name), std::move(description));
}

}  // namespace marionette::bt
