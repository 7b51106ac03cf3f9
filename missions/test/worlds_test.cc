// Specification of the data models in data/worlds and data/robots, checked in simulation:
//   - every world loads and its robot holds its "home" posture without a MuJoCo warning;
//   - the CENTAURO-like model has the reference CENTAURO URDF's joint limits and arm kinematics;
//   - the assistive arm has its published mass, reach and joints, and a usable home posture;
//   - the RGB-D cameras give right-side-up, metric images whose intrinsics and pose project a
//     known point onto the pixel where it is seen;
//   - the DAGANA-like gripper really holds a box while the hand is lifted.
// Every test fails on any MuJoCo warning (mju_user_warning); the load and simulation tests also
// check MuJoCo's load-time message and its run-time warning counters.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "marionette/config/robot_config.h"
#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/simulation.h"
#include "marionette/render/mujoco_camera.h"
#include "marionette/render/offscreen_renderer.h"
#include "marionette/urdf/urdf_reader.h"

namespace marionette {
namespace {

namespace fs = std::filesystem;

const fs::path kDataDir = MARIONETTE_TEST_DATA_DIR;
const fs::path kWorldsDir = kDataDir / "worlds";
const fs::path kCentauroConfig = kDataDir / "robots/centauro_like/robot.yaml";
const fs::path kAssistiveConfig = kDataDir / "robots/assistive_arm/robot.yaml";
const fs::path kCentauroUrdf = fs::path(MARIONETTE_TEST_SHARED_DIR) / "robots/centauro/centauro_capsule.urdf";

constexpr double kHeadCameraFovyDeg = 42.5;       // CENTAURO head D435 colour camera
constexpr double kWorkspaceCameraFovyDeg = 42.5;  // assistive_table workspace camera

// ---------------------------------------------------------------------------------------------
// Helpers

std::vector<std::string> mujoco_warnings;
void RecordMujocoWarning(const char* message) { mujoco_warnings.emplace_back(message); }

// Fails the test on any message MuJoCo sends through mju_user_warning.
class NoMujocoWarningsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    mujoco_warnings.clear();
    mju_user_warning = RecordMujocoWarning;
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    for (const std::string& warning : mujoco_warnings) ADD_FAILURE() << "MuJoCo warning: " << warning;
  }
};

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Paths of the robot worlds data/worlds/*.xml, those that include a robot from data/robots
// (strings: gtest cannot print a std::filesystem::path parameter). Worlds without a robot
// (laser_lab.xml, a perception bench) are checked by their own tests.
std::vector<std::string> WorldFiles() {
  std::vector<std::string> worlds;
  for (const auto& entry : fs::directory_iterator(kWorldsDir))
    if (entry.path().extension() == ".xml" && ReadText(entry.path()).find("../robots/") != std::string::npos)
      worlds.push_back(entry.path().string());
  std::sort(worlds.begin(), worlds.end());
  return worlds;
}

// The robot.yaml of data/robots whose root body is in `model`; throws unless exactly one is.
fs::path RobotConfigFor(const mjModel* model, const fs::path& world) {
  std::vector<fs::path> matches;
  for (const auto& entry : fs::directory_iterator(kDataDir / "robots")) {
    const fs::path config_path = entry.path() / "robot.yaml";
    if (!fs::exists(config_path)) continue;
    if (mj_name2id(model, mjOBJ_BODY, LoadRobotConfig(config_path).root_body.c_str()) >= 0)
      matches.push_back(config_path);
  }
  if (matches.size() != 1)
    throw std::invalid_argument(world.string() +
                                ": expected the root body of exactly one data/robots/*/robot.yaml, found " +
                                std::to_string(matches.size()));
  return matches.front();
}

// `world`'s MJCF with `extra` (top-level elements: <asset>, <worldbody>, ...) appended, as the
// text of a file in `directory`: <include file="..."/> paths are rewritten relative to that
// directory (MuJoCo 2.2 prefixes every include, even an absolute one, with the including file's
// directory).
std::string WorldCopyWith(const fs::path& world, const std::string& extra, const fs::path& directory) {
  std::string xml = ReadText(world);
  const std::string include = "<include file=\"";
  const std::string prefix = fs::relative(world.parent_path(), directory).string() + "/";
  for (std::size_t at = xml.find(include); at != std::string::npos; at = xml.find(include, at + 1))
    if (prefix != "./") xml.insert(at + include.size(), prefix);
  const std::size_t end = xml.rfind("</mujoco>");
  if (end == std::string::npos) throw std::invalid_argument(world.string() + ": no </mujoco>");
  xml.insert(end, extra);
  return xml;
}

// A file in the temporary directory, removed when this goes out of scope.
class TemporaryFile {
 public:
  // `text(directory)` gives the contents for a file in `directory`.
  TemporaryFile(const std::string& stem, const std::function<std::string(const fs::path&)>& text)
      : path_(fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".xml")) {
    std::ofstream(path_) << text(path_.parent_path());
  }
  ~TemporaryFile() { fs::remove(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Scenario set-up without a controller: puts the robot's position-controlled joints at `q`.
void PlaceJoints(const RobotConfig& config, const Eigen::VectorXd& q, Simulation* sim) {
  for (std::size_t i = 0; i < config.joints.size(); ++i)
    sim->data()->qpos[sim->model()->jnt_qposadr[sim->JointId(config.joints[i].name)]] = q[static_cast<Eigen::Index>(i)];
  sim->Forward();
}

// Bodies of the subtree rooted at `root` (root included).
std::vector<int> SubtreeBodies(const mjModel* m, int root) {
  std::vector<int> bodies;
  for (int b = 0; b < m->nbody; ++b) {
    int a = b;
    while (a > 0 && a != root) a = m->body_parentid[a];
    if (a == root) bodies.push_back(b);
  }
  return bodies;
}

Eigen::Vector3d SitePosition(const Simulation& sim, int site) {
  return Eigen::Map<const Eigen::Vector3d>(sim.data()->site_xpos + 3 * site);
}

Eigen::Matrix3d SiteRotation(const Simulation& sim, int site) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sim.data()->site_xmat + 9 * site);
}

