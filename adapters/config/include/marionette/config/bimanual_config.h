#pragma once
// BimanualConfig: one robot's set-up for bimanual grasp and transport of unknown masses (thesis
// §6.3), read from YAML (data/robots/centauro_like/bimanual.yaml): the object's ArUco marker,
// the grasp laws' parameters, the hands, the autonomous approach. LoadBimanualConfig throws
// std::invalid_argument "FILE:LINE: field: problem (expected ...)".

#include <filesystem>
#include <string>

#include "marionette/core/autonomy/bimanual_grasp.h"

namespace marionette {

struct BimanualConfig {
  std::filesystem::path source;
  // The marker on the object (a square of side marker_size_m, OpenCV dictionary name and id).
  std::string marker_dictionary = "DICT_4X4_50";
  int marker_id = 7;
  double marker_size_m = 0.10;
  int marker_line = 0;                 // for messages about the marker
  BimanualGraspParams grasp;           // k, μ_s, D, K, correction speed
  double initial_force_n = 45.0;       // squeeze before the mass is known
  int mass_samples = 500;              // force samples averaged into m̄ (control cycles)
  double force_ramp_s = 1.0;           // initial force -> f̄
  std::string left_site = "left_ee", right_site = "right_ee";  // the hands' contact sites
  double left_contact_offset_m = 0.071;   // hand site to its contact surface, along the squeeze
  double right_contact_offset_m = 0.04;
  // Where each hand first touches a face, ahead of its site along the robot's x (a gripper
  // touches with its jaw's end): the approach aims that point at the face's centre.
  double left_contact_ahead_m = 0.0, right_contact_ahead_m = 0.0;
  double widen_m = 0.08;               // approach: first this far outside the object's sides
  double approach_speed = 0.15;        // m/s, hand speed limit while approaching
  double approach_gain = 1.5;          // 1/s
  double lift_m = 0.05;                // lift before estimating
  // Transport: the operator's TPO Cartesian input (right wrist) as the object's velocity,
  // ẋ = transport_gain f; the left wrist may drive the base directly, ν = base_gain f.
  double transport_gain = 0.25;        // m/(N·s)
  double transport_max_speed = 0.12;   // m/s
  double base_gain = 0.8;              // m/(N·s)
};

BimanualConfig LoadBimanualConfig(const std::filesystem::path& path);

}  // namespace marionette
