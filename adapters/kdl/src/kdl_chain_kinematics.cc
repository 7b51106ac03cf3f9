#include "marionette/kdl/kdl_chain_kinematics.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include "kdl_tree.h"

namespace marionette {

using kdl_internal::ExtractChain;
using kdl_internal::ToKdl;
using kdl_internal::TreeFromUrdfFile;
using kdl_internal::TreeFromUrdfString;

struct KdlChainKinematics::Impl {
  // The solvers keep a reference to `chain`; Impl lives on the heap and never moves.
  explicit Impl(kdl_internal::ExtractedChain&& extracted)
      : base_link(std::move(extracted.base_link)),
        tip_link(std::move(extracted.tip_link)),
        chain(std::move(extracted.chain)),
        fk_solver(chain),
        jacobian_solver(chain),
        q(chain.getNrOfJoints()),
        jacobian(chain.getNrOfJoints()) {
    for (unsigned int i = 0; i < chain.getNrOfSegments(); ++i) {
      const KDL::Joint& joint = chain.getSegment(i).getJoint();
      if (joint.getType() != KDL::Joint::None) joint_names.push_back(joint.getName());
    }
  }

  void SetQ(const Eigen::VectorXd& q_chain, const char* caller) {
    if (q_chain.size() != q.data.size()) {
      std::fprintf(stderr, "KdlChainKinematics::%s: q_chain has size %ld, the chain %s -> %s has %ld joints\n",
                   caller, static_cast<long>(q_chain.size()), base_link.c_str(), tip_link.c_str(),
                   static_cast<long>(q.data.size()));
      std::abort();
    }
    q.data = q_chain;  // same size: no allocation
  }

  static void CheckSolver(int status, const char* what) {
    if (status < 0) {
      std::fprintf(stderr, "KdlChainKinematics: KDL %s failed with error %d\n", what, status);
      std::abort();
    }
  }

  void Fk(Eigen::Matrix3d* R, Eigen::Vector3d* p) {
    CheckSolver(fk_solver.JntToCart(q, frame), "ChainFkSolverPos_recursive::JntToCart");
    // KDL::Rotation::data is row-major.
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) (*R)(r, c) = frame.M.data[3 * r + c];
      (*p)(r) = frame.p.data[r];
    }
  }

  void Jac(Eigen::Matrix<double, 6, Eigen::Dynamic>* J) {
    CheckSolver(jacobian_solver.JntToJac(q, jacobian), "ChainJntToJacSolver::JntToJac");
    *J = jacobian.data;
  }

  std::string base_link;
  std::string tip_link;
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk_solver;
  KDL::ChainJntToJacSolver jacobian_solver;
  std::vector<std::string> joint_names;
  // Scratch, sized at construction.
  KDL::JntArray q;
  KDL::Jacobian jacobian;
  KDL::Frame frame;
};

KdlChainKinematics::KdlChainKinematics(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

KdlChainKinematics::KdlChainKinematics(const KinematicModel& model, std::string_view base_link,
                                       std::string_view tip_link) {
  const KDL::Tree tree = kdl_internal::TreeFromModel(model, /*with_inertia=*/false);
  impl_ = std::make_unique<Impl>(ExtractChain(tree, base_link, tip_link, "KinematicModel"));
}

KdlChainKinematics KdlChainKinematics::FromUrdfFile(const std::filesystem::path& path,
                                                    std::string_view base_link,
                                                    std::string_view tip_link) {
  const KDL::Tree tree = TreeFromUrdfFile(path);
  return KdlChainKinematics(std::make_unique<Impl>(ExtractChain(tree, base_link, tip_link, path.string())));
}

KdlChainKinematics KdlChainKinematics::FromUrdfString(const std::string& xml, std::string_view base_link,
                                                      std::string_view tip_link,
                                                      std::string_view source_name) {
  const KDL::Tree tree = TreeFromUrdfString(xml, source_name);
  return KdlChainKinematics(
      std::make_unique<Impl>(ExtractChain(tree, base_link, tip_link, std::string(source_name))));
}

KdlChainKinematics::KdlChainKinematics(KdlChainKinematics&&) noexcept = default;
KdlChainKinematics& KdlChainKinematics::operator=(KdlChainKinematics&&) noexcept = default;
KdlChainKinematics::~KdlChainKinematics() = default;

int KdlChainKinematics::num_joints() const { return static_cast<int>(impl_->joint_names.size()); }

const std::vector<std::string>& KdlChainKinematics::joint_names() const { return impl_->joint_names; }

const std::string& KdlChainKinematics::base_link() const { return impl_->base_link; }

const std::string& KdlChainKinematics::tip_link() const { return impl_->tip_link; }

void KdlChainKinematics::ForwardKinematics(const Eigen::VectorXd& q_chain, Eigen::Matrix3d* R,
                                           Eigen::Vector3d* p) {
  impl_->SetQ(q_chain, "ForwardKinematics");
  impl_->Fk(R, p);
}

void KdlChainKinematics::Jacobian(const Eigen::VectorXd& q_chain,
                                  Eigen::Matrix<double, 6, Eigen::Dynamic>* J) {
  impl_->SetQ(q_chain, "Jacobian");
  impl_->Jac(J);
}

void KdlChainKinematics::FkAndJacobian(const Eigen::VectorXd& q_chain, Eigen::Matrix3d* R,
                                       Eigen::Vector3d* p, Eigen::Matrix<double, 6, Eigen::Dynamic>* J) {
  impl_->SetQ(q_chain, "FkAndJacobian");
  impl_->Fk(R, p);
  impl_->Jac(J);
}

}  // namespace marionette