RigidTransform RelativePose(const KinematicData& data, int base_link, int link) {
  return data.X_RL[base_link].Inverse() * data.X_RL[link];
}

// ---------------------------------------------------------------------------------------------
// Every world: loads cleanly, and the robot holds its home posture.

class WorldTest : public NoMujocoWarningsTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(WorldTest, LoadsWithoutMujocoWarnings) {
  const fs::path world = GetParam();
  char error[1000] = "";
  mjModel* model = mj_loadXML(world.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(model, nullptr) << world << ": " << error;
  // A loaded model with a non-empty message means MuJoCo compiled it with a warning.
  EXPECT_STREQ(error, "") << world;
  mjData* data = mj_makeData(model);
  mj_forward(model, data);
  int warnings = 0;
  for (int i = 0; i < mjNWARNING; ++i) warnings += data->warning[i].number;
  EXPECT_EQ(warnings, 0) << world;
  mj_deleteData(data);
  mj_deleteModel(model);
}

// `run MISSION --video` renders "scene_camera": every world with a robot (actuators) has one.
// Collision avoidance reads distances from MuJoCo's contacts within a geom's margin. For
// cylinders and boxes MuJoCo 2.2 inflates the shapes by the margin and runs its general convex
// collision, whose distances jump (a gripper housing cylinder 8.3 cm from a table top read
// 1.9 cm one step later): geoms that carry a margin must be spheres or capsules, whose distances
// are exact.
TEST_P(WorldTest, GeomsWithAProximityMarginAreSpheresOrCapsules) {
  const Simulation sim = Simulation::LoadFile(GetParam());
  const mjModel* m = sim.model();
  for (int g = 0; g < m->ngeom; ++g) {
    // A proximity margin: reported within the margin, without force (gap > 0). Contact margins
    // of soft grasps (gap 0) act as surfaces and are not read as distances.
    if (m->geom_margin[g] <= 0 || m->geom_gap[g] <= 0 || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0))
      continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    EXPECT_TRUE(m->geom_type[g] == mjGEOM_SPHERE || m->geom_type[g] == mjGEOM_CAPSULE)
        << GetParam() << ": geom '" << (name ? name : "?") << "' (type " << m->geom_type[g] << ") has margin "
        << m->geom_margin[g];
  }
}

TEST_P(WorldTest, WorldsWithARobotHaveASceneCameraForVideos) {
  const fs::path world = GetParam();
  char error[1000] = "";
  mjModel* model = mj_loadXML(world.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(model, nullptr) << world << ": " << error;
  if (model->nu > 0) {
    EXPECT_GE(mj_name2id(model, mjOBJ_CAMERA, "scene_camera"), 0) << world;
  }
  mj_deleteModel(model);
}

TEST_P(WorldTest, RobotHoldsItsHomePostureForTwoSeconds) {
  const fs::path world = GetParam();
  const fs::path config = RobotConfigFor(Simulation::LoadFile(world).model(), world);
  SimulatedRobot robot(world, config);
  Simulation& sim = robot.sim();
  const mjModel* m = sim.model();
  const Eigen::VectorXd home = robot.config().Posture("home");
  robot.SetJointPositions(home);

  // Every joint of the robot (position-controlled, base, gripper) and where it starts.
  const int root = sim.BodyId(robot.config().root_body);
  std::vector<int> joints;
  for (int b : SubtreeBodies(m, root))
    for (int k = 0; k < m->body_jntnum[b]; ++k) joints.push_back(m->body_jntadr[b] + k);
  ASSERT_FALSE(joints.empty());
  std::vector<double> start;
  for (int j : joints) start.push_back(sim.data()->qpos[m->jnt_qposadr[j]]);
  for (std::size_t i = 0; i < robot.config().joints.size(); ++i)
    ASSERT_EQ(robot.state().q[static_cast<Eigen::Index>(i)], home[static_cast<Eigen::Index>(i)]);

  const int steps = static_cast<int>(std::lround(2.0 / robot.dt()));
  double worst = 0.0;
  std::string worst_joint;
  for (int k = 0; k < steps; ++k) {
    robot.BeginCycle();
    robot.EndCycle();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const double deviation = std::abs(sim.data()->qpos[m->jnt_qposadr[joints[i]]] - start[i]);
      if (deviation > worst) {
        worst = deviation;
        worst_joint = mj_id2name(m, mjOBJ_JOINT, joints[i]);
      }
    }
  }
  EXPECT_NEAR(sim.time(), 2.0, 1e-9);
  EXPECT_LE(worst, 2e-3) << world.filename() << ": joint '" << worst_joint << "' moved " << worst
                         << " rad (or m) from home";
  EXPECT_EQ(sim.WarningCount(), 0) << sim.WarningSummary();
}

