#pragma once
// Whole-body differential inverse kinematics with strict task priorities and hard joint bounds.
//
// Problem, solved once per control cycle: find joint velocities q̇ (num_q, base joints
// included, so the mobile-base velocity is part of the solution) such that
//   1. lower <= q̇ <= upper                       (hard: joint position/velocity/acceleration
//                                                  bounds, see joint_velocity_bounds.h)
//   2. J_k q̇ = ẋ_k for priority levels k = 0, 1, ... (lower number = higher priority), each
//      level solved in the null space of all higher ones (e.g. safety > Cartesian tasks)
//   3. q̇ ≈ q̇_posture in the remaining null space (lowest priority)
//
// Method (SNS-style, "saturation in the null space", after Flacco, De Luca, Khatib 2012):
// the priority cascade is solved with damped pseudo-inverses; if a joint leaves its bounds, the
// joint most out of bounds is saturated at its bound — removed from the free set, its velocity
// fixed — and the whole cascade is solved again with the remaining joints, so higher-priority
// tasks are kept with what is left. At most num_q rounds; a final clamp makes the bounds exact.
// Each level's pseudo-inverse works on A Aᵀ (A = J_k P). Well-conditioned levels (smallest
// eigenvalue, estimated by inverse iteration on a Cholesky factor, above the threshold) use
// the exact pseudo-inverse through that factor; otherwise the eigen-decomposition is used and
// singular values below `singular_threshold` get damping that grows to `damping` at σ = 0 (no
// blow-up near singularities). The null-space projector always uses the exact row space so a
// lower level can never disturb a higher one.
//
// Real-time: all memory is reserved at construction for `max_tasks` tasks; AddTask/Solve do not
// allocate or throw (index and size errors are assertions).

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "marionette/core/kinematics/forward_kinematics.h"

namespace marionette {

struct DifferentialIkParams {
  double damping = 0.05;             // maximum damping λ (at σ = 0)
  double singular_threshold = 0.08;  // σ below which damping starts
  double rank_tolerance = 1e-8;      // σ² below which a direction counts as lost
};

// One Cartesian task on a point P fixed to a link: desired spatial velocity of P,
// [v_P (m/s); ω (rad/s)], expressed in a task frame T with orientation R_RT in the root frame
// (identity: root axes), with per-axis weights in T (0 removes the axis from the task). A task
// frame lets one constrain a single direction, e.g. the base's approach along a wall normal.
struct CartesianTask {
  int priority = 0;
  int link = -1;
  Eigen::Vector3d p_LP = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_RT = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 6, 1> velocity = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
  // Inequality task: each weighted row only asks (J q̇)_r <= velocity_r. Such rows are
  // activated (as equalities at their bound) only when the solution would violate them — an
  // active-set scheme for safety limits such as "do not approach this wall faster than k·d".
  bool upper_bound_only = false;
};

enum class IkStatus {
  kOk,           // every task achieved within bounds
  kSaturated,    // some joints were saturated; tasks may be partly achieved
  kNonFinite,    // input was not finite: returned q̇ = clamp(0)
};

struct IkResult {
  IkStatus status = IkStatus::kOk;
  int saturated_joints = 0;
  int first_saturated_q = -1;       // q index of the first joint saturated (diagnostics)
  double min_singular_value = 0.0;  // over all task levels, before damping
  double max_task_error = 0.0;      // max over levels of |J q̇ - ẋ| (weighted)
};

class DifferentialIk {
 public:
  // `max_row_tasks` < 0: room for max_tasks + num_q + 32 row tasks (joint prescriptions and
  // distance constraints).
  DifferentialIk(const KinematicModel& model, const DifferentialIkParams& params, int max_tasks, int max_row_tasks = -1);

  void ClearTasks() {
    num_tasks_ = 0;
    num_row_tasks_ = 0;
  }
  // Returns false (and ignores the task) when max_tasks is reached or when the level of its
  // priority would exceed kMaxLevelRows rows.
  bool AddTask(const CartesianTask& task);
  // A task given directly as one row: row · q̇ = value (or <= value when upper_bound_only), e.g.
  // a distance constraint between two links. Returns false (ignored) when the row storage or
  // the level limit is full, or `row` has the wrong size.
  bool AddRowTask(int priority, const Eigen::Ref<const Eigen::RowVectorXd>& row, double value, bool upper_bound_only);
  // Lowest-priority joint-space velocity (num_q) and per-joint weights in [0, 1].
  void SetPosture(const Eigen::Ref<const Eigen::VectorXd>& qdot_posture,
                  const Eigen::Ref<const Eigen::VectorXd>& weights);

  // Solves for q̇ (num_q) from kinematic data at the current q and velocity bounds.
  IkResult Solve(const KinematicData& data, const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper, Eigen::Ref<Eigen::VectorXd> qdot);

  const DifferentialIkParams& params() const { return params_; }
  int num_tasks() const { return num_tasks_; }

 private:
  // Builds J and ẋ rows for all tasks, grouped by priority (stable order).
  void BuildRows(const KinematicData& data);
  // One pass of the cascade with the current free set; fills qdot_, returns max task error.
  double SolveCascade(IkResult* result);
  // Saturation rounds (SNS) for the current set of active rows; returns the max task error.
  double SolveWithSaturation(const Eigen::Ref<const Eigen::VectorXd>& lower,
                             const Eigen::Ref<const Eigen::VectorXd>& upper, IkResult* result);

  const KinematicModel& model_;
  DifferentialIkParams params_;
  int max_tasks_;
  int max_row_tasks_;
  int num_tasks_ = 0;
  std::vector<CartesianTask> tasks_;
  struct RowTask {
    int priority = 0;
    double value = 0.0;
    bool upper_bound_only = false;
  };
  std::vector<RowTask> row_tasks_;
  Eigen::MatrixXd row_task_rows_;  // max_tasks x num_q
  int num_row_tasks_ = 0;
  Eigen::VectorXd posture_qdot_, posture_weights_;

  // Rows of one priority level are bounded at compile time so the eigen-solver never allocates.
  static constexpr int kMaxLevelRows = 24;
  using LevelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLevelRows, kMaxLevelRows>;

  // Scratch, sized at construction.
  int num_rows_ = 0;
  std::vector<int> level_begin_;  // row index where each level starts; last = num_rows_
  Eigen::MatrixXd J_all_;        // (6 max_tasks) x num_q
  Eigen::VectorXd xdot_all_;     // 6 max_tasks
  Eigen::MatrixXd J6_;           // 6 x num_q scratch for one task
  Eigen::MatrixXd scratch_rows_; // 3 x num_q
  Eigen::MatrixXd A_, AtU_;
  using LevelVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLevelRows, 1>;
  LevelMatrix AAt_;
  Eigen::SelfAdjointEigenSolver<LevelMatrix> eigen_solver_;
  Eigen::LLT<LevelMatrix> llt_;
  LevelVector v_, w_;
  Eigen::VectorXd e_, y_, scratch_q_, scratch2_q_;
  Eigen::MatrixXd X_;  // kMaxLevelRows x num_q: row space of the last solved level
  Eigen::MatrixXd P_;
  Eigen::VectorXd qdot_, fixed_qdot_;
  std::vector<char> free_;
  std::vector<char> row_one_sided_, row_active_;  // per row
  std::vector<int> order_;
};

}  // namespace marionette
