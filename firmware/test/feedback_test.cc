#include "marionette_fw/feedback.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace marionette_fw {
namespace {

// Motor-on milliseconds and the number of pulses over a pattern.
void Play(Pattern pattern, int* on_ms, int* pulses, std::uint32_t start = 5000) {
  VibrationPlayer player;
  player.Start(pattern, start);
  *on_ms = *pulses = 0;
  bool was = false;
  for (std::uint32_t k = 0; k < 3000; ++k) {
    const bool on = player.MotorOn(start + k);
    *on_ms += on;
    *pulses += on && !was;
    was = on;
  }
  EXPECT_FALSE(player.playing());
}

TEST(Vibration, PatternsAreOneShortTwoShortThreeLong) {
  int on = 0, pulses = 0;
  Play(Pattern::kEngaged, &on, &pulses);
  EXPECT_EQ(pulses, 1);
  EXPECT_EQ(on, 120);
  Play(Pattern::kDisengaged, &on, &pulses);
  EXPECT_EQ(pulses, 2);
  EXPECT_EQ(on, 240);
  Play(Pattern::kAlert, &on, &pulses, 0xFFFFFF00u);  // across the clock's wrap
  EXPECT_EQ(pulses, 3);
  EXPECT_EQ(on, 1200);
}

TEST(SqueezeServo, MapsTheCalibratedRangeSlewLimited) {
  BeltCalibration c;
  c.loose_deg = 160.0f;  // this belt closes towards smaller angles
  c.max_deg = 40.0f;
  c.max_speed_deg_s = 0.0f;
  ASSERT_TRUE(ValidCalibration(c));
  SqueezeServo servo(c);
  EXPECT_FLOAT_EQ(servo.Update(0.0f, 0), 160.0f);
  EXPECT_FLOAT_EQ(servo.Update(0.5f, 10), 100.0f);
  EXPECT_FLOAT_EQ(servo.Update(1.0f, 20), 40.0f);
  EXPECT_FLOAT_EQ(servo.Update(7.0f, 30), 40.0f);                                      // clamped
  EXPECT_FLOAT_EQ(servo.Update(std::numeric_limits<float>::quiet_NaN(), 40), 160.0f);  // NaN = loose
  c.max_speed_deg_s = 100.0f;
  SqueezeServo slow(c);
  slow.Update(0.0f, 0);
  EXPECT_FLOAT_EQ(slow.Update(1.0f, 100), 150.0f);  // 10 degrees in 0.1 s
  for (std::uint32_t t = 200; t <= 2000; t += 100) slow.Update(1.0f, t);
  EXPECT_FLOAT_EQ(slow.angle_deg(), 40.0f);
  BeltCalibration bad = c;
  bad.max_deg = 200.0f;
  EXPECT_FALSE(ValidCalibration(bad));
  bad = c;
  bad.max_deg = bad.loose_deg;
  EXPECT_FALSE(ValidCalibration(bad));
}

TEST(Debouncer, IgnoresBounceShorterThanTheStableTime) {
  Debouncer d(20);
  for (std::uint32_t t = 0; t < 30; t += 3) EXPECT_FALSE(d.Update(t % 2 == 0, t));  // a bouncing contact
  EXPECT_FALSE(d.Update(true, 100));
  EXPECT_FALSE(d.Update(true, 119));  // 19 ms
  EXPECT_TRUE(d.Update(true, 120));
  EXPECT_TRUE(d.Update(false, 125));  // a 5 ms dropout is bounce
  EXPECT_TRUE(d.Update(true, 130));
  EXPECT_TRUE(d.Update(false, 131));
  EXPECT_TRUE(d.Update(false, 150));
  EXPECT_FALSE(d.Update(false, 151));  // released 20 ms
}

}  // namespace
}  // namespace marionette_fw