TEST(SimulatedRobotPosture, SetsTheNamedJointsOfAPostureAndNamesAJointTheRobotLacks) {
  SimulatedRobot robot(kWorldsDir / "centauro_empty.xml", kCentauroConfig);
  const Eigen::VectorXd home = robot.config().Posture("home");
  const Eigen::VectorXd q = robot.Posture("home", {{"j_arm1_4", -0.3}, {"head_pitch", -0.8}});
  const std::vector<std::string>& names = robot.io().joint_names();
  ASSERT_EQ(q.size(), home.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double expected = names[i] == "j_arm1_4" ? -0.3 : names[i] == "head_pitch" ? -0.8 : home[k];
    EXPECT_EQ(q[k], expected) << names[i];
  }
  try {
    robot.Posture("home", {{"j_arm9_1", 0.1}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("j_arm9_1"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(DataWorlds, WorldTest, ::testing::ValuesIn(WorldFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return fs::path(param_info.param).stem().string();
                         });

// ---------------------------------------------------------------------------------------------
// CENTAURO-like robot against the reference CENTAURO URDF.

class CentauroLikeTest : public NoMujocoWarningsTest {
 protected:
  void SetUp() override {
    NoMujocoWarningsTest::SetUp();
    if (!fs::exists(kCentauroUrdf))
      GTEST_SKIP() << "reference CENTAURO URDF not present at " << kCentauroUrdf
                   << " (MARIONETTE_TEST_SHARED_DIR); nothing to compare with";
  }
};

std::vector<std::string> CentauroArmAndTorsoJoints() {
  std::vector<std::string> names = {"torso_yaw"};
  for (int arm = 1; arm <= 2; ++arm)
    for (int k = 1; k <= 7; ++k) names.push_back("j_arm" + std::to_string(arm) + "_" + std::to_string(k));
  return names;
}

TEST_F(CentauroLikeTest, JointLimitsEqualTheReferenceUrdf) {
  const UrdfReadResult urdf = ReadUrdfFile(kCentauroUrdf);
  const Simulation sim = Simulation::LoadFile(kWorldsDir / "centauro_empty.xml");
  const MujocoKinematics mjcf = KinematicModelFromMujoco(sim.model(), "base_link");
  const RobotConfig config = LoadRobotConfig(kCentauroConfig);
  for (const std::string& name : CentauroArmAndTorsoJoints()) {
    SCOPED_TRACE(name);
    const JointLimits& reference = urdf.model.joint(urdf.model.JointIndex(name)).limits;
    const JointLimits& ours = mjcf.model.joint(mjcf.model.JointIndex(name)).limits;
    EXPECT_DOUBLE_EQ(ours.lower, reference.lower);
    EXPECT_DOUBLE_EQ(ours.upper, reference.upper);
    EXPECT_DOUBLE_EQ(ours.effort, reference.effort);  // motor ctrlrange
    // Velocity limits are not MJCF; the model keeps them as numeric "vmax_<joint>".
    const int numeric = mj_name2id(sim.model(), mjOBJ_NUMERIC, ("vmax_" + name).c_str());
    ASSERT_GE(numeric, 0) << "no <numeric name=\"vmax_" << name << "\">";
    EXPECT_DOUBLE_EQ(sim.model()->numeric_data[sim.model()->numeric_adr[numeric]], reference.velocity);
    // The controller plans within the robot's limits.
    const JointConfig* joint = config.FindJoint(name);
    ASSERT_NE(joint, nullptr) << kCentauroConfig << " does not control " << name;
    EXPECT_LE(joint->velocity, reference.velocity);
  }
}

TEST_F(CentauroLikeTest, ArmForwardKinematicsFromTheTorsoMatchesTheReferenceUrdf) {
  const UrdfReadResult urdf = ReadUrdfFile(kCentauroUrdf);
  const Simulation sim = Simulation::LoadFile(kWorldsDir / "centauro_empty.xml");
  const MujocoKinematics mjcf = KinematicModelFromMujoco(sim.model(), "base_link");
  const KinematicModel& ref = urdf.model;
  const KinematicModel& ours = mjcf.model;
  KinematicData ref_data(ref), our_data(ours);
  std::mt19937_64 rng(20240611);
  const auto draw = [&rng](const JointLimits& limits) {
    const double lower = std::isfinite(limits.lower) ? limits.lower : -std::numbers::pi;
    const double upper = std::isfinite(limits.upper) ? limits.upper : std::numbers::pi;
    return std::uniform_real_distribution<double>(lower, upper)(rng);
  };
  Eigen::VectorXd q_ref(ref.num_q()), q_ours(ours.num_q());
  double worst = 0.0;
  for (int sample = 0; sample < 200; ++sample) {
    // Random values within the limits for every URDF joint; ours take the same value by name.
    for (int i = 0; i < ref.num_q(); ++i) q_ref[i] = draw(ref.joint(ref.movable_joints()[i]).limits);
    for (int i = 0; i < ours.num_q(); ++i) {
      const Joint& joint = ours.joint(ours.movable_joints()[i]);
      const int in_ref = ref.FindJoint(joint.name);
      q_ours[i] = in_ref >= 0 ? q_ref[ref.joint(in_ref).q_index] : draw(joint.limits);
    }
    ForwardKinematics(ref, q_ref, &ref_data);
    ForwardKinematics(ours, q_ours, &our_data);
    for (const char* hand : {"arm1_8", "arm2_8"}) {
      const RigidTransform X_ref = RelativePose(ref_data, ref.LinkIndex("torso_2"), ref.LinkIndex(hand));
      const RigidTransform X_ours = RelativePose(our_data, ours.LinkIndex("torso_2"), ours.LinkIndex(hand));
      const double position_error = (X_ours.translation - X_ref.translation).norm();
      const double rotation_error = (X_ours.rotation - X_ref.rotation).cwiseAbs().maxCoeff();
      worst = std::max({worst, position_error, rotation_error});
      ASSERT_LT(position_error, 1e-6) << hand << ", sample " << sample;
      ASSERT_LT(rotation_error, 1e-6) << hand << ", sample " << sample;
    }
  }
  std::ostringstream worst_text;
  worst_text << worst;
  RecordProperty("worst_fk_difference", worst_text.str());
}

// ---------------------------------------------------------------------------------------------
// Assistive arm: the numbers its description states.

class AssistiveArmTest : public NoMujocoWarningsTest {};

TEST_F(AssistiveArmTest, TotalMassIs10Point5Kg) {
  const Simulation sim = Simulation::LoadFile(kWorldsDir / "assistive_table.xml");
  const mjModel* m = sim.model();
  double mass = 0.0;
  for (int b : SubtreeBodies(m, sim.BodyId("arm_base"))) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 10.5, 0.1);
}

TEST_F(AssistiveArmTest, HasSixMovableJointsAndAGripper) {
  const Simulation sim = Simulation::LoadFile(kWorldsDir / "assistive_table.xml");
  const mjModel* m = sim.model();
  const RobotConfig config = LoadRobotConfig(kAssistiveConfig);
  const MujocoKinematics kinematics = KinematicModelFromMujoco(m, config.root_body);
  const std::vector<std::string> arm = {"shoulder_yaw", "shoulder_pitch", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  // The model has exactly those joints plus the gripper's, all hinges with a position range,
  // and the top jaw's pad pivot: passive (sprung, no actuator).
  ASSERT_EQ(kinematics.model.num_q(), 8);
  EXPECT_EQ(kinematics.model.joint(kinematics.model.movable_joints()[7]).name, "dagana_pad");
  EXPECT_LT(mj_name2id(m, mjOBJ_ACTUATOR, "dagana_pad"), 0) << "the pad's pivot is passive";
  EXPECT_GT(m->jnt_stiffness[sim.JointId("dagana_pad")], 0.0) << "and sprung";
  std::vector<std::string> controlled;
  for (const JointConfig& joint : config.joints) controlled.push_back(joint.name);
  EXPECT_EQ(controlled, arm);
  EXPECT_EQ(config.gripper_joint, "dagana_jaw");
  EXPECT_TRUE(config.base_joints[0].empty()) << "the arm is bolted to the table";
  for (int i = 0; i < 7; ++i) {
    const std::string name = i < 6 ? arm[i] : config.gripper_joint;
    SCOPED_TRACE(name);
    EXPECT_EQ(kinematics.model.joint(kinematics.model.movable_joints()[i]).name, name);
    const int j = sim.JointId(name);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[j]);
    // Arm joints are torque-driven (joint impedance in MujocoRobotIo), the gripper a servo.
    const int a = sim.ActuatorId(name);
    EXPECT_EQ(m->actuator_biastype[a], i < 6 ? mjBIAS_NONE : mjBIAS_AFFINE);
    // The controller plans within the model's velocity limit (numeric "vmax_<joint>").
    const int numeric = mj_name2id(m, mjOBJ_NUMERIC, ("vmax_" + name).c_str());
    ASSERT_GE(numeric, 0) << "no <numeric name=\"vmax_" << name << "\">";
    if (i < 6) {
      EXPECT_LE(config.joints[i].velocity, m->numeric_data[m->numeric_adr[numeric]]);
    }
  }
}

TEST_F(AssistiveArmTest, StretchedReachFromTheShoulderIs1Point02M) {
  Simulation sim = Simulation::LoadFile(kWorldsDir / "assistive_table.xml");
  const RobotConfig config = LoadRobotConfig(kAssistiveConfig);
  const mjModel* m = sim.model();
  const int pitch = sim.JointId("shoulder_pitch"), yaw = sim.JointId("shoulder_yaw");
  const int tip = sim.SiteId("right_tip");
  // Distance from the shoulder (point on the shoulder_pitch axis that the shoulder_yaw axis also
  // passes through) to the gripper tip.
  const auto reach = [&](const Eigen::VectorXd& q) {
    PlaceJoints(config, q, &sim);
    const mjData* d = sim.data();
    const Eigen::Vector3d shoulder = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * pitch);
    const Eigen::Vector3d yaw_anchor = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * yaw);
    const Eigen::Vector3d yaw_axis = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * yaw);
    EXPECT_LT(yaw_axis.cross(shoulder - yaw_anchor).norm(), 1e-9) << "the yaw axis misses the shoulder point";
    return (SitePosition(sim, tip) - shoulder).norm();
  };
  // Stretched: q = 0, the arm straight up.
  const Eigen::VectorXd stretched = config.Posture("stretched");
  ASSERT_TRUE(stretched.isZero());
  const double stretched_reach = reach(stretched);
  EXPECT_NEAR(stretched_reach, 1.02, 0.01);
  // It is the farthest the tip gets: no configuration within the limits reaches further.
  std::mt19937_64 rng(7);
  Eigen::VectorXd q(6);
  double farthest = 0.0;
  for (int sample = 0; sample < 2000; ++sample) {
    for (int i = 0; i < 6; ++i) {
      const int j = sim.JointId(config.joints[i].name);
      q[i] = std::uniform_real_distribution<double>(m->jnt_range[2 * j], m->jnt_range[2 * j + 1])(rng);
    }
    farthest = std::max(farthest, reach(q));
  }
  EXPECT_LE(farthest, stretched_reach + 1e-9);
}

TEST_F(AssistiveArmTest, HomePosturePointsTheGripperDownOverTheTableInFrontOfTheArm) {
  Simulation sim = Simulation::LoadFile(kWorldsDir / "assistive_table.xml");
  const RobotConfig config = LoadRobotConfig(kAssistiveConfig);
  PlaceJoints(config, config.Posture("home"), &sim);
  const int tip = sim.SiteId(config.end_effectors.at("right").site);
  const Eigen::Vector3d p_tip = SitePosition(sim, tip);
  const Eigen::Vector3d tool_axis = SiteRotation(sim, tip).col(2);
  EXPECT_GT(tool_axis.dot(-Eigen::Vector3d::UnitZ()), std::cos(0.01)) << tool_axis.transpose();
  // Over the table top (x in [-0.6, 0.6], y in [-0.4, 0.4], top at z = 0.75), clear of it.
  EXPECT_LT(std::abs(p_tip.x()), 0.6);
  EXPECT_LT(std::abs(p_tip.y()), 0.4);
  EXPECT_GT(p_tip.z(), 0.75 + 0.10);
  // In front of the arm: along arm_base's +x, at least 0.3 m out.
  const int base = sim.BodyId("arm_base");
  const Eigen::Vector3d p_base = Eigen::Map<const Eigen::Vector3d>(sim.data()->xpos + 3 * base);
  const Eigen::Vector3d x_base(sim.data()->xmat[9 * base], sim.data()->xmat[9 * base + 3],
                               sim.data()->xmat[9 * base + 6]);
  EXPECT_GT((p_tip - p_base).dot(x_base), 0.3);
  // Well inside the joint limits (the IK keeps `position_margin` from them).
  for (std::size_t i = 0; i < config.joints.size(); ++i) {
    const int j = sim.JointId(config.joints[i].name);
    const double q = config.Posture("home")[static_cast<Eigen::Index>(i)];
    EXPECT_GT(q, sim.model()->jnt_range[2 * j] + 0.2) << config.joints[i].name;
    EXPECT_LT(q, sim.model()->jnt_range[2 * j + 1] - 0.2) << config.joints[i].name;
  }
}

// ---------------------------------------------------------------------------------------------
// RGB-D cameras.

bool IsMagenta(int r, int g, int b) { return r > g + 80 && b > g + 80; }

// Centroid (u, v) of the magenta pixels; their number in `*count`.
Eigen::Vector2d MagentaCentroid(const RgbdFrame& frame, int* count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  *count = 0;
  for (int v = 0; v < frame.height(); ++v)
    for (int u = 0; u < frame.width(); ++u)
      if (IsMagenta(frame.Rgb(u, v, 0), frame.Rgb(u, v, 1), frame.Rgb(u, v, 2))) {
        sum += Eigen::Vector2d(u, v);
        ++*count;
      }
  return *count > 0 ? Eigen::Vector2d(sum / *count) : Eigen::Vector2d(-1, -1);
}

// A magenta, self-lit ball of radius `radius` centred at `p_W` (a static world geom).
std::string MarkerBall(const Eigen::Vector3d& p_W, double radius) {
  std::ostringstream xml;
  xml << "<asset><material name=\"test_marker\" rgba=\"1 0 1 1\" emission=\"1\" specular=\"0\"/></asset>\n"
      << "<worldbody><geom name=\"test_marker\" type=\"sphere\" size=\"" << radius << "\" pos=\"" << p_W.x() << " "
      << p_W.y() << " " << p_W.z() << "\" material=\"test_marker\" contype=\"0\" conaffinity=\"0\"/></worldbody>\n";
  return xml.str();
}

const std::vector<std::pair<int, int>> kImageSizes = {{640, 480}, {1280, 720}};

class CameraTest : public NoMujocoWarningsTest {
 protected:
  // A renderer for `model`, or nullptr after GTEST_SKIP when there is no headless OpenGL.
  std::unique_ptr<OffscreenRenderer> MakeRenderer(const mjModel* model) {
    try {
      return std::make_unique<OffscreenRenderer>(model);
    } catch (const std::runtime_error& e) {
      skip_reason_ = e.what();
      return nullptr;
    }
  }
  std::string skip_reason_;
};

#define MAKE_RENDERER_OR_SKIP(renderer, model)                       \
  std::unique_ptr<OffscreenRenderer> renderer = MakeRenderer(model); \
  if (!renderer) GTEST_SKIP() << "no headless OpenGL (EGL) here: " << skip_reason_

// Checks the geometry of one RGB-D frame: sizes, intrinsics from the camera's fovy, and that
// the pose in the frame is the model camera's.
void ExpectConsistentFrame(const RgbdFrame& frame, const Simulation& sim, const std::string& camera, int width,
                           int height, double fovy_deg) {
  EXPECT_EQ(frame.width(), width);
  EXPECT_EQ(frame.height(), height);
  EXPECT_EQ(frame.rgb.size(), static_cast<std::size_t>(width) * height * 3);
  ASSERT_EQ(frame.depth_m.size(), static_cast<std::size_t>(width) * height);
  const int id = sim.CameraId(camera);
  EXPECT_DOUBLE_EQ(sim.model()->cam_fovy[id], fovy_deg);
  const double fy = (height / 2.0) / std::tan(fovy_deg * std::numbers::pi / 360.0);
  EXPECT_NEAR(frame.intrinsics.fy, fy, 1e-9);
  EXPECT_NEAR(frame.intrinsics.fx, fy, 1e-9);
  EXPECT_DOUBLE_EQ(frame.intrinsics.cx, (width - 1) / 2.0);
  EXPECT_DOUBLE_EQ(frame.intrinsics.cy, (height - 1) / 2.0);
  EXPECT_TRUE(frame.X_WC.isApprox(OpticalPoseOf(sim.model(), sim.data(), id), 1e-12));
}

// Expects the marker ball to show where its centre projects, ±3 px, with the depth of its near
// surface there; returns the pixel where it shows.
Eigen::Vector2d ExpectMarkerWhereItProjects(const RgbdFrame& frame, const Eigen::Vector3d& p_W, double radius) {
  const Eigen::Vector3d p_C = frame.X_WC.inverse() * p_W;
  EXPECT_GT(p_C.z(), 0.0) << "marker behind the camera";
  const Eigen::Vector2d expected = ProjectToPixel(frame.intrinsics, p_C);
  int count = 0;
  const Eigen::Vector2d seen = MagentaCentroid(frame, &count);
  EXPECT_GT(count, 20) << "marker not visible";
  EXPECT_NEAR(seen.x(), expected.x(), 3.0);
  EXPECT_NEAR(seen.y(), expected.y(), 3.0);
  if (count > 0) {
    const float depth = frame.Depth(static_cast<int>(std::lround(seen.x())), static_cast<int>(std::lround(seen.y())));
    EXPECT_NEAR(depth, p_C.z() - radius, 5e-3);
  }
  return seen;
}

TEST_F(CameraTest, CentauroHeadCameraSeesTheFloorRightSideUpAtBothSizes) {
  SimulatedRobot robot(kWorldsDir / "centauro_empty.xml", kCentauroConfig);
  robot.SetJointPositions(robot.config().Posture("home"));
  MAKE_RENDERER_OR_SKIP(renderer, robot.sim().model());
  for (const auto& [width, height] : kImageSizes) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    RgbdFrame frame;
    renderer->RenderCamera(robot.sim().data(), "head_camera", width, height, true, &frame);
    ExpectConsistentFrame(frame, robot.sim(), "head_camera", width, height, kHeadCameraFovyDeg);
    if (HasFatalFailure()) return;
    // The camera looks horizontally at home: sky (no hit) in the top rows, floor and hands
    // (finite, positive depth) in the bottom rows.
    EXPECT_NEAR(frame.X_WC.linear().col(2).z(), 0.0, 1e-6) << "optical axis not horizontal at home";
    int top_hits = 0, bottom_misses = 0;
    for (int u = 0; u < width; ++u) {
      for (int v = 0; v < 10; ++v) top_hits += frame.Depth(u, v) > 0.0f;
      for (int v = height - 10; v < height; ++v)
        bottom_misses += !(frame.Depth(u, v) > 0.0f && std::isfinite(frame.Depth(u, v)));
    }
    EXPECT_EQ(top_hits, 0);
    EXPECT_EQ(bottom_misses, 0);
    // The sky is drawn in colour (skybox), not left black.
    EXPECT_GT(frame.Rgb(width / 2, 2, 2), 40);
  }
}

