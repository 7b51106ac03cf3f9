#include "marionette/laser_sim/laser_scene_generator.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <memory>
#include <cstring>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

constexpr double kPi = std::numbers::pi;
// A spot whose core stays below this (fraction of full scale), or below kMinVisibleSpotContrast
// (a dim spot, or one on a surface already near full scale), is too faint for anyone to see: it
// is not drawn and not labelled.
constexpr double kMinVisiblePeak = 0.3;
const char* const kTargetKinds[] = {"whiteboard", "wood", "fabric", "dark", "glossy", "wall", "floor", "painted"};

std::string Rgb(double r, double g, double b) {
  std::ostringstream s;
  s << std::clamp(r, 0.0, 1.0) << " " << std::clamp(g, 0.0, 1.0) << " " << std::clamp(b, 0.0, 1.0);
  return s.str();
}

Eigen::Quaterniond FacingQuat(const Eigen::Vector3d& normal) {
  // A box whose local +x axis is `normal`.
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), normal.normalized());
}

std::string Quat(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

}  // namespace

struct LaserSceneGenerator::Impl {
  LaserSceneParams params;
  std::mt19937_64 rng;
  std::string xml;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::unique_ptr<OffscreenRenderer> renderer;
  int images_in_scene = 0;
  Eigen::Vector3d camera_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_centre = Eigen::Vector3d::Zero(), target_normal = Eigen::Vector3d::UnitX();
  Eigen::Vector3d target_u = Eigen::Vector3d::UnitY(), target_v = Eigen::Vector3d::UnitZ();
  double target_half_w = 0.5, target_half_h = 0.5, target_distance = 1.0;
  // Small objects standing on a horizontal target (a table top): the person points at them.
  struct Prop {
    Eigen::Vector3d top_W;  // centre of the top face
    double half = 0.02;     // half size of the top face
  };
  std::vector<Prop> props;

  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  double N(double sigma) { return std::normal_distribution<double>(0.0, sigma)(rng); }
  bool Coin(double p) { return U(0, 1) < p; }

  ~Impl() { Free(); }
  void Free() {
    renderer.reset();
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
    data = nullptr;
    model = nullptr;
  }

  // A material for a surface kind; textures go to `assets`.
  std::string Material(const std::string& name, const std::string& kind, std::ostringstream& assets) {
    std::ostringstream m;
    if (kind == "whiteboard") {
      const double g = U(0.82, 0.97);
      m << "<material name='" << name << "' rgba='" << Rgb(g, g, g * U(0.97, 1.0)) << " 1' specular='" << U(0.1, 0.5)
        << "' reflectance='" << U(0.0, 0.05) << "'/>";
    } else if (kind == "wood") {
      const double r = U(0.45, 0.75);
      assets << "<texture name='" << name << "_tex' type='2d' builtin='gradient' rgb1='"
             << Rgb(r, r * U(0.6, 0.75), r * U(0.35, 0.5)) << "' rgb2='" << Rgb(r * 0.7, r * 0.45, r * 0.25)
             << "' width='64' height='64'/>";
      m << "<material name='" << name << "' texture='" << name << "_tex' texrepeat='" << U(1, 6) << " " << U(1, 6)
        << "' specular='" << U(0.0, 0.3) << "'/>";
    } else if (kind == "fabric") {
      const double h = U(0, 1), l = U(0.15, 0.6);
      const Eigen::Vector3d c(l * (0.6 + 0.4 * std::sin(6.28 * h)), l * (0.6 + 0.4 * std::sin(6.28 * h + 2)),
                              l * (0.6 + 0.4 * std::sin(6.28 * h + 4)));
      assets << "<texture name='" << name << "_tex' type='2d' builtin='checker' rgb1='" << Rgb(c.x(), c.y(), c.z())
             << "' rgb2='" << Rgb(c.x() * 0.85, c.y() * 0.85, c.z() * 0.85) << "' width='64' height='64'/>";
      m << "<material name='" << name << "' texture='" << name << "_tex' texrepeat='" << U(20, 80) << " "
        << U(20, 80) << "' specular='0'/>";
    } else if (kind == "dark") {
      const double g = U(0.02, 0.12);
      m << "<material name='" << name << "' rgba='" << Rgb(g * U(0.8, 1.2), g, g * U(0.8, 1.2)) << " 1' specular='"
        << U(0.0, 0.3) << "'/>";
    } else if (kind == "glossy") {
      m << "<material name='" << name << "' rgba='" << Rgb(U(0, 0.8), U(0, 0.8), U(0, 0.8)) << " 1' specular='"
        << U(0.7, 1.0) << "' shininess='" << U(0.5, 1.0) << "' reflectance='" << U(0.1, 0.5) << "'/>";
    } else if (kind == "floor") {
      const double g = U(0.3, 0.7);
      assets << "<texture name='" << name << "_tex' type='2d' builtin='checker' rgb1='"
             << Rgb(g, g * U(0.9, 1.0), g * U(0.8, 1.0)) << "' rgb2='" << Rgb(g * 0.8, g * 0.78, g * 0.75)
             << "' width='128' height='128'/>";
      m << "<material name='" << name << "' texture='" << name << "_tex' texrepeat='" << U(2, 12) << " "
        << U(2, 12) << "' specular='" << U(0, 0.4) << "' reflectance='" << U(0, 0.1) << "'/>";
    } else if (kind == "painted") {  // painted object or panel: any hue, pale to mid
      const double h = U(0, 1), sat = U(0.15, 0.8), l = U(0.4, 0.95);
      const auto channel = [&](double phase) { return l * (1.0 - sat * (0.5 + 0.5 * std::cos(6.2832 * (h + phase)))); };
      m << "<material name='" << name << "' rgba='" << Rgb(channel(0.0), channel(1.0 / 3), channel(2.0 / 3))
        << " 1' specular='" << U(0, 0.5) << "' shininess='" << U(0, 0.8) << "'/>";
    } else {  // painted wall
      const double g = U(0.55, 0.95);
      m << "<material name='" << name << "' rgba='" << Rgb(g * U(0.85, 1.0), g * U(0.85, 1.0), g * U(0.85, 1.0))
        << " 1' specular='" << U(0, 0.2) << "'/>";
    }
    return m.str();
  }

