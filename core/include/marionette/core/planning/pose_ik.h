#pragma once
// PoseIk: joint configurations that put a frame P on a link at a goal pose — the goal of a plan.
//
// Damped least squares (Levenberg–Marquardt) on the 6-D pose error, over the joints in
// `q_indices` (the rest keep their values from the start configuration), clamped to the joint
// limits each iteration. It starts from the current configuration: when that converges and is
// accepted it is the answer (the solution the arm reaches continuously). Otherwise it tries seeded
// random configurations, up to `restarts` or until `enough_solutions` were accepted, and returns
// the accepted one nearest to the start (largest joint change): a 6-DoF arm has several solutions
// (elbow up/down, wrist flips), and a caller's `accept` (collision-free, away from
// singularities) picks among them.
// Deterministic for a given seed. Not for the control cycle (it allocates).

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/forward_kinematics.h"

namespace marionette {

struct PoseIkParams {
  int max_iterations = 80;
  int restarts = 200;                // random starts after the current configuration
  int enough_solutions = 3;          // accepted distinct solutions that end the search
  double position_tolerance = 1e-3;  // m
  double rotation_tolerance = 5e-3;  // rad
  double damping = 0.02;
  double max_step = 0.3;             // rad per iteration (largest joint change)
  // A solution must have the smallest singular value of its 6 x n Jacobian at least this much
  // (m/rad, the translational scale): away from singularities, where execution would be slow
  // and imprecise.
  double min_singular_value = 0.02;
  // Solutions closer than this to one already found are the same solution.
  double distinct_rad = 1e-2;
  std::uint64_t seed = 1;
};

enum class PoseIkStatus {
  kSolved,
  kUnreachable,  // no start converged to the pose within the limits
  kRejected,     // converged, but every solution was rejected by `accept` or near a singularity
};

class PoseIk {
 public:
  // Throws std::invalid_argument for an unknown link or q index, or bad parameters.
  PoseIk(const KinematicModel& model, std::vector<int> q_indices, int link, const RigidTransform& X_LP,
         const PoseIkParams& params = {});

  // Goal pose X_RG (root frame). `accept` (may be empty) is asked for each distinct converged
  // solution (full num_q vector). On kSolved, *q_goal is the accepted solution nearest q_start.
  PoseIkStatus Solve(const Eigen::VectorXd& q_start, const RigidTransform& X_RG,
                     const std::function<bool(const Eigen::VectorXd&)>& accept, Eigen::VectorXd* q_goal);
  // Distinct solutions converged in the last Solve (accepted or not), for diagnostics.
  int solutions_found() const { return solutions_found_; }

 private:
  bool Converge(const RigidTransform& X_RG, Eigen::VectorXd* q);

  const KinematicModel& model_;
  std::vector<int> q_;
  int link_;
  RigidTransform X_LP_;
  PoseIkParams params_;
  KinematicData data_;
  Eigen::VectorXd lower_, upper_;
  Eigen::MatrixXd J_full_, J_;
  std::uint64_t rng_state_;
  int solutions_found_ = 0;
};

// Smallest singular value of the 6 x |q_indices| Jacobian of frame P at the data's configuration.
double MinSingularValue(const KinematicModel& model, const KinematicData& data, const std::vector<int>& q_indices,
                        int link, const RigidTransform& X_LP);

}  // namespace marionette