TEST_F(CameraTest, CentauroHeadCameraDepthMatchesRayCastsIntoTheScene) {
  SimulatedRobot robot(kWorldsDir / "centauro_empty.xml", kCentauroConfig);
  robot.SetJointPositions(robot.config().Posture("home"));
  const Simulation& sim = robot.sim();
  // Without multisampling, each depth pixel is sampled at the pixel centre, where the ray is cast.
  OffscreenRendererOptions options;
  options.multisamples = 0;
  std::unique_ptr<OffscreenRenderer> renderer;
  try {
    renderer = std::make_unique<OffscreenRenderer>(sim.model(), options);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no headless OpenGL (EGL) here: " << e.what();
  }
  RgbdFrame frame;
  renderer->RenderCamera(sim.data(), "head_camera", 640, 480, true, &frame);
  const mjtByte visible_groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};  // MuJoCo's default visible groups
  const Eigen::Vector3d p_WC = frame.X_WC.translation();
  // The camera sits in its D435 housing (inside the glass, closer than the near plane, so not
  // drawn): rays start outside it.
  const int housing = sim.BodyId("head_d435");
  int compared = 0, floor_pixels = 0, mismatch_count = 0;
  std::vector<std::string> mismatches;
  for (int v = 4; v < frame.height(); v += 8) {
    for (int u = 4; u < frame.width(); u += 8) {
      // Ray through pixel (u, v): the direction of the point at unit depth.
      const Eigen::Vector3d direction_W = frame.X_WC.linear() * BackProjectPixel(frame.intrinsics, u, v, 1.0);
      int geom = -1;
      const double t =
          mj_ray(sim.model(), sim.data(), p_WC.data(), direction_W.data(), visible_groups, 1, housing, &geom);
      const float depth = frame.Depth(u, v);
      // mj_ray's t is in units of `direction`, whose optical-axis component is 1: t is depth.
      if (geom >= 0 && t > 20.0) continue;  // far floor: depth resolution is coarse there
      ++compared;
      if (geom == sim.GeomId("floor")) ++floor_pixels;
      const double expected = geom < 0 ? 0.0 : t;  // nothing hit: depth 0
      if (std::abs(depth - expected) > 0.005 + 0.002 * expected) {
        // Silhouettes of round geoms differ by up to a pixel between the drawn (tessellated)
        // and the ray-cast (exact) shape; anything else is an error.
        if (mismatches.size() < 20)
          mismatches.push_back("(" + std::to_string(u) + ", " + std::to_string(v) + "): depth " +
                               std::to_string(depth) + ", ray " + std::to_string(expected) + " to " +
                               (geom < 0 ? std::string("nothing") : mj_id2name(sim.model(), mjOBJ_GEOM, geom)));
        ++mismatch_count;
      }
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(floor_pixels, 500);
  RecordProperty("pixels_compared_floor_mismatched",
                 std::to_string(compared) + " " + std::to_string(floor_pixels) + " " + std::to_string(mismatch_count));
  std::string list;
  for (const std::string& mismatch : mismatches) list += "\n  " + mismatch;
  EXPECT_LE(mismatch_count, compared / 100) << mismatch_count << " of " << compared << " pixels differ:" << list;
}

TEST_F(CameraTest, CentauroHeadCameraShowsAKnownPointWhereItProjects) {
  // A marker 1.5 m ahead of the head, below and to the right of the optical axis.
  const Eigen::Vector3d p_W(1.8, -0.25, 1.0);
  constexpr double kRadius = 0.03;
  Simulation sim = Simulation::LoadString(
      WorldCopyWith(kWorldsDir / "centauro_empty.xml", MarkerBall(p_W, kRadius), kWorldsDir), kWorldsDir);
  const RobotConfig config = LoadRobotConfig(kCentauroConfig);
  PlaceJoints(config, config.Posture("home"), &sim);
  MAKE_RENDERER_OR_SKIP(renderer, sim.model());
  for (const auto& [width, height] : kImageSizes) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    RgbdFrame frame;
    renderer->RenderCamera(sim.data(), "head_camera", width, height, true, &frame);
    ExpectConsistentFrame(frame, sim, "head_camera", width, height, kHeadCameraFovyDeg);
    if (HasFatalFailure()) return;
    const Eigen::Vector2d seen = ExpectMarkerWhereItProjects(frame, p_W, kRadius);
    // Below the horizon and to the robot's right (-y) it shows in the lower right quadrant.
    EXPECT_GT(seen.x(), frame.intrinsics.cx);
    EXPECT_GT(seen.y(), frame.intrinsics.cy);
  }
}

