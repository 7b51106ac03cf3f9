#include "marionette/planning/arm_planner.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace marionette::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <typename P>
Allocator Make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::map<std::string, Allocator>& Planners() {
  static const std::map<std::string, Allocator> planners = {
      {"RRTConnect", Make<og::RRTConnect>()}, {"RRT", Make<og::RRT>()}, {"RRTstar", Make<og::RRTstar>()},
      {"RRTsharp", Make<og::RRTsharp>()}, {"InformedRRTstar", Make<og::InformedRRTstar>()},
      {"LazyRRT", Make<og::LazyRRT>()}, {"TRRT", Make<og::TRRT>()}, {"BiTRRT", Make<og::BiTRRT>()},
      {"LBTRRT", Make<og::LBTRRT>()}, {"PRM", Make<og::PRM>()}, {"PRMstar", Make<og::PRMstar>()},
      {"LazyPRM", Make<og::LazyPRM>()}, {"LazyPRMstar", Make<og::LazyPRMstar>()}, {"EST", Make<og::EST>()},
      {"BiEST", Make<og::BiEST>()}, {"SBL", Make<og::SBL>()}, {"KPIECE1", Make<og::KPIECE1>()},
      {"BKPIECE1", Make<og::BKPIECE1>()}, {"LBKPIECE1", Make<og::LBKPIECE1>()}, {"STRIDE", Make<og::STRIDE>()},
      {"PDST", Make<og::PDST>()}, {"FMT", Make<og::FMT>()}, {"BFMT", Make<og::BFMT>()},
      {"BITstar", Make<og::BITstar>()},
  };
  return planners;
}

double Ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kUnreachable: return "unreachable";
    case PlanStatus::kInvalidGoal: return "invalid_goal";
    case PlanStatus::kNoPlan: return "no_plan";
  }
  return "?";
}

std::vector<std::string> ArmPlanner::PlannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, allocator] : Planners()) names.push_back(name);
  return names;
}

struct ArmPlanner::Impl {
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  Allocator allocate;
  Eigen::VectorXd q_work;  // full configuration the checker fills
  std::unique_ptr<PoseIk> ik;
  std::mt19937_64 rng;
};

ArmPlanner::ArmPlanner(CollisionScene* scene, std::vector<int> planned_q, ArmPlannerParams params)
    : scene_(scene), planned_q_(std::move(planned_q)), params_(std::move(params)), impl_(std::make_unique<Impl>()) {
  if (scene_ == nullptr) throw std::invalid_argument("ArmPlanner: a collision scene is required");
  const KinematicModel& model = scene_->model();
  const int n = static_cast<int>(planned_q_.size());
  if (n == 0) throw std::invalid_argument("ArmPlanner: at least one planned joint expected");
  const auto it = Planners().find(params_.planner);
  if (it == Planners().end()) {
    std::string known;
    for (const std::string& name : PlannerNames()) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("ArmPlanner: planner '" + params_.planner + "' unknown; expected one of " + known);
  }
  if (params_.velocity_limit.size() != n || params_.acceleration_limit.size() != n ||
      !((params_.velocity_limit.array() > 0).all()) || !((params_.acceleration_limit.array() > 0).all()) ||
      !params_.velocity_limit.allFinite() || !params_.acceleration_limit.allFinite())
    throw std::invalid_argument("ArmPlanner: " + std::to_string(n) + " finite velocity and acceleration limits > 0 expected");
  if (!(params_.time_limit_s > 0) || !(params_.check_resolution_rad > 0) || !(params_.velocity_scale > 0) ||
      params_.velocity_scale > 1 || !(params_.start_repair_rad >= 0))
    throw std::invalid_argument("ArmPlanner: time_limit_s > 0, check_resolution_rad > 0, 0 < velocity_scale <= 1 and "
                                "start_repair_rad >= 0 expected");
  if (params_.tool_link >= model.num_links())
    throw std::invalid_argument("ArmPlanner: tool link " + std::to_string(params_.tool_link) + " is not in the model");
  if (!(params_.start_lift_m >= 0)) throw std::invalid_argument("ArmPlanner: start_lift_m >= 0 expected");
  impl_->allocate = it->second;
  static std::once_flag seeded;
  std::call_once(seeded, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(params_.seed);  // before the first OMPL random number of the process
  });
  impl_->rng.seed(params_.seed);
  const Eigen::VectorXd lower = model.LowerLimits(), upper = model.UpperLimits();
  impl_->space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int k = 0; k < n; ++k) {
    const int q = planned_q_[k];
    if (q < 0 || q >= model.num_q()) throw std::invalid_argument("ArmPlanner: q index " + std::to_string(q) + " is not in the model");
    bounds.setLow(k, std::isfinite(lower[q]) ? lower[q] : -M_PI);
    bounds.setHigh(k, std::isfinite(upper[q]) ? upper[q] : M_PI);
  }
  impl_->space->setBounds(bounds);
  impl_->si = std::make_shared<ob::SpaceInformation>(impl_->space);
  impl_->q_work = Eigen::VectorXd::Zero(model.num_q());
  impl_->si->setStateValidityChecker([this](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t k = 0; k < planned_q_.size(); ++k) impl_->q_work[planned_q_[k]] = v->values[k];
    return scene_->IsValid(impl_->q_work);
  });
  // OMPL's resolution is a fraction of the space's extent, along the L2 distance: an L2 step of
  // check_resolution_rad moves no joint more than that.
  impl_->si->setStateValidityCheckingResolution(params_.check_resolution_rad / impl_->space->getMaximumExtent());
  impl_->si->setup();
  if (params_.tool_link >= 0) {
    PoseIkParams ik = params_.ik;
    ik.seed = params_.seed * 7919 + 11;
    impl_->ik = std::make_unique<PoseIk>(model, planned_q_, params_.tool_link, params_.X_LT, ik);
  }
}

