// The bottle world's physics the assist-bottle mission relies on (no robot in the loop): the
// thread (ScrewThread) unscrews under a torque on the cap while the healthy hand (HealthyHand)
// holds the bottle, rising with the pitch and coming off after its turns; its friction turns an
// unheld bottle along; a cap brought back onto the neck engages again, screws down to closed and
// stops there.
#include <cmath>

#include <gtest/gtest.h>

#include "../src/assistive/screw_thread.h"
#include "../src/humans/healthy_hand.h"
#include "marionette/mujoco/body_pose.h"

namespace marionette {
namespace {

Eigen::Isometry3d Pose(const Simulation& sim, int body) { return BodyPose(sim.data(), body); }

double Yaw(const Simulation& sim, int body) {
  const Eigen::Matrix3d R = Pose(sim, body).linear();
  return std::atan2(R(1, 0), R(0, 0));
}

class ScrewThreadTest : public ::testing::Test {
 protected:
  ScrewThreadTest() : sim(Simulation::LoadFile(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/assist_bottle.xml")) {
    sim.Forward();
    bottle = sim.BodyId("bottle");
    cap = sim.BodyId("bottle_cap");
    thread_params.closed_offset_m = 0.208;
    thread = std::make_unique<ScrewThread>(&sim, "bottle", "bottle_cap", "cap_thread", thread_params);
    hand = std::make_unique<HealthyHand>(&sim, "user_hand", "hand_grip");
  }
  // Steps `seconds` with `torque` (N m about the bottle's axis) on the cap while it is on (as the
  // jaws turning it: an unheld cap off the bottle would spin up).
  void Run(double seconds, double torque, const std::function<bool()>& done = {}) {
    const int steps = static_cast<int>(seconds / sim.model()->opt.timestep);
    for (int i = 0; i < steps; ++i) {
      thread->Step();
      hand->Step(sim.data()->time);
      const Eigen::Vector3d axis = Pose(sim, bottle).linear().col(2);
      if (thread->engaged()) Eigen::Map<Eigen::Vector3d>(sim.data()->xfrc_applied + 6 * cap + 3) += torque * axis;
      sim.Step();
      if (done && done()) return;
    }
  }
  // The hand closes on the bottle where it stands.
  void Hold() {
    Eigen::Isometry3d grip = Eigen::Isometry3d::Identity();
    grip.translation() = Pose(sim, bottle) * Eigen::Vector3d(0, 0, 0.07);
    hand->MoveTo(grip, 0.5, sim.data()->time);
    Run(0.6, 0.0);
    hand->Grasp();
  }
  double CapHeight() const { return thread->CapInBottle().translation().z(); }

  Simulation sim;
  int bottle = -1, cap = -1;
  ScrewThreadParams thread_params;
  std::unique_ptr<ScrewThread> thread;
  std::unique_ptr<HealthyHand> hand;
};

TEST_F(ScrewThreadTest, UnscrewsRisingWithThePitchAndComesOff) {
  Hold();
  const double yaw0 = Yaw(sim, bottle), z0 = CapHeight();
  EXPECT_NEAR(z0, 0.208, 0.002);
  Run(2.0, 0.4);  // part way
  const double part = thread->unscrewed_rad();
  ASSERT_GT(part, 0.3);
  ASSERT_TRUE(thread->engaged());
  EXPECT_NEAR(CapHeight() - z0, 0.003 * part / (2 * M_PI), 0.0007);
  Run(20.0, 0.4, [&] { return !thread->engaged(); });
  EXPECT_FALSE(thread->engaged());
  EXPECT_TRUE(thread->ever_off());
  EXPECT_LT(std::abs(std::remainder(Yaw(sim, bottle) - yaw0, 2 * M_PI)), 0.1) << "the hand holds the bottle";
}

TEST_F(ScrewThreadTest, ItsFrictionTurnsAnUnheldBottleAlong) {
  Run(0.3, 0.0);
  const double yaw0 = Yaw(sim, bottle);
  // More torque than the table's friction holds the bottle with.
  Run(1.0, 0.3);
  const double turned = std::abs(std::remainder(Yaw(sim, bottle) - yaw0, 2 * M_PI));
  EXPECT_GT(turned, 0.3) << "the bottle stays put while the cap turns freely";
  EXPECT_LT(thread->unscrewed_rad(), 0.2 * turned);
}

TEST_F(ScrewThreadTest, EngagesAgainScrewsDownAndStopsAtClosed) {
  sim.model()->opt.gravity[2] = 0.0;  // the cap floats where the jaws would hold it
  Hold();
  Run(20.0, 0.4, [&] { return !thread->engaged(); });
  ASSERT_FALSE(thread->engaged());
  Run(0.3, 0.0);
  // The hand takes the bottle 4 cm down the axis, then brings it back up under the cap.
  const Eigen::Isometry3d X_HB = hand->object_in_hand();
  Eigen::Isometry3d X_WB = Pose(sim, bottle);
  const Eigen::Vector3d axis = X_WB.linear().col(2);
  X_WB.translation() -= 0.04 * axis;
  hand->MoveTo(X_WB * X_HB.inverse(), 1.0, sim.data()->time);
  Run(1.2, 0.0);
  EXPECT_FALSE(thread->engaged()) << "it must not engage while away";
  Eigen::Isometry3d X_WC = Pose(sim, cap), back = X_WC;
  back.translation() -= (thread->thread_start_offset_m() - 0.006) * X_WC.linear().col(2);
  back.linear() = X_WB.linear();
  hand->MoveTo(back * X_HB.inverse(), 2.0, sim.data()->time);
  Run(2.2, 0.0, [&] { return thread->engaged(); });
  ASSERT_TRUE(thread->engaged());
  EXPECT_EQ(thread->times_engaged(), 2);
  hand->MoveTo(hand->pose(), 0.01, sim.data()->time);
  // Screwing on (clockwise from above) down to closed; more torque does not turn it past.
  Run(25.0, -0.4, [&] { return thread->unscrewed_rad() < 0.01; });
  EXPECT_LT(thread->unscrewed_rad(), 0.01);
  Run(1.0, -0.3);
  EXPECT_TRUE(thread->engaged());
  EXPECT_LT(thread->unscrewed_rad(), 0.01);
  EXPECT_NEAR(CapHeight(), 0.208, 0.002);
}

}  // namespace
}  // namespace marionette