TEST_F(CameraTest, WorkspaceCameraSeesTheTableTopOneMetreBelow) {
  SimulatedRobot robot(kWorldsDir / "assistive_table.xml", kAssistiveConfig);
  robot.SetJointPositions(robot.config().Posture("home"));
  const Simulation& sim = robot.sim();
  MAKE_RENDERER_OR_SKIP(renderer, sim.model());
  const int table_top = sim.GeomId("table_top");
  const double top_z = sim.data()->geom_xpos[3 * table_top + 2] + sim.model()->geom_size[3 * table_top + 2];
  for (const auto& [width, height] : kImageSizes) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    RgbdFrame frame;
    renderer->RenderCamera(sim.data(), "workspace_camera", width, height, true, &frame);
    ExpectConsistentFrame(frame, sim, "workspace_camera", width, height, kWorkspaceCameraFovyDeg);
    if (HasFatalFailure()) return;
    // Looking straight down from 1 m above the table top.
    EXPECT_GT(frame.X_WC.linear().col(2).dot(-Eigen::Vector3d::UnitZ()), std::cos(1e-6));
    const double height_above_table = frame.X_WC.translation().z() - top_z;
    EXPECT_NEAR(height_above_table, 1.0, 1e-9);
    for (const auto& [u, v] : {std::pair{width / 2, height / 2}, {width / 2 - 1, height / 2 - 1}})
      EXPECT_NEAR(frame.Depth(u, v), height_above_table, 0.01) << "pixel (" << u << ", " << v << ")";
  }
}

