#include "marionette/planning/collision_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "occupancy_tree.h"

namespace marionette::planning {
namespace {

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  bool Overlaps(const Aabb& o) const { return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all(); }
  void Add(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

// Movable joints on the tree path between two links.
int JointDistance(const KinematicModel& model, int a, int b) {
  auto ancestors = [&](int link) {
    std::vector<std::pair<int, int>> chain;  // (link, movable joints from the start)
    int joints = 0;
    while (link >= 0) {
      chain.emplace_back(link, joints);
      const int j = model.link(link).parent_joint;
      if (j < 0) break;
      joints += model.joint(j).is_movable();
      link = model.joint(j).parent_link;
    }
    return chain;
  };
  const auto ca = ancestors(a), cb = ancestors(b);
  for (const auto& [la, da] : ca)
    for (const auto& [lb, db] : cb)
      if (la == lb) return da + db;
  return 1 << 20;
}

}  // namespace

struct CollisionScene::Impl {
  struct Capsule {
    int link = -1;
    Eigen::Vector3d a_L, b_L;
    double radius = 0.0;  // padded
    bool movable = true;  // some joint moves it (a base bolted to the table is never checked against it)
    Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  // FCL shape frame (z along the segment, centred)
    std::unique_ptr<fcl::CollisionObjectd> object;
  };
  struct Box {
    std::string name;
    std::unique_ptr<fcl::CollisionObjectd> object;
    Aabb bounds;
  };
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
  std::vector<std::pair<int, int>> self_pairs;  // capsule indices
  std::shared_ptr<octomap::OcTree> filtered;    // fast mode: cells outside the boxes
  std::unique_ptr<fcl::CollisionObjectd> octree;
  Aabb octree_bounds;
  mutable KinematicData data;
  mutable std::vector<Aabb> capsule_bounds;
  mutable int last_failure = -1;  // 0..: capsule (environment), or -(pair + 2)
  Eigen::VectorXd lower, upper;

  explicit Impl(const KinematicModel& model) : data(model) {}

