#pragma once
// Bimanual grasp and transport of an object of unknown mass (thesis §6.3), from forces
// estimated at the two end-effectors (momentum observer; no force/torque sensors).
//
// Conventions: forces f_s,j are the EXTERNAL forces on end-effector j (what the observer gives),
// root frame. The object frame b has y along the line from the right to the left contact (so a
// squeeze pushes the left hand along +y_b and the right one along −y_b), z as close to the root's
// z (up) as that allows, x = y × z.
//
//   mass:        m̄ = −([f_s,l]_z + [f_s,r]_z) / g, averaged over N samples (the object's weight
//                pulls both hands down: external z forces are negative)      [T eq. 6.9]
//   grasp force: f̄ = k m̄ g / (2 μ_s)                                          [T eq. 6.11]
//   transport:   ẋ_j = ẋ + D⁻¹( R_b (ᵇf_s,j − ᵇf_d,j) + K (p_d,j − p_j) )      [T eq. 6.13]
//                ᵇf_d,l = [ᵇf_s,l,x,  f̄, ᵇf_s,l,z],  ᵇf_d,r = [ᵇf_s,r,x, −f̄, ᵇf_s,r,z],
//                p_d,l = p_l,  p_d,r = p_l + R_B p_r^l(t0)  (leader-follower; the offset is kept
//                in the robot base frame B so it turns with the robot), R_b every cycle.
// Beyond the thesis: the follower's position error counts only across the squeeze axis (x_b,
// z_b). Along y_b the grasp width is the force law's alone; with the full error the two terms
// balance at a squeeze above f̄ and the hands drift sideways together, carrying the object.
// The same law closes the grasp: with ẋ = 0, K = 0 and f̄ the initial grasp force each hand
// moves inwards at f̄/D until it feels f̄.
//
// Nothing here allocates or throws once the parameters are validated.

#include <Eigen/Core>

namespace marionette {

struct BimanualGraspParams {
  double safety_gain = 1.4;        // k > 1
  double static_friction = 0.6;    // μ_s assumed at the contacts
  double gravity = 9.81;           // m/s²
  Eigen::Vector3d damping = Eigen::Vector3d::Constant(2500.0);   // D, N·s/m (diagonal, root frame)
  Eigen::Vector3d stiffness = Eigen::Vector3d::Constant(200.0);  // K, N/m (root frame)
  double max_correction_speed = 0.05;  // m/s: |D⁻¹(...)| is clamped to this per hand
};

// Throws std::invalid_argument naming the field (k <= 1, μ_s <= 0, D <= 0, K < 0, ...).
void ValidateBimanualGraspParams(const BimanualGraspParams& params);

// f̄ for an object of mass `mass_kg`.
double RequiredGraspForce(const BimanualGraspParams& params, double mass_kg);

// Rotation from the object frame b to the root frame, from the two contact points.
Eigen::Matrix3d ObjectFrame(const Eigen::Vector3d& p_left, const Eigen::Vector3d& p_right);

// Running mean (and spread) of m̄ over force samples.
class MassEstimator {
 public:
  explicit MassEstimator(double gravity = 9.81) : gravity_(gravity) {}
  void Reset() { n_ = 0, mean_ = 0.0, m2_ = 0.0; }
  void Add(const Eigen::Vector3d& f_left, const Eigen::Vector3d& f_right);
  int samples() const { return n_; }
  double mass_kg() const { return mean_; }
  double std_kg() const;  // sample standard deviation of the per-sample estimates

 private:
  double gravity_;
  int n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;  // Welford
};

struct HandVelocities {
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d force_error_left_b = Eigen::Vector3d::Zero();   // ᵇf_s − ᵇf_d
  Eigen::Vector3d force_error_right_b = Eigen::Vector3d::Zero();
};

class CooperativeTransport {
 public:
  explicit CooperativeTransport(const BimanualGraspParams& params);  // validates
  // t0: the grasp is made; remembers the right hand's offset from the left one, in the frame
  // R_WB of the robot base (root frame for a fixed base).
  void Start(const Eigen::Vector3d& p_left, const Eigen::Vector3d& p_right, const Eigen::Matrix3d& R_WB);
  // ẋ_l, ẋ_r for object velocity `xdot` (root frame), squeeze `f_bar` (N, per hand), estimated
  // external forces, hand positions and the base rotation. `use_stiffness` = false leaves out
  // the K term (before Start, e.g. while closing).
  HandVelocities Velocities(const Eigen::Vector3d& xdot, double f_bar, const Eigen::Vector3d& f_left,
                            const Eigen::Vector3d& f_right, const Eigen::Vector3d& p_left,
                            const Eigen::Vector3d& p_right, const Eigen::Matrix3d& R_WB, bool use_stiffness) const;
  const BimanualGraspParams& params() const { return params_; }
  const Eigen::Vector3d& right_from_left_B() const { return right_from_left_B_; }

 private:
  BimanualGraspParams params_;
  Eigen::Vector3d right_from_left_B_ = Eigen::Vector3d::Zero();
};

}  // namespace marionette
