#include "marionette/kdl/kdl_chain_dynamics.h"

#include <cstdio>
#include <cstdlib>
#include <utility>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "kdl_tree.h"

namespace marionette {
namespace {

void Check(int status, const char* what) {
  if (status < 0) {
    std::fprintf(stderr, "marionette::kdl: KDL %s failed with error %d\n", what, status);
    std::abort();
  }
}

void Copy(const Eigen::VectorXd& from, KDL::JntArray* to, const char* what) {
  if (from.size() != to->data.size()) {
    std::fprintf(stderr, "marionette::kdl: %s has size %ld, the model has %ld joints\n", what,
                 static_cast<long>(from.size()), static_cast<long>(to->data.size()));
    std::abort();
  }
  to->data = from;  // same size: no allocation
}

}  // namespace

struct KdlChainDynamics::Impl {
  // The solvers keep a reference to `chain`; Impl lives on the heap and never moves.
  Impl(kdl_internal::ExtractedChain&& extracted, const Eigen::Vector3d& g)
      : chain(std::move(extracted.chain)),
        rne(chain, kdl_internal::ToKdl(g)),
        params(chain, kdl_internal::ToKdl(g)),
        q(chain.getNrOfJoints()),
        v(chain.getNrOfJoints()),
        a(chain.getNrOfJoints()),
        out(chain.getNrOfJoints()),
        mass(chain.getNrOfJoints()),
        wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {
    for (unsigned int i = 0; i < chain.getNrOfSegments(); ++i) {
      const KDL::Joint& joint = chain.getSegment(i).getJoint();
      if (joint.getType() != KDL::Joint::None) joint_names.push_back(joint.getName());
    }
  }

  KDL::Chain chain;
  KDL::ChainIdSolver_RNE rne;
  KDL::ChainDynParam params;
  KDL::JntArray q, v, a, out;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Wrenches wrenches;
  std::vector<std::string> joint_names;
};

KdlChainDynamics::KdlChainDynamics(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KdlChainDynamics::KdlChainDynamics(KdlChainDynamics&&) noexcept = default;
KdlChainDynamics& KdlChainDynamics::operator=(KdlChainDynamics&&) noexcept = default;
KdlChainDynamics::~KdlChainDynamics() = default;

KdlChainDynamics::KdlChainDynamics(const KinematicModel& model, std::string_view base_link, std::string_view tip_link,
                                   const Eigen::Vector3d& gravity_B) {
  const KDL::Tree tree = kdl_internal::TreeFromModel(model, /*with_inertia=*/true);
  impl_ = std::make_unique<Impl>(kdl_internal::ExtractChain(tree, base_link, tip_link, "KinematicModel"), gravity_B);
}

KdlChainDynamics KdlChainDynamics::FromUrdfFile(const std::filesystem::path& path, std::string_view base_link,
                                                std::string_view tip_link, const Eigen::Vector3d& gravity_B) {
  const KDL::Tree tree = kdl_internal::TreeFromUrdfFile(path);
  return KdlChainDynamics(
      std::make_unique<Impl>(kdl_internal::ExtractChain(tree, base_link, tip_link, path.string()), gravity_B));
}

int KdlChainDynamics::num_joints() const { return static_cast<int>(impl_->joint_names.size()); }
const std::vector<std::string>& KdlChainDynamics::joint_names() const { return impl_->joint_names; }

void KdlChainDynamics::InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                       const Eigen::VectorXd& a, Eigen::VectorXd* tau) {
  Impl& I = *impl_;
  Copy(q, &I.q, "q");
  Copy(v, &I.v, "v");
  Copy(a, &I.a, "a");
  Check(I.rne.CartToJnt(I.q, I.v, I.a, I.wrenches, I.out), "ChainIdSolver_RNE::CartToJnt");
  *tau = I.out.data;
}

void KdlChainDynamics::MassMatrix(const Eigen::VectorXd& q, Eigen::MatrixXd* M) {
  Impl& I = *impl_;
  Copy(q, &I.q, "q");
  Check(I.params.JntToMass(I.q, I.mass), "ChainDynParam::JntToMass");
  *M = I.mass.data;
}

void KdlChainDynamics::Coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd* c) {
  Impl& I = *impl_;
  Copy(q, &I.q, "q");
  Copy(v, &I.v, "v");
  Check(I.params.JntToCoriolis(I.q, I.v, I.out), "ChainDynParam::JntToCoriolis");
  *c = I.out.data;
}

void KdlChainDynamics::Gravity(const Eigen::VectorXd& q, Eigen::VectorXd* g) {
  Impl& I = *impl_;
  Copy(q, &I.q, "q");
  Check(I.params.JntToGravity(I.q, I.out), "ChainDynParam::JntToGravity");
  *g = I.out.data;
}

struct KdlTreeInverseDynamics::Impl {
  Impl(KDL::Tree&& t, const Eigen::Vector3d& g)
      : tree(std::move(t)),
        rne(tree, kdl_internal::ToKdl(g)),
        q(tree.getNrOfJoints()),
        v(tree.getNrOfJoints()),
        a(tree.getNrOfJoints()),
        out(tree.getNrOfJoints()),
        joint_names(tree.getNrOfJoints()) {
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& joint = GetTreeElementSegment(element).getJoint();
      if (joint.getType() != KDL::Joint::None) joint_names[GetTreeElementQNr(element)] = joint.getName();
    }
  }

  KDL::Tree tree;
  KDL::TreeIdSolver_RNE rne;
  KDL::JntArray q, v, a, out;
  KDL::WrenchMap wrenches;  // none
  std::vector<std::string> joint_names;
};

KdlTreeInverseDynamics::KdlTreeInverseDynamics(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KdlTreeInverseDynamics::KdlTreeInverseDynamics(KdlTreeInverseDynamics&&) noexcept = default;
KdlTreeInverseDynamics& KdlTreeInverseDynamics::operator=(KdlTreeInverseDynamics&&) noexcept = default;
KdlTreeInverseDynamics::~KdlTreeInverseDynamics() = default;

KdlTreeInverseDynamics::KdlTreeInverseDynamics(const KinematicModel& model, const Eigen::Vector3d& gravity_root)
    : impl_(std::make_unique<Impl>(kdl_internal::TreeFromModel(model, /*with_inertia=*/true), gravity_root)) {}

KdlTreeInverseDynamics KdlTreeInverseDynamics::FromUrdfFile(const std::filesystem::path& path,
                                                            const Eigen::Vector3d& gravity_root) {
  return KdlTreeInverseDynamics(std::make_unique<Impl>(kdl_internal::TreeFromUrdfFile(path), gravity_root));
}

const std::vector<std::string>& KdlTreeInverseDynamics::joint_names() const { return impl_->joint_names; }

void KdlTreeInverseDynamics::InverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                             const Eigen::VectorXd& a, Eigen::VectorXd* tau) {
  Impl& I = *impl_;
  Copy(q, &I.q, "q");
  Copy(v, &I.v, "v");
  Copy(a, &I.a, "a");
  Check(I.rne.CartToJnt(I.q, I.v, I.a, I.wrenches, I.out), "TreeIdSolver_RNE::CartToJnt");
  *tau = I.out.data;
}

}  // namespace marionette