  void Place(const Eigen::VectorXd& q, const KinematicModel& model) const {
    ForwardKinematics(model, q, &data);
    for (std::size_t i = 0; i < capsules.size(); ++i) {
      const Capsule& c = capsules[i];
      const RigidTransform& X = data.X_RL[c.link];
      Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
      X_WL.linear() = X.rotation;
      X_WL.translation() = X.translation;
      c.object->setTransform(X_WL * c.X_LG);
      c.object->computeAABB();
      Aabb b;
      b.Add(X * c.a_L);
      b.Add(X * c.b_L);
      b.min.array() -= c.radius;
      b.max.array() += c.radius;
      capsule_bounds[i] = b;
    }
  }
  static bool Collide(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(a, b, request, result) > 0;
  }
};

CollisionScene::CollisionScene(const KinematicModel& model, std::vector<BodyCapsule> capsules,
                               const CollisionSceneParams& params, const OccupancyMap* map)
    : model_(model), params_(params), map_(map), impl_(std::make_unique<Impl>(model)) {
  if (!(params.padding_m >= 0)) throw std::invalid_argument("CollisionScene: padding_m >= 0 expected");
  Impl& I = *impl_;
  I.lower = model.LowerLimits();
  I.upper = model.UpperLimits();
  for (std::size_t i = 0; i < capsules.size(); ++i) {
    const BodyCapsule& c = capsules[i];
    if (c.link < 0 || c.link >= model.num_links())
      throw std::invalid_argument("CollisionScene: capsule " + std::to_string(i) + " is on link " + std::to_string(c.link) +
                                  ", which the model does not have");
    if (!(c.radius >= 0) || !c.a_L.allFinite() || !c.b_L.allFinite())
      throw std::invalid_argument("CollisionScene: capsule " + std::to_string(i) + ": finite ends and radius >= 0 expected");
    Impl::Capsule k;
    k.link = c.link;
    k.a_L = c.a_L;
    k.b_L = c.b_L;
    k.radius = c.radius + params.padding_m;
    k.movable = !model.ChainQIndices(c.link).empty();
    const Eigen::Vector3d axis = c.b_L - c.a_L;
    const double length = axis.norm();
    k.X_LG.translation() = 0.5 * (c.a_L + c.b_L);
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (length > 1e-9) {
      k.X_LG.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
      shape = std::make_shared<fcl::Capsuled>(k.radius, length);
    } else {
      shape = std::make_shared<fcl::Sphered>(k.radius);
    }
    k.object = std::make_unique<fcl::CollisionObjectd>(shape);
    I.capsules.push_back(std::move(k));
  }
  I.capsule_bounds.resize(I.capsules.size());
  for (const RestrictedBox& b : params.boxes) {
    if (!((b.half_size.array() > 0).all()) || !b.half_size.allFinite() || !b.X_WB.matrix().allFinite())
      throw std::invalid_argument("CollisionScene: restricted box '" + b.name + "': half sizes > 0 and a finite pose expected");
    Impl::Box box;
    box.name = b.name;
    box.object = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(2.0 * b.half_size), b.X_WB);
    box.object->computeAABB();
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
      box.bounds.Add(b.X_WB * s.cwiseProduct(b.half_size));
    }
    I.boxes.push_back(std::move(box));
  }
  // Self-collision pairs: links more than one movable joint apart that do not touch in every
  // reference configuration.
  std::vector<Eigen::VectorXd> references = params.reference_configurations;
  if (references.empty()) references.push_back(Eigen::VectorXd::Zero(model.num_q()));
  for (std::size_t r = 0; r < references.size(); ++r)
    if (references[r].size() != model.num_q() || !references[r].allFinite())
      throw std::invalid_argument("CollisionScene: reference configuration " + std::to_string(r) + ": " +
                                  std::to_string(model.num_q()) + " finite values expected");
  std::vector<std::pair<int, int>> candidates;
  for (std::size_t i = 0; i < I.capsules.size(); ++i)
    for (std::size_t j = i + 1; j < I.capsules.size(); ++j)
      if (I.capsules[i].link != I.capsules[j].link && JointDistance(model, I.capsules[i].link, I.capsules[j].link) > 1)
        candidates.emplace_back(static_cast<int>(i), static_cast<int>(j));
  std::vector<int> touching(candidates.size(), 0);
  for (const Eigen::VectorXd& q : references) {
    I.Place(q, model);
    for (std::size_t p = 0; p < candidates.size(); ++p)
      touching[p] += Impl::Collide(I.capsules[candidates[p].first].object.get(), I.capsules[candidates[p].second].object.get());
  }
  for (std::size_t p = 0; p < candidates.size(); ++p)
    if (touching[p] < static_cast<int>(references.size())) I.self_pairs.push_back(candidates[p]);
  Refresh();
}

CollisionScene::~CollisionScene() = default;

int CollisionScene::enabled_self_pairs() const { return static_cast<int>(impl_->self_pairs.size()); }

