#include "marionette/urdf/urdf_reader.h"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace marionette {
namespace {

using tinyxml2::XMLElement;

class UrdfParser {
 public:
  explicit UrdfParser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(int line, const std::string& message) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(line) + ": " + message);
  }

  // Parses whitespace-separated numbers; expects exactly `count` of them.
  Eigen::Vector3d ParseVector3(const XMLElement* e, const char* attribute,
                               const Eigen::Vector3d& fallback) const {
    const char* text = e->Attribute(attribute);
    if (!text) return fallback;
    std::istringstream in(text);
    Eigen::Vector3d v;
    std::string token;
    int n = 0;
    while (in >> token) {
      if (n == 3) break;
      v[n++] = ParseNumber(e, attribute, token);
    }
    if (n != 3 || (in >> token))
      Fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> attribute " + attribute + "=\"" + text +
                                "\": expected three numbers");
    return v;
  }

  double ParseNumber(const XMLElement* e, const char* attribute, const std::string& token) const {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
      Fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> attribute " + attribute + "=\"" + token +
                                "\": expected a finite number");
    return value;
  }

  double ParseScalar(const XMLElement* e, const char* attribute, double fallback) const {
    const char* text = e->Attribute(attribute);
    if (!text) return fallback;
    std::string token(text);
    const auto first = token.find_first_not_of(" \t\n\r");
    const auto last = token.find_last_not_of(" \t\n\r");
    if (first == std::string::npos)
      Fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> attribute " + attribute + " is empty");
    return ParseNumber(e, attribute, token.substr(first, last - first + 1));
  }

  std::string RequiredName(const XMLElement* e, const char* attribute) const {
    const char* text = e->Attribute(attribute);
    if (!text || !*text)
      Fail(e->GetLineNum(), "<" + std::string(e->Name()) + "> is missing the '" + attribute + "' attribute");
    return text;
  }

  UrdfReadResult Parse(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
      Fail(doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
    const XMLElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Name()) != "robot")
      Fail(robot ? robot->GetLineNum() : 1, "expected a <robot> root element");
    UrdfReadResult result;
    if (const char* name = robot->Attribute("name")) result.robot_name = name;

    KinematicModelBuilder builder;
    for (const XMLElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      const std::string name = RequiredName(e, "name");
      if (builder.FindLink(name) >= 0) Fail(e->GetLineNum(), "duplicate link name '" + name + "'");
      const int link = builder.AddLink(name);
      if (const XMLElement* inertial = e->FirstChildElement("inertial")) {
        try {
          builder.SetLinkInertia(link, ParseInertial(inertial, name));
        } catch (const std::invalid_argument& error) {
          Fail(inertial->GetLineNum(), error.what());
        }
      }
    }
    for (const XMLElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      Joint joint = ParseJoint(e, &result.warnings);
      const XMLElement* parent = e->FirstChildElement("parent");
      const XMLElement* child = e->FirstChildElement("child");
      if (!parent) Fail(e->GetLineNum(), "joint '" + joint.name + "' has no <parent>");
      if (!child) Fail(e->GetLineNum(), "joint '" + joint.name + "' has no <child>");
      const std::string parent_name = RequiredName(parent, "link");
      const std::string child_name = RequiredName(child, "link");
      try {
        builder.AddJoint(std::move(joint), parent_name, child_name);
      } catch (const std::invalid_argument& error) {
        Fail(e->GetLineNum(), error.what());
      }
    }
    try {
      result.model = std::move(builder).Build();
    } catch (const std::invalid_argument& error) {
      Fail(robot->GetLineNum(), error.what());
    }
    return result;
  }

  // <inertial><origin xyz rpy/><mass value/><inertia ixx ixy ixz iyy iyz izz/></inertial>: the
  // inertia tensor is about the centre of mass, in the frame the origin's rpy gives.
  LinkInertia ParseInertial(const XMLElement* e, const std::string& link) const {
    const std::string where = "link '" + link + "' <inertial>";
    LinkInertia in;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (const XMLElement* origin = e->FirstChildElement("origin")) {
      in.com_L = ParseVector3(origin, "xyz", Eigen::Vector3d::Zero());
      const Eigen::Vector3d rpy = ParseVector3(origin, "rpy", Eigen::Vector3d::Zero());
      R = RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    }
    const XMLElement* mass = e->FirstChildElement("mass");
    if (!mass || !mass->Attribute("value")) Fail(mass ? mass->GetLineNum() : e->GetLineNum(), where + " has no <mass value=\"...\"/>, expected one");
    in.mass = ParseScalar(mass, "value", 0.0);
    const XMLElement* inertia = e->FirstChildElement("inertia");
    if (!inertia) Fail(e->GetLineNum(), where + " has no <inertia ixx ixy ixz iyy iyz izz/>, expected one");
    double c[6];
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    for (int k = 0; k < 6; ++k) {
      if (!inertia->Attribute(names[k])) Fail(inertia->GetLineNum(), where + " <inertia> is missing '" + names[k] + "'");
      c[k] = ParseScalar(inertia, names[k], 0.0);
    }
    Eigen::Matrix3d I;
    I << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
    in.inertia_Cm_L = R * I * R.transpose();
    return in;
  }

  Joint ParseJoint(const XMLElement* e, std::vector<std::string>* warnings) const {
    Joint joint;
    joint.name = RequiredName(e, "name");
    const std::string type = RequiredName(e, "type");
    const std::string where = "joint '" + joint.name + "'";
    if (type == "revolute") {
      joint.type = JointType::kRevolute;
    } else if (type == "continuous") {
      joint.type = JointType::kContinuous;
    } else if (type == "prismatic") {
      joint.type = JointType::kPrismatic;
    } else if (type == "fixed") {
      joint.type = JointType::kFixed;
    } else if (type == "floating" || type == "planar") {
      joint.type = JointType::kFixed;
      warnings->push_back(source_ + ":" + std::to_string(e->GetLineNum()) + ": " + where + " of type '" +
                          type + "' is treated as fixed");
    } else {
      Fail(e->GetLineNum(), where + " has type '" + type +
                                "', expected revolute, continuous, prismatic, fixed, floating or planar");
    }
    if (const XMLElement* origin = e->FirstChildElement("origin")) {
      joint.X_PJ.translation = ParseVector3(origin, "xyz", Eigen::Vector3d::Zero());
      const Eigen::Vector3d rpy = ParseVector3(origin, "rpy", Eigen::Vector3d::Zero());
      joint.X_PJ.rotation = RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    }
    if (const XMLElement* axis = e->FirstChildElement("axis")) {
      joint.axis_J = ParseVector3(axis, "xyz", Eigen::Vector3d::UnitX());
      if (joint.is_movable() && joint.axis_J.norm() < 1e-9)
        Fail(axis->GetLineNum(), where + " axis is zero, expected a non-zero vector");
    }
    const XMLElement* limit = e->FirstChildElement("limit");
    if (limit) {
      joint.limits.lower = ParseScalar(limit, "lower", 0.0);
      joint.limits.upper = ParseScalar(limit, "upper", 0.0);
      joint.limits.velocity = ParseScalar(limit, "velocity", joint.limits.velocity);
      joint.limits.effort = ParseScalar(limit, "effort", joint.limits.effort);
      if (joint.limits.velocity < 0 || joint.limits.effort < 0)
        Fail(limit->GetLineNum(), where + " limit velocity/effort must be >= 0");
      if (joint.limits.lower > joint.limits.upper && joint.type != JointType::kContinuous)
        Fail(limit->GetLineNum(), where + " limit lower=" + std::to_string(joint.limits.lower) +
                                      " is above upper=" + std::to_string(joint.limits.upper));
    } else if (joint.type == JointType::kRevolute || joint.type == JointType::kPrismatic) {
      Fail(e->GetLineNum(), where + " of type '" + type + "' has no <limit> element (required by URDF)");
    }
    if (joint.type == JointType::kFixed) joint.limits = JointLimits{};
    return joint;
  }

 private:
  std::string source_;
};

}  // namespace

UrdfReadResult ReadUrdfString(const std::string& xml, const std::string& source_name) {
  return UrdfParser(source_name).Parse(xml);
}

UrdfReadResult ReadUrdfFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ReadUrdfString(buffer.str(), path.string());
}

}  // namespace marionette