ArmPlanner::~ArmPlanner() = default;

PlanResult ArmPlanner::PlanToPose(const Eigen::VectorXd& q_start, const RigidTransform& X_WG, double start_time_s) {
  PlanResult result;
  const auto t0 = std::chrono::steady_clock::now();
  if (!impl_->ik) {
    result.message = "PlanToPose needs the planner's tool frame (ArmPlannerParams::tool_link)";
    return result;
  }
  scene_->Refresh();
  scene_->ResetChecks();
  Eigen::VectorXd q_goal;
  const PoseIkStatus status = impl_->ik->Solve(q_start, X_WG, [&](const Eigen::VectorXd& q) { return scene_->IsValid(q); }, &q_goal);
  const double ik_ms = Ms(t0);
  if (status != PoseIkStatus::kSolved) {
    result.ik_ms = ik_ms;
    result.status = status == PoseIkStatus::kUnreachable ? PlanStatus::kUnreachable : PlanStatus::kInvalidGoal;
    result.message = status == PoseIkStatus::kUnreachable
                         ? "no joint configuration reaches the goal pose (outside the arm's reach or limits)"
                         : "every joint configuration at the goal pose is in collision, in a restricted box or singular";
    result.collision_checks = scene_->checks();
    result.total_ms = Ms(t0);
    return result;
  }
  const long ik_checks = scene_->checks();
  result = PlanToJoints(q_start, q_goal, start_time_s);
  result.ik_ms = ik_ms;
  result.collision_checks += ik_checks;
  result.total_ms = Ms(t0);
  return result;
}