  void NewScene() {
    Free();
    std::ostringstream assets, materials, world;
    const std::string target_kind = kTargetKinds[std::uniform_int_distribution<int>(0, 7)(rng)];
    const double height = U(0.7, 1.7);
    camera_W = Eigen::Vector3d(0, 0, height);
    // The target surface: log-uniform distance, somewhere in the central field of view.
    target_distance = std::exp(U(std::log(params.min_distance_m), std::log(params.max_distance_m)));
    const double yaw = U(-0.3, 0.3), pitch = U(-0.2, 0.2);
    const Eigen::Vector3d dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
    target_centre = camera_W + target_distance * dir;
    if (target_centre.z() < 0.05) target_centre.z() = 0.05;
    target_normal = (-dir + Eigen::Vector3d(0, U(-0.6, 0.6), U(-0.4, 0.4))).normalized();
    // A quarter of the scenes: a table top below the camera, seen at a grazing angle, with small
    // objects on it (a robot looking at what it should pick).
    const bool tabletop = Coin(0.25);
    props.clear();
    if (tabletop) {
      const Eigen::Vector2d ahead(std::cos(yaw), std::sin(yaw));
      const double drop = U(0.3, 1.0);
      const double along = std::sqrt(std::max(0.04, target_distance * target_distance - drop * drop));
      target_centre = Eigen::Vector3d(along * ahead.x(), along * ahead.y(), std::max(0.3, height - drop));
      target_normal = Eigen::Vector3d(N(0.05), N(0.05), 1.0).normalized();
    }
    const double fov_half = std::tan(0.5 * 45.0 * kPi / 180.0) * target_distance;
    target_half_w = std::max(0.1, U(0.4, 1.3) * fov_half * 1.6);
    target_half_h = std::max(0.1, U(0.4, 1.3) * fov_half);
    const Eigen::Quaterniond q = FacingQuat(target_normal);
    target_u = q * Eigen::Vector3d::UnitY();
    target_v = q * Eigen::Vector3d::UnitZ();
    materials << Material("target_mat", target_kind, assets);
    materials << Material("floor_mat", "floor", assets) << Material("wall_mat", "wall", assets);
    world << "<geom name='floor' type='plane' size='0 0 0.05' material='floor_mat'/>";
    const double wall_x = target_centre.x() + U(0.3, 3.0);
    world << "<geom name='wall_back' type='box' size='0.05 8 3' pos='" << wall_x + 0.05 << " 0 3' material='wall_mat'/>";
    if (Coin(0.6))
      world << "<geom name='wall_side' type='box' size='8 0.05 3' pos='0 " << (Coin(0.5) ? 1 : -1) * U(1.0, 3.0)
            << " 3' material='wall_mat'/>";
    world << "<geom name='target_" << target_kind << "' type='box' size='0.01 " << target_half_w << " "
          << target_half_h << "' pos='" << Vec(target_centre) << "' quat='" << Quat(q) << "' material='target_mat'/>";
    if (tabletop) {
      const int n = std::uniform_int_distribution<int>(1, 3)(rng);
      for (int i = 0; i < n; ++i) {
        const std::string mat = "prop_mat" + std::to_string(i);
        materials << Material(mat, Coin(0.6) ? "painted" : (Coin(0.5) ? "wood" : "whiteboard"), assets);
        Prop prop;
        prop.half = U(0.015, 0.04);
        const double half_h = U(0.02, 0.08);
        const Eigen::Vector3d base = target_centre + U(-0.7, 0.7) * target_half_w * target_u + U(-0.7, 0.7) * target_half_h * target_v;
        const Eigen::Vector3d centre = base + target_normal * (0.01 + half_h);
        prop.top_W = centre + target_normal * half_h;
        props.push_back(prop);
        world << "<geom name='prop" << i << "' type='box' size='" << prop.half << " " << prop.half << " " << half_h
              << "' pos='" << Vec(centre) << "' euler='0 0 " << U(-1.5, 1.5) << "' material='" << mat << "'/>";
      }
    }
    // Clutter: random primitives, some red, some glossy.
    const int clutter = std::uniform_int_distribution<int>(1, 7)(rng);
    for (int i = 0; i < clutter; ++i) {
      const std::string mat = "clutter_mat" + std::to_string(i);
      if (Coin(0.35)) {
        materials << "<material name='" << mat << "' rgba='" << Rgb(U(0.6, 1.0), U(0.0, 0.25), U(0.0, 0.2))
                  << " 1' specular='" << U(0, 1) << "' shininess='" << U(0, 1) << "'/>";
      } else {
        materials << Material(mat, Coin(0.3) ? "glossy" : (Coin(0.4) ? "painted" : (Coin(0.5) ? "wood" : "wall")), assets);
      }
      const double d = U(0.35, target_distance + 1.0);
      const double a = U(-0.5, 0.5), e = U(-0.3, 0.25);
      const Eigen::Vector3d p = camera_W + d * Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const double s = U(0.02, 0.2) * std::min(1.0, d);
      const char* types[] = {"box", "sphere", "cylinder", "capsule"};
      world << "<geom name='clutter" << i << "' type='" << types[std::uniform_int_distribution<int>(0, 3)(rng)]
            << "' size='" << s << " " << s * U(0.5, 1.5) << " " << s * U(0.5, 1.5) << "' pos='"
            << Vec(Eigen::Vector3d(p.x(), p.y(), std::max(p.z(), s))) << "' euler='" << U(-3, 3) << " " << U(-3, 3)
            << " " << U(-3, 3) << "' material='" << mat << "'/>";
    }
    // Small LEDs (red most often): emissive dots a detector must not take for the spot.
    const int leds = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int i = 0; i < leds; ++i) {
      const bool red = Coin(0.6);
      materials << "<material name='led_mat" << i << "' rgba='"
                << (red ? Rgb(1, U(0, 0.2), U(0, 0.1)) : Rgb(U(0, 1), U(0.5, 1), U(0, 1))) << " 1' emission='"
                << U(0.5, 1) << "'/>";
      const double d = U(0.4, target_distance);
      const double a = U(-0.5, 0.5), e = U(-0.3, 0.25);
      const Eigen::Vector3d p = camera_W + d * Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      world << "<geom name='led" << i << "' type='sphere' size='" << U(0.002, 0.006) << "' pos='" << Vec(p)
            << "' material='led_mat" << i << "' contype='0' conaffinity='0'/>";
    }
    // Lights.
    const int lights = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int i = 0; i < lights; ++i) {
      const double g = U(0.15, 0.7);
      world << "<light pos='" << U(-1, target_distance + 1) << " " << U(-2, 2) << " " << U(2, 3.5) << "' dir='0 0 -1' diffuse='"
            << Rgb(g * U(0.85, 1.0), g * U(0.85, 1.0), g * U(0.8, 1.0)) << "' specular='0.2 0.2 0.2'/>";
    }
    std::ostringstream x;
    const double ambient = U(0.1, 0.45), diffuse = U(0.15, 0.6);
    x << "<mujoco model='laser_scene'><compiler autolimits='true'/><visual><global offwidth='" << params.width
      << "' offheight='" << params.height << "'/><headlight ambient='" << Rgb(ambient, ambient, ambient)
      << "' diffuse='" << Rgb(diffuse, diffuse, diffuse) << "' specular='0.1 0.1 0.1'/></visual><asset>" << assets.str()
      << materials.str() << "</asset><worldbody>" << world.str() << "<camera name='cam' pos='" << Vec(camera_W)
      << "' xyaxes='0 -1 0 0 0 1' fovy='42.5'/></worldbody></mujoco>";
    xml = x.str();
    // MuJoCo 2.2 reads models from files or a VFS: use a VFS with one file.
    // (mjVFS is ~2 MB in MuJoCo 2.2: on the heap, not the stack.)
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("laser scene: cannot allocate the MuJoCo VFS file");
    std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
    char error[1000] = "";
    model = mj_loadXML("scene.xml", vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::runtime_error(std::string("laser scene: generated MJCF rejected: ") + error);
    data = mj_makeData(model);
    mj_forward(model, data);
    OffscreenRendererOptions options;
    options.buffer_width = params.width;
    options.buffer_height = params.height;
    options.skybox = false;
    renderer = std::make_unique<OffscreenRenderer>(model, options);
    images_in_scene = 0;
  }

  std::string SurfaceOfGeom(int geom) const {
    const char* name = geom >= 0 ? mj_id2name(model, mjOBJ_GEOM, geom) : nullptr;
    if (!name) return "unknown";
    const std::string n = name;
    if (n.rfind("target_", 0) == 0) return n.substr(7);
    if (n.rfind("wall", 0) == 0) return "wall";
    if (n.rfind("prop", 0) == 0) return "object";
    if (n == "floor") return "floor";
    return "clutter";
  }

  LaserSample Next() {
    if (!model || images_in_scene >= params.images_per_scene) NewScene();
    ++images_in_scene;
    // Camera: aimed near the target, with jitter; field of view varies a little.
    const Eigen::Vector3d to_target = target_centre - camera_W;
    const double yaw = std::atan2(to_target.y(), to_target.x()) + N(0.12);
    const double pitch = std::atan2(to_target.z(), to_target.head<2>().norm()) + N(0.08);
    const double roll = N(0.05);
    // MuJoCo camera looking along +x of a frame rotated by yaw (z), pitch (about -y), roll.
    const Eigen::Matrix3d R_look = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
    Eigen::Matrix3d R_cam;  // camera axes: x = -y_look, y = z_look, z = -x_look
    R_cam.col(0) = -R_look.col(1);
    R_cam.col(1) = R_look.col(2);
    R_cam.col(2) = -R_look.col(0);
    const Eigen::Quaterniond q(R_cam);
    model->cam_quat[0] = q.w();
    model->cam_quat[1] = q.x();
    model->cam_quat[2] = q.y();
    model->cam_quat[3] = q.z();
    model->cam_fovy[0] = 42.5 + N(1.5);
    mj_forward(model, data);
    LaserSample sample;
    renderer->RenderCamera(data, 0, params.width, params.height, params.with_depth, &sample.frame);
    // Camera gain: the whole image brighter or darker.
    const double gain = std::exp(N(0.25));
    for (std::uint8_t& c : sample.frame.rgb) c = static_cast<std::uint8_t>(std::clamp(c * gain, 0.0, 255.0));
    sample.distance_m = target_distance;
    sample.surface = "none";
    if (!Coin(params.no_spot_fraction)) {
      for (int attempt = 0; attempt < 8 && !sample.has_spot; ++attempt) {
        // Where the person aims: mostly the target surface, sometimes anything in view.
        Eigen::Vector3d aim;
        if (!props.empty() && Coin(0.45)) {  // the top of an object on the table
          const Prop& p = props[std::uniform_int_distribution<std::size_t>(0, props.size() - 1)(rng)];
          aim = p.top_W + U(-0.6, 0.6) * p.half * target_u + U(-0.6, 0.6) * p.half * target_v;
        } else if (Coin(0.75)) {
          aim = target_centre + U(-0.9, 0.9) * target_half_w * target_u + U(-0.9, 0.9) * target_half_h * target_v;
        } else {
          const CameraIntrinsics& K = sample.frame.intrinsics;
          const Eigen::Vector3d ray_C((U(0, K.width) - K.cx) / K.fx, (U(0, K.height) - K.cy) / K.fy, 1.0);
          const Eigen::Vector3d ray_W = sample.frame.X_WC.linear() * ray_C.normalized();
          Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
          X.linear() << ray_W.unitOrthogonal(), ray_W.cross(ray_W.unitOrthogonal()), ray_W;
          X.translation() = camera_W;
          const auto h = CastLaser(model, data, X);
          // Within the distances the dataset promises (a far wall seen past the target is not).
          if (!h || (h->point_W - camera_W).norm() > params.max_distance_m) continue;
          aim = h->point_W;
        }
        // The person stands 0.5-3 m from the spot, on the camera's side of the surface.
        const Eigen::Vector3d toward_camera = (camera_W - aim).normalized();
        const Eigen::Vector3d offset = (toward_camera + Eigen::Vector3d(N(0.5), N(0.5), N(0.3))).normalized();
        const Eigen::Vector3d emitter = aim + U(0.5, 3.0) * offset;
        if (emitter.z() < 0.3) continue;
        const Eigen::Vector3d beam = (aim - emitter).normalized();
        // Hand tremor: about 1 mrad.
        const Eigen::Vector3d jitter = beam.unitOrthogonal() * N(1e-3) + beam.cross(beam.unitOrthogonal()) * N(1e-3);
        const Eigen::Vector3d z = (beam + jitter).normalized();
        Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
        X_WE.linear() << z.unitOrthogonal(), z.cross(z.unitOrthogonal()), z;
        X_WE.translation() = emitter;
        LaserPointerParams pointer;
        pointer.power_mw = std::exp(U(std::log(0.4), std::log(5.0)));
        const auto hit = CastLaser(model, data, X_WE, pointer);
        if (!hit) continue;
        SpotAppearance appearance = RandomSpotAppearance(rng);
        appearance.exposure = gain * params.spot_brightness;
        // Drawn on a copy: a spot too dim to see (a weak pointer on a black surface) is not a
        // labelled spot; the person tries again.
        std::vector<std::uint8_t> before = sample.frame.rgb;
        const auto spot = DrawLaserSpot(model, data, *hit, pointer, appearance, &sample.frame, &rng);
        if (!spot) continue;
        if (spot->peak < kMinVisiblePeak || spot->contrast < kMinVisibleSpotContrast) {
          sample.frame.rgb.swap(before);
          continue;
        }
        sample.has_spot = true;
        sample.rgb_without_spot = std::move(before);
        sample.pixel = spot->pixel;
        sample.sigma_px = spot->sigma_px;
        sample.peak = spot->peak;
        sample.distance_m = spot->depth_m;
        sample.surface = SurfaceOfGeom(hit->geom);
      }
    }
    return sample;
  }
};

LaserSceneGenerator::LaserSceneGenerator(const LaserSceneParams& params, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  if (params.width <= 0 || params.height <= 0 || params.images_per_scene <= 0 || !(params.min_distance_m > 0) ||
      params.max_distance_m < params.min_distance_m || params.no_spot_fraction < 0 || params.no_spot_fraction > 1)
    throw std::invalid_argument("laser scene generator: invalid parameters");
  impl_->params = params;
  impl_->rng.seed(seed);
}

LaserSceneGenerator::~LaserSceneGenerator() = default;
LaserSample LaserSceneGenerator::Next() { return impl_->Next(); }
const std::string& LaserSceneGenerator::scene_xml() const { return impl_->xml; }

}  // namespace marionette
