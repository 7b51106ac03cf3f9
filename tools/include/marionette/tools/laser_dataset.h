#pragma once
// Laser-spot detector datasets: rendered laser scenes (laser_sim/laser_scene_generator.h) and
// procedural 2D backgrounds with the same spot model, degraded like real camera images (motion
// blur, sensor noise, JPEG), labelled in COCO JSON.
//
// Layout of a dataset directory:
//   images/000000.jpg ...      the images (JPEG; about a fifth lossless PNG, as raw frames)
//   annotations.json           COCO: images, annotations (one per visible spot, category
//                              "laser_spot", bbox and keypoint "center" in COCO pixel
//                              coordinates, i.e. x = u + 0.5), categories; each image entry
//                              also has "has_spot", "center_uv" ([u, v], pixel centres at
//                              integers, or null), "distance_m" (camera to spot or surface, or
//                              null for 2D backgrounds), "surface" and "source"
//                              ("rendered" | "procedural" | "photo").
// Photographs (`backgrounds`: a directory of .png/.jpg colour photos, e.g. of the room the robot
// works in) serve as 2D backgrounds for a `photo_fraction` of the images: random crops, scales,
// mirroring, exposure (image_augment.h), a spot drawn with the same model.
// Object pictures (`objects`: a directory of PNGs with transparency, each a photographed thing cut
// out: fruit, tools, toys, animals) are pasted into the photo and procedural images, 0-4 each, at
// random places, sizes (24-480 px at 1280 px width, at most 1.5x the picture's own), turns,
// mirroring and exposure: real clutter with real glints on shiny red things; in about 40 % of
// those with a spot it is drawn onto one of them (surface "object"). Rendered scenes are left
// as they are (their spot is part of the render).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "marionette/perception/laser_labels.h"

namespace marionette {

struct LaserDatasetOptions {
  std::filesystem::path out_dir;
  int count = 100;
  std::uint64_t seed = 1;
  int width = 1280, height = 720;
  double procedural_fraction = 0.3;  // images on 2D procedural backgrounds
  std::filesystem::path backgrounds;  // directory of photographs; empty: none
  double photo_fraction = 0.3;        // images on those photographs (when given)
  std::filesystem::path objects;      // directory of cut-out object pictures (RGBA PNG); empty: none
  double no_spot_fraction = 0.3;     // images without a spot (>= 0.25 by the dataset's contract)
  double spot_brightness = 1.0;      // every spot's light times this (LaserSceneParams::spot_brightness)
};

struct LaserDatasetSummary {
  int images = 0, with_spot = 0, without_spot = 0;
  std::map<std::string, int> per_surface;
  int photos = 0;                     // photographs used as backgrounds
  std::vector<std::string> skipped;   // "FILE: reason" for each photograph that could not be used
  int objects = 0;                     // object pictures used
  std::vector<std::string> skipped_objects;  // "FILE: reason" for each that could not be used
  double seconds = 0.0;
};

// Writes the dataset; `progress` (may be empty) is called after each image with its index.
// Throws std::invalid_argument for bad options, std::runtime_error when files cannot be
// written.
LaserDatasetSummary GenerateLaserDataset(const LaserDatasetOptions& options,
                                         const std::function<void(int)>& progress = {});

}  // namespace marionette
