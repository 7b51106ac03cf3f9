#include "marionette/mujoco/simulation.h"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace marionette {

Simulation::Simulation(mjModel* model, std::filesystem::path source)
    : model_(model), data_(mj_makeData(model)), source_(std::move(source)) {
  if (!data_) throw std::runtime_error(source_.string() + ": MuJoCo could not allocate mjData");
  mj_forward(model_.get(), data_.get());
}

Simulation Simulation::LoadFile(const std::filesystem::path& mjcf_path) {
  if (!std::filesystem::exists(mjcf_path))
    throw std::invalid_argument(mjcf_path.string() + ": file not found");
  char error[1000] = "";
  mjModel* model = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (!model) {
    std::string message(error);
    for (char& c : message)
      if (c == '\n') c = ' ';
    throw std::invalid_argument(mjcf_path.string() + ": " + (message.empty() ? "MuJoCo failed to load" : message));
  }
  Simulation sim(model, mjcf_path);
  // A model can load with a warning in the error buffer: keep it, do not drop it.
  sim.load_warning_ = error;
  for (char& c : sim.load_warning_)
    if (c == '\n') c = ' ';
  return sim;
}

Simulation Simulation::LoadString(const std::string& mjcf, const std::filesystem::path& base_dir) {
  const std::filesystem::path path =
      base_dir / (".marionette_inline_" + std::to_string(::getpid()) + "_" +
                  std::to_string(reinterpret_cast<std::uintptr_t>(&mjcf)) + ".xml");
  {
    std::ofstream out(path);
    if (!out) throw std::invalid_argument(base_dir.string() + ": cannot write a temporary MJCF file");
    out << mjcf;
  }
  try {
    Simulation sim = LoadFile(path);
    std::filesystem::remove(path);
    return sim;
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
}

int Simulation::Id(int type, std::string_view name, const char* what) const {
  const int id = mj_name2id(model_.get(), type, std::string(name).c_str());
  if (id < 0)
    throw std::invalid_argument(source_.string() + ": no " + what + " named '" + std::string(name) + "'");
  return id;
}

int Simulation::BodyId(std::string_view name) const { return Id(mjOBJ_BODY, name, "body"); }
int Simulation::JointId(std::string_view name) const { return Id(mjOBJ_JOINT, name, "joint"); }
int Simulation::SiteId(std::string_view name) const { return Id(mjOBJ_SITE, name, "site"); }
int Simulation::ActuatorId(std::string_view name) const { return Id(mjOBJ_ACTUATOR, name, "actuator"); }
int Simulation::GeomId(std::string_view name) const { return Id(mjOBJ_GEOM, name, "geom"); }
int Simulation::CameraId(std::string_view name) const { return Id(mjOBJ_CAMERA, name, "camera"); }

void Simulation::PlaceBody(std::string_view name, double x, double y, double z) {
  double* p = model_->body_pos + 3 * BodyId(name);
  p[0] = x;
  p[1] = y;
  p[2] = z;
}

int Simulation::WarningCount() const {
  int total = load_warning_.empty() ? 0 : 1;
  for (int i = 0; i < mjNWARNING; ++i) total += data_->warning[i].number;
  return total;
}

std::string Simulation::WarningSummary() const {
  static const char* kNames[mjNWARNING] = {"inertia", "contact buffer full", "constraint buffer full",
                                           "visual buffer full", "bad qpos", "bad qvel", "bad qacc",
                                           "bad ctrl"};
  std::string out = load_warning_.empty() ? "" : "load: " + load_warning_;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (data_->warning[i].number == 0) continue;
    if (!out.empty()) out += "; ";
    out += std::string(i < 8 ? kNames[i] : "warning") + " x" + std::to_string(data_->warning[i].number);
  }
  return out;
}

}  // namespace marionette