bool CollisionScene::Refresh() {
  if (map_ == nullptr || map_->revision() == map_revision_) return false;
  map_revision_ = map_->revision();
  Impl& I = *impl_;
  const std::shared_ptr<octomap::OcTree>& source = map_->tree().octree;
  I.octree_bounds = Aabb();
  octree_cells_ = 0;
  if (!params_.fast) {
    const double res = source->getResolution();
    for (const OccupiedCell& c : map_->OccupiedCells()) octree_cells_ += static_cast<int>(std::pow(std::lround(c.size_m / res), 3));
    I.octree = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(source));
    return true;
  }
  // Fast: a copy without the cells inside restricted boxes; pruned blocks are split into cells.
  const double res = source->getResolution();
  I.filtered = std::make_shared<octomap::OcTree>(res);
  I.filtered->setProbHit(source->getProbHit());
  auto inside_a_box = [&](const Eigen::Vector3d& c_W) {
    for (const RestrictedBox& b : params_.boxes) {
      const Eigen::Matrix3d R_BW = b.X_WB.linear().transpose();
      const Eigen::Vector3d c_B = R_BW * (c_W - b.X_WB.translation());
      // The cell's half extent along the box's axes (a cube turned into the box frame).
      const Eigen::Vector3d extent = 0.5 * res * R_BW.cwiseAbs().rowwise().sum();
      if ((c_B.cwiseAbs().array() + extent.array() <= b.half_size.array() + 1e-9).all()) return true;
    }
    return false;
  };
  for (const OccupiedCell& cell : map_->OccupiedCells()) {
    const int n = std::max(1, static_cast<int>(std::lround(cell.size_m / res)));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d c = cell.center_W + res * (Eigen::Vector3d(i, j, k) - Eigen::Vector3d::Constant(0.5 * (n - 1)));
          if (inside_a_box(c)) continue;
          I.filtered->updateNode(octomap::point3d(c.x(), c.y(), c.z()), true);
          I.octree_bounds.Add(c - Eigen::Vector3d::Constant(0.5 * res));
          I.octree_bounds.Add(c + Eigen::Vector3d::Constant(0.5 * res));
          ++octree_cells_;
        }
  }
  I.octree = octree_cells_ > 0 ? std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(I.filtered)) : nullptr;
  return true;
}

bool CollisionScene::IsValid(const Eigen::VectorXd& q) const {
  ++checks_;
  Impl& I = *impl_;
  for (int j = 0; j < q.size(); ++j)
    if (!(q[j] >= I.lower[j] && q[j] <= I.upper[j])) return false;
  I.Place(q, model_);
  auto environment = [&](int c) {
    const Impl::Capsule& k = I.capsules[c];
    if (!k.movable) return false;
    for (const Impl::Box& b : I.boxes) {
      if (params_.fast && !I.capsule_bounds[c].Overlaps(b.bounds)) continue;
      if (Impl::Collide(k.object.get(), b.object.get())) return true;
    }
    if (I.octree && (!params_.fast || I.capsule_bounds[c].Overlaps(I.octree_bounds)))
      if (Impl::Collide(k.object.get(), I.octree.get())) return true;
    return false;
  };
  auto self = [&](int p) {
    const auto& [a, b] = I.self_pairs[p];
    if (params_.fast && !I.capsule_bounds[a].Overlaps(I.capsule_bounds[b])) return false;
    return Impl::Collide(I.capsules[a].object.get(), I.capsules[b].object.get());
  };
  if (params_.fast && I.last_failure != -1) {
    const bool hit = I.last_failure >= 0 ? environment(I.last_failure) : self(-I.last_failure - 2);
    if (hit) return false;
  }
  for (int c = 0; c < static_cast<int>(I.capsules.size()); ++c)
    if (environment(c)) {
      I.last_failure = c;
      return false;
    }
  for (int p = 0; p < static_cast<int>(I.self_pairs.size()); ++p)
    if (self(p)) {
      I.last_failure = -p - 2;
      return false;
    }
  return true;
}

std::string CollisionScene::Explain(const Eigen::VectorXd& q) const {
  Impl& I = *impl_;
  for (int j = 0; j < q.size(); ++j)
    if (!(q[j] >= I.lower[j] && q[j] <= I.upper[j]))
      return "joint '" + model_.joint(model_.movable_joints()[j]).name + "' outside its limits";
  I.Place(q, model_);
  for (const Impl::Capsule& k : I.capsules) {
    if (!k.movable) continue;
    const std::string link = "link '" + model_.link(k.link).name + "'";
    for (const Impl::Box& b : I.boxes)
      if (Impl::Collide(k.object.get(), b.object.get())) return link + " in restricted box '" + b.name + "'";
    if (I.octree && Impl::Collide(k.object.get(), I.octree.get())) return link + " in an occupied cell";
  }
  for (const auto& [a, b] : I.self_pairs)
    if (Impl::Collide(I.capsules[a].object.get(), I.capsules[b].object.get()))
      return "self-collision: link '" + model_.link(I.capsules[a].link).name + "' with link '" +
             model_.link(I.capsules[b].link).name + "'";
  return "";
}

}  // namespace marionette::planning