TEST_F(CameraTest, WorkspaceCameraShowsAKnownPointWhereItProjectsWithImageUpAwayFromTheUser) {
  // A marker over the table, towards +x and +y (away from the user, who sits at -y).
  const Eigen::Vector3d p_W(0.2, 0.15, 0.80);
  constexpr double kRadius = 0.02;
  Simulation sim = Simulation::LoadString(
      WorldCopyWith(kWorldsDir / "assistive_table.xml", MarkerBall(p_W, kRadius), kWorldsDir), kWorldsDir);
  const RobotConfig config = LoadRobotConfig(kAssistiveConfig);
  PlaceJoints(config, config.Posture("home"), &sim);
  MAKE_RENDERER_OR_SKIP(renderer, sim.model());
  for (const auto& [width, height] : kImageSizes) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    RgbdFrame frame;
    renderer->RenderCamera(sim.data(), "workspace_camera", width, height, true, &frame);
    ExpectConsistentFrame(frame, sim, "workspace_camera", width, height, kWorkspaceCameraFovyDeg);
    if (HasFatalFailure()) return;
    const Eigen::Vector2d seen = ExpectMarkerWhereItProjects(frame, p_W, kRadius);
    // Image up = +y, image right = +x.
    EXPECT_LT(seen.y(), frame.intrinsics.cy);
    EXPECT_GT(seen.x(), frame.intrinsics.cx);
  }
}

// ---------------------------------------------------------------------------------------------
// Gripper: a real grasp and lift in the physics.

// A 5 cm, 0.3 kg box with a free joint; the test places it.
constexpr char kGraspBox[] = R"(
  <worldbody>
    <body name="test_box" pos="3 0 0.5">
      <freejoint name="test_box"/>
      <geom name="test_box" type="box" size="0.025 0.025 0.025" mass="0.3" rgba="0.2 0.7 0.3 1"/>
    </body>
  </worldbody>
)";

class GripperTest : public NoMujocoWarningsTest {};

TEST_F(GripperTest, CentauroHandClosesOnABoxAndLiftsIt) {
  const TemporaryFile world("marionette_grasp_world", [](const fs::path& directory) {
    return WorldCopyWith(kWorldsDir / "centauro_empty.xml", kGraspBox, directory);
  });
  SimulatedRobot robot(world.path(), kCentauroConfig);
  Simulation& sim = robot.sim();
  const mjModel* m = sim.model();
  mjData* d = sim.data();

  // Home posture with the jaws open.
  d->qpos[m->jnt_qposadr[sim.JointId(robot.config().gripper_joint)]] = robot.config().gripper_open;
  robot.SetJointPositions(robot.config().Posture("home"));
  ASSERT_NEAR(robot.state().gripper_opening, 1.0, 1e-12);

  // The box between the open jaws: at the grasp point right_ee (gripper frame: +z tool axis,
  // +x from the bottom jaw towards the top jaw), aligned with the gripper, 2 mm off the bottom jaw.
  const int ee_site = sim.SiteId("right_ee");
  const Eigen::Matrix3d R_WG = SiteRotation(sim, ee_site);
  const Eigen::Vector3d p_box0 = SitePosition(sim, ee_site) + R_WG * Eigen::Vector3d(0.002, 0.0, 0.0);
  const Eigen::Quaterniond q_box(R_WG);
  const int box_joint = sim.JointId("test_box");
  mjtNum* box_qpos = d->qpos + m->jnt_qposadr[box_joint];
  for (int k = 0; k < 3; ++k) box_qpos[k] = p_box0[k];
  box_qpos[3] = q_box.w();
  box_qpos[4] = q_box.x();
  box_qpos[5] = q_box.y();
  box_qpos[6] = q_box.z();
  sim.Forward();
  const int box_geom = sim.GeomId("test_box");
  const int box_body = sim.BodyId("test_box");
  const auto box_position = [&] { return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * box_body)); };
  // Nothing touches the box yet: it is free between the jaws. (Robot geoms have a proximity
  // margin: MuJoCo also lists pairs closer than it, with dist >= 0, which are not touches.)
  for (int i = 0; i < d->ncon; ++i)
    ASSERT_TRUE(d->contact[i].dist >= 0 || (d->contact[i].geom1 != box_geom && d->contact[i].geom2 != box_geom))
        << "box placed in contact with " << mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom1) << " / "
        << mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom2);

  // Cartesian task on right_ee: position towards `goal`, orientation held; posture: home.
  const LinkFrame ee = robot.SiteFrame("right_ee");
  const std::vector<int>& io_q = robot.controller().params().io_joint_q;
  const Eigen::VectorXd home = robot.config().Posture("home");
  Eigen::VectorXd posture_qdot = Eigen::VectorXd::Zero(robot.model().num_q());
  Eigen::VectorXd posture_weights = Eigen::VectorXd::Zero(robot.model().num_q());
  for (int qi : io_q) posture_weights[qi] = 1.0;
  const RigidTransform X_start = robot.FramePoseNow(ee);
  const auto cycle = [&](const Eigen::Vector3d& goal, double gripper_opening) {
    robot.BeginCycle();
    WholeBodyController& wb = robot.controller();
    const RigidTransform X = robot.FramePoseNow(ee);
    CartesianTask task;
    task.priority = 1;
    task.link = ee.link;
    task.p_LP = ee.X_LP.translation;
    Eigen::Vector3d velocity = 2.0 * (goal - X.translation);
    if (velocity.norm() > 0.1) velocity *= 0.1 / velocity.norm();  // m/s
    task.velocity.head<3>() = velocity;
    task.velocity.tail<3>() = 2.0 * RotationVector(X_start.rotation * X.rotation.transpose());
    wb.ik().AddTask(task);
    for (std::size_t i = 0; i < io_q.size(); ++i)
      posture_qdot[io_q[i]] = 1.0 * (home[static_cast<Eigen::Index>(i)] - wb.q()[io_q[i]]);
    wb.ik().SetPosture(posture_qdot, posture_weights);
    robot.command().gripper_opening = gripper_opening;
    robot.EndCycle();
  };
  const auto run = [&](double seconds, const Eigen::Vector3d& goal, double gripper_opening) {
    const int steps = static_cast<int>(std::lround(seconds / robot.dt()));
    for (int k = 0; k < steps; ++k) cycle(goal, gripper_opening);
  };

  // Close on the box, then lift the hand 10 cm and hold it there.
  run(0.6, X_start.translation, 0.0);
  const Eigen::Vector3d p_box_grasped = box_position();
  const RobotState closed = robot.state();
  const Eigen::Vector3d lift_goal = X_start.translation + Eigen::Vector3d(0.0, 0.0, 0.10);
  run(2.0, lift_goal, 0.0);

  // The jaws stalled on the box, squeezing with the gripper's full effort.
  const double rated_effort = std::abs(m->actuator_forcerange[2 * sim.ActuatorId(robot.config().gripper_joint) + 1]);
  EXPECT_GT(closed.gripper_opening, 0.3) << "the jaws closed past the box";
  EXPECT_LT(closed.gripper_opening, 0.99) << "the jaws did not close";
  EXPECT_GT(std::abs(closed.gripper_effort), 0.9 * rated_effort) << "N·m on the jaw";
  // The hand rose 10 cm (simulator's site, not the controller's model) and the box with it.
  EXPECT_NEAR((SitePosition(sim, ee_site) - lift_goal).norm(), 0.0, 0.005);
  const Eigen::Vector3d p_box = box_position();
  EXPECT_GE(p_box.z() - p_box0.z(), 0.08) << "box at " << p_box.transpose() << ", placed at " << p_box0.transpose()
                                          << ", after closing at " << p_box_grasped.transpose();
  EXPECT_LT(((p_box - p_box_grasped) - (lift_goal - X_start.translation)).norm(), 0.01) << "the box slipped";
  // Held between both jaws: contacts with pressing normal force on each.
  const int bottom_jaw = sim.GeomId("dagana_bottom_jaw"), top_jaw = sim.GeomId("dagana_top_jaw");
  double bottom_force = 0.0, top_force = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const int other = contact.geom1 == box_geom ? contact.geom2 : (contact.geom2 == box_geom ? contact.geom1 : -1);
    if (other != bottom_jaw && other != top_jaw) continue;
    mjtNum force[6];
    mj_contactForce(m, d, i, force);
    (other == bottom_jaw ? bottom_force : top_force) += force[0];
  }
  EXPECT_GT(bottom_force, 1.0) << "no normal force from the bottom jaw (N)";
  EXPECT_GT(top_force, 1.0) << "no normal force from the top jaw (N)";

  // A grasp, not a cradle: at home the hand points upwards, so open jaws would carry the box
  // as well. Squeezed, the box also stays put in the hand against a pull out of the jaws'
  // mouth (+z of the gripper) of 10 N, 3.4 times its weight.
  const auto box_in_hand = [&] {
    return Eigen::Vector3d(SiteRotation(sim, ee_site).transpose() * (box_position() - SitePosition(sim, ee_site)));
  };
  const Eigen::Vector3d p_GB_before = box_in_hand();
  const int pull_steps = static_cast<int>(std::lround(0.5 / robot.dt()));
  for (int k = 0; k < pull_steps; ++k) {
    const Eigen::Vector3d pull_W = 10.0 * SiteRotation(sim, ee_site).col(2);
    for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * box_body + i] = pull_W[i];
    cycle(lift_goal, 0.0);
  }
  for (int i = 0; i < 6; ++i) d->xfrc_applied[6 * box_body + i] = 0.0;
  const double pulled_out = (box_in_hand() - p_GB_before).norm();
  EXPECT_LT(pulled_out, 0.005) << "m; the pull moved the box in the hand";

  RecordProperty("box_rise_m", std::to_string(p_box.z() - p_box0.z()));
  RecordProperty("jaw_opening_on_box", std::to_string(closed.gripper_opening));
  RecordProperty("grip_force_bottom_top_N", std::to_string(bottom_force) + " " + std::to_string(top_force));
  RecordProperty("box_moved_by_pull_m", std::to_string(pulled_out));
  EXPECT_EQ(sim.WarningCount(), 0) << sim.WarningSummary();
}

}  // namespace
}  // namespace marionette