PlanResult ArmPlanner::PlanToJoints(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal, double start_time_s) {
  PlanResult result;
  const auto t0 = std::chrono::steady_clock::now();
  const KinematicModel& model = scene_->model();
  const int n = static_cast<int>(planned_q_.size());
  scene_->Refresh();
  const long checks_before = scene_->checks();
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.collision_checks = scene_->checks() - checks_before;
    result.total_ms = Ms(t0);
    return result;
  };
  if (q_start.size() != model.num_q() || q_goal.size() != model.num_q() || !q_start.allFinite() || !q_goal.allFinite())
    return finish(PlanStatus::kInvalidGoal, "start and goal need " + std::to_string(model.num_q()) + " finite joint values");
  Eigen::VectorXd goal = q_start;
  for (int q : planned_q_) goal[q] = q_goal[q];
  result.q_goal = goal;
  if (!scene_->IsValid(goal)) return finish(PlanStatus::kInvalidGoal, "goal invalid: " + scene_->Explain(goal));

  std::vector<Eigen::VectorXd> prefix;  // planned joints
  auto planned = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd v(n);
    for (int k = 0; k < n; ++k) v[k] = q[planned_q_[k]];
    return v;
  };
  Eigen::VectorXd start = q_start;
  if (!scene_->IsValid(start)) {
    bool repaired = false;
    // Start repair, first a straight lift of the tool (PoseIk from the start: the nearest
    // solution, i.e. the same arm configuration family), then random neighbourhoods.
    if (impl_->ik) {
      KinematicData data(model);
      ForwardKinematics(model, q_start, &data);
      const RigidTransform X_WT = FramePose(data, params_.tool_link, params_.X_LT);
      for (double lift = 0.01; lift <= params_.start_lift_m + 1e-9 && !repaired; lift += 0.01) {
        RigidTransform X = X_WT;
        X.translation.z() += lift;
        Eigen::VectorXd q_lift;
        if (impl_->ik->Solve(q_start, X, {}, &q_lift) != PoseIkStatus::kSolved) continue;
        if ((q_lift - q_start).cwiseAbs().maxCoeff() > 0.5 || !scene_->IsValid(q_lift)) continue;
        prefix.push_back(planned(q_start));
        start = q_lift;
        repaired = true;
      }
    }
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int attempt = 1; !repaired && attempt <= 200 && params_.start_repair_rad > 0; ++attempt) {
      const double radius = params_.start_repair_rad * attempt / 200.0;
      Eigen::VectorXd candidate = q_start;
      for (int q : planned_q_) candidate[q] += radius * unit(impl_->rng);
      if (scene_->IsValid(candidate)) {
        prefix.push_back(planned(q_start));
        start = candidate;
        repaired = true;
      }
    }
    if (!repaired) return finish(PlanStatus::kInvalidStart, "start invalid: " + scene_->Explain(q_start));
    result.start_repaired = true;
  }
  impl_->q_work = start;  // the joints the planner does not move keep their start values

  ob::ScopedState<ob::RealVectorStateSpace> s(impl_->space), g(impl_->space);
  for (int k = 0; k < n; ++k) {
    s[k] = start[planned_q_[k]];
    g[k] = goal[planned_q_[k]];
  }
  og::PathGeometric path(impl_->si);
  const auto t_plan = std::chrono::steady_clock::now();
  if (params_.try_direct && impl_->si->checkMotion(s.get(), g.get())) {
    path.append(s.get());
    path.append(g.get());
    result.direct = true;
  } else {
    auto pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
    pdef->setStartAndGoalStates(s, g);
    ob::PlannerPtr planner = impl_->allocate(impl_->si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(params_.time_limit_s));
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->getSolutionPath()) {
      result.plan_ms = Ms(t_plan);
      return finish(PlanStatus::kNoPlan, std::string("no collision-free path found by ") + params_.planner + " in " +
                                             std::to_string(params_.time_limit_s) + " s (" + status.asString() + ")");
    }
    path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  }
  result.plan_ms = Ms(t_plan);
  result.raw_waypoints = static_cast<int>(path.getStateCount());
  const auto t_simplify = std::chrono::steady_clock::now();
  if (!result.direct && path.getStateCount() > 2) {
    og::PathSimplifier simplifier(impl_->si);
    if (params_.simplify_time_s < 0) {
      simplifier.simplifyMax(path);
    } else {
      const auto deadline = t_simplify + std::chrono::duration<double>(params_.simplify_time_s);
      bool more = simplifier.reduceVertices(path);
      for (int round = 0; round < 8 && std::chrono::steady_clock::now() < deadline; ++round) {
        more = simplifier.shortcutPath(path) || more;
        if (!more) break;
        more = simplifier.reduceVertices(path);
      }
    }
  }
  result.simplify_ms = Ms(t_simplify);
  for (const Eigen::VectorXd& q : prefix) result.path.push_back(q);
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    result.path.push_back(Eigen::Map<const Eigen::VectorXd>(v->values, n));
  }
  result.trajectory = JointTrajectory(result.path, params_.velocity_scale * params_.velocity_limit,
                                      params_.velocity_scale * params_.acceleration_limit, start_time_s);
  return finish(PlanStatus::kSolved, "");
}

bool ArmPlanner::RemainderValid(const JointTrajectory& trajectory, double t, const Eigen::VectorXd& q_rest,
                                double* first_invalid_s) const {
  if (trajectory.empty()) return true;
  scene_->Refresh();
  const int n = static_cast<int>(planned_q_.size());
  Eigen::VectorXd q = q_rest, qp(n), qd(n);
  const double speed = (params_.velocity_scale * params_.velocity_limit).maxCoeff();
  const double dt = std::max(1e-3, params_.check_resolution_rad / speed);
  for (double time = std::max(t, trajectory.start_s());; time += dt) {
    const double at = std::min(time, trajectory.end_s());
    trajectory.Sample(at, qp, qd);
    for (int k = 0; k < n; ++k) q[planned_q_[k]] = qp[k];
    if (!scene_->IsValid(q)) {
      if (first_invalid_s) *first_invalid_s = at;
      return false;
    }
    if (at >= trajectory.end_s()) return true;
  }
}

}  // namespace marionette::planning
