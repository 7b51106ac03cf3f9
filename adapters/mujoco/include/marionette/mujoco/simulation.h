#pragma once
// Simulation: owns one MuJoCo model/data pair loaded from an MJCF file.
//
// Loading errors throw std::invalid_argument with MuJoCo's message, which names the file,
// element and line. MuJoCo's run-time warnings (instability, contact buffer full, ...) are
// counted; WarningSummary() lists them so missions can fail loudly instead of silently.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <mujoco/mujoco.h>

namespace marionette {

class Simulation {
 public:
  static Simulation LoadFile(const std::filesystem::path& mjcf_path);
  // Loads MJCF text (written to a temporary file so relative includes resolve from `base_dir`).
  static Simulation LoadString(const std::string& mjcf, const std::filesystem::path& base_dir);

  Simulation(Simulation&&) noexcept = default;
  Simulation& operator=(Simulation&&) noexcept = default;

  mjModel* model() { return model_.get(); }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }

  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }
  // One physics step (mj_step).
  void Step() { mj_step(model_.get(), data_.get()); }
  // Recomputes positions-dependent quantities after editing qpos or model fields.
  void Forward() { mj_forward(model_.get(), data_.get()); }
  void Reset() { mj_resetData(model_.get(), data_.get()); }

  // Ids or throw std::invalid_argument naming the object and the file.
  int BodyId(std::string_view name) const;
  int JointId(std::string_view name) const;
  int SiteId(std::string_view name) const;
  int ActuatorId(std::string_view name) const;
  int GeomId(std::string_view name) const;
  int CameraId(std::string_view name) const;

  // Moves body `name` to (x, y, z) in its parent's frame (the model's body_pos): for laying out
  // a world before it runs; Forward() or Reset() after. Throws as BodyId.
  void PlaceBody(std::string_view name, double x, double y, double z);

  // Number of MuJoCo warnings raised so far (a load-time warning counts as one) and a
  // one-line description ("" if none).
  int WarningCount() const;
  std::string WarningSummary() const;

  const std::filesystem::path& source() const { return source_; }

 private:
  struct ModelDeleter { void operator()(mjModel* m) const { mj_deleteModel(m); } };
  struct DataDeleter { void operator()(mjData* d) const { mj_deleteData(d); } };
  Simulation(mjModel* model, std::filesystem::path source);
  int Id(int type, std::string_view name, const char* what) const;

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::filesystem::path source_;
  std::string load_warning_;  // MuJoCo's message when the model loaded with a warning
};

}  // namespace marionette
