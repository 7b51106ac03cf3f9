#pragma once
// Random laser-pointer scenes for detector datasets: each scene is a freshly generated MuJoCo
// world (a room with floor and walls, a target surface — whiteboard, wood, fabric, dark,
// glossy, painted wall, floor — at 0.3–3 m, clutter, red objects, small LEDs and glossy things a
// detector must not fire on, random lights), rendered from a D435-like camera whose pose,
// field of view and exposure vary per image; a person's laser pointer (position, aim, hand
// tremor) puts the spot on a visible surface, or is off / pointing elsewhere for the images
// without a spot. Deterministic for a seed.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marionette/laser_sim/laser_spot_drawing.h"
#include "marionette/render/rgbd_frame.h"

namespace marionette {

struct LaserSceneParams {
  int width = 1280, height = 720;
  double min_distance_m = 0.3, max_distance_m = 3.0;  // camera to target surface
  double no_spot_fraction = 0.3;                      // images without a visible spot
  int images_per_scene = 6;                           // new world after this many images
  // The pointer's light relative to the room's as the camera sees it (1: a 1 mW spot at 1 m on
  // white paper clips the core about three times over). A stronger pointer, a dimmer room or a
  // camera exposed for the room rather than the spot raise it: far spots are then bright,
  // clipped dots rather than faint red ones.
  double spot_brightness = 1.0;
  bool with_depth = false;
};

struct LaserSample {
  RgbdFrame frame;
  bool has_spot = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // spot centre (u, v)
  double sigma_px = 0.0;
  double peak = 0.0;
  double distance_m = 0.0;  // camera to the spot (or to the target surface without a spot)
  std::string surface;      // whiteboard, wood, fabric, dark, glossy, wall, floor, clutter
  // With a spot: the frame's colour image as rendered, before the spot was drawn (what the
  // camera would see with the pointer off; empty without a spot).
  std::vector<std::uint8_t> rgb_without_spot;
};

class LaserSceneGenerator {
 public:
  LaserSceneGenerator(const LaserSceneParams& params, std::uint64_t seed);
  ~LaserSceneGenerator();
  LaserSceneGenerator(const LaserSceneGenerator&) = delete;
  LaserSceneGenerator& operator=(const LaserSceneGenerator&) = delete;

  LaserSample Next();
  // The MJCF text of the current scene (for debugging a sample).
  const std::string& scene_xml() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette
