// The ball world's physics assist-ball relies on (no robot in the loop, the arm held still): the
// foam ball stays firm on the table under the squeeze's downward push (a soft contact let it sink
// 1.6 cm and the jaws squeezed it to their tips), and dropped into the cup it comes to rest (on a
// thin cylinder floor it jittered at 0.35 rad/s for good).
#include <gtest/gtest.h>

#include "../src/assistive/table_objects.h"
#include "marionette/mujoco/free_body.h"

namespace marionette {
namespace {

class BallWorldTest : public ::testing::Test {
 protected:
  BallWorldTest() : sim(Simulation::LoadFile(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/assist_ball.xml")) {
    PlaceFreeBody(sim, "ball_free", {-0.15, 0.05, kAssistiveTableTop + 0.0305}, 0.0);
    PlaceFreeBody(sim, "cup_free", {-0.20, -0.15, kAssistiveTableTop + 0.0002}, 0.0);
    sim.Forward();
    ball = sim.BodyId("ball");
    ball_joint = sim.JointId("ball_free");
    const mjModel* m = sim.model();
    held_ = std::vector<double>(sim.data()->qpos, sim.data()->qpos + m->nq);
  }
  // Steps `seconds` with `push_W` (N) on the ball's centre; every joint but the free ones stays
  // where it is (the arm, unpowered here, would fall onto the table).
  void Run(double seconds, const Eigen::Vector3d& push_W = Eigen::Vector3d::Zero()) {
    const mjModel* m = sim.model();
    mjData* d = sim.data();
    const int steps = static_cast<int>(seconds / m->opt.timestep);
    for (int i = 0; i < steps; ++i) {
      for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_type[j] == mjJNT_FREE) continue;
        d->qpos[m->jnt_qposadr[j]] = held_[m->jnt_qposadr[j]];
        d->qvel[m->jnt_dofadr[j]] = 0.0;
      }
      Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * ball) = push_W;
      sim.Step();
    }
  }

  Simulation sim;
  int ball = -1, ball_joint = -1;

 private:
  std::vector<double> held_;
};

TEST_F(BallWorldTest, BallStaysFirmOnTheTableUnderTheSqueezesPush) {
  Run(0.5);
  const double resting = BodyPosition(sim, ball).z();
  EXPECT_NEAR(resting, kAssistiveTableTop + 0.03, 0.002);
  Run(1.0, Eigen::Vector3d(0, 0, -30.0));  // about what the closing jaws' V pushes it down with
  EXPECT_GT(BodyPosition(sim, ball).z(), resting - 0.003) << "the ball sank into the table";
}

TEST_F(BallWorldTest, BallDroppedIntoTheCupComesToRest) {
  Run(0.3);
  const Eigen::Vector3d cup = BodyPosition(sim, sim.BodyId("cup"));
  PlaceFreeBody(sim, "ball_free", cup + Eigen::Vector3d(0.005, 0.003, 0.094 + 0.012 + 0.03), 0.0);
  Run(3.0);
  const Eigen::Vector3d b = BodyPosition(sim, ball) - BodyPosition(sim, sim.BodyId("cup"));
  EXPECT_LT(b.head<2>().norm(), 0.02);
  EXPECT_LT(b.z(), 0.04);
  EXPECT_LT(FreeBodySpeed(sim.model(), sim.data(), ball_joint), 0.05) << "the ball still moves in the cup";
}

}  // namespace
}  // namespace marionette
