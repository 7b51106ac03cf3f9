#include "marionette/missions/operator_commands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

constexpr int kMaxTries = 3;
constexpr double kSeenMotion = 0.05;     // jaws seen moving: opening changed this much
constexpr double kStillRate = 0.02;      // /s: jaws that change slower than this look still
constexpr double kGraspSqueeze = 0.25;   // finger belt squeeze (of the full scale) felt as "holding"

// Where each command's button is ([arm][button], Table 5.2) and its pulse is felt (Table 5.1).
struct Placement {
  int arm, button, place;
};
Placement PlacementOf(TpoCommand c) {
  switch (c) {
    case TpoCommand::kRightForce: return {1, 0, 0};  // R1, right forearm
    case TpoCommand::kGripper: return {1, 1, 1};     // R2, right finger
    case TpoCommand::kLeftForce: return {0, 0, 0};   // L1, left forearm
    case TpoCommand::kChange: return {0, 1, 1};      // L2, left finger
  }
  return {1, 0, 0};
}

double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

}  // namespace

HapticCondition ParseHapticCondition(const std::string& text) {
  if (text == "A") return HapticCondition::kA;
  if (text == "B") return HapticCondition::kB;
  if (text == "C") return HapticCondition::kC;
  throw std::invalid_argument("--condition '" + text +
                              "': expected A (no haptics, a second person on voice commands), B (ring buttons) or C "
                              "(buttons and haptic feedback)");
}

const char* ConditionName(HapticCondition c) {
  return c == HapticCondition::kA ? "A" : c == HapticCondition::kB ? "B" : "C";
}

const char* CommandWord(TpoCommand c) {
  switch (c) {
    case TpoCommand::kRightForce: return "Right";
    case TpoCommand::kLeftForce: return "Left";
    case TpoCommand::kGripper: return "Gripper";
    case TpoCommand::kChange: return "Change";
  }
  return "?";
}

CommandTiming CommandTiming::Draw(std::mt19937_64* rng) {
  auto normal = [&](double mean, double sd, double lo, double hi) {
    return Clamp(std::normal_distribution<double>(mean, sd)(*rng), lo, hi);
  };
  CommandTiming t;
  t.speech_s = normal(0.5, 0.1, 0.3, 0.8);
  t.helper_reaction_s = normal(1.0, 0.3, 0.5, 2.0);
  t.ok_s = normal(0.35, 0.08, 0.2, 0.6);
  t.press_reach_s = normal(0.3, 0.08, 0.15, 0.6);
  t.press_hold_s = normal(0.15, 0.04, 0.06, 0.3);
  t.tactile_reaction_s = normal(0.15, 0.03, 0.1, 0.25);
  t.glance_s = normal(0.5, 0.15, 0.25, 1.0);
  t.visual_delay_s = normal(0.25, 0.04, 0.18, 0.35);
  t.grasp_settle_s = normal(1.0, 0.3, 0.5, 2.0);
  return t;
}

OperatorCommands::OperatorCommands(HapticCondition condition, const CommandTiming& timing)
    : condition_(condition), timing_(timing) {}

void OperatorCommands::Observe(double now, const CommandPerception& p) {
  if (!seen_.empty() && seen_.back().first >= now) {
    seen_.back().second = p;  // observed twice this cycle
    return;
  }
  seen_.emplace_back(now, p);
  // Keep one view older than the delay (the one the operator sees now).
  while (seen_.size() > 2 && seen_[1].first <= now - timing_.visual_delay_s) seen_.pop_front();
}

namespace {
const CommandPerception kNothingPerceived;
}  // namespace

const CommandPerception& OperatorCommands::Felt() const { return seen_.empty() ? kNothingPerceived : seen_.back().second; }

const CommandPerception& OperatorCommands::Seen(double now) const {
  if (seen_.empty()) return kNothingPerceived;
  for (auto it = seen_.rbegin(); it != seen_.rend(); ++it)
    if (it->first <= now - timing_.visual_delay_s) return it->second;
  return seen_.front().second;
}

bool OperatorCommands::SeenDone(const CommandPerception& seen) const {
  switch (command_) {
    case TpoCommand::kRightForce: return seen.force_active[1] != before_.force_active[1];
    case TpoCommand::kLeftForce: return seen.force_active[0] != before_.force_active[0];
    case TpoCommand::kChange: return seen.left_on_base != before_.left_on_base;
    case TpoCommand::kGripper: return std::abs(seen.gripper_opening - before_.gripper_opening) >= kSeenMotion;
  }
  return false;
}

bool OperatorCommands::FeltAck(const CommandPerception& felt) const {
  const Placement p = PlacementOf(command_);
  return felt.vibrating[p.arm][p.place];
}

void OperatorCommands::Issue(TpoCommand command, double now) {
  command_ = command;
  ++commands_;
  tries_ = 0;
  gave_up_ = false;
  ack_felt_at_ = -1.0;
  before_ = Seen(now);
  if (condition_ == HapticCondition::kA) {
    state_ = State::kSpeaking;
    until_ = now + timing_.speech_s;
    ++spoken_;
  } else {
    state_ = State::kReaching;
    until_ = now + timing_.press_reach_s;
  }
}

bool OperatorCommands::Step(double now, const std::function<void(TpoCommand)>& execute) {
  const CommandPerception& perceived = Felt();
  const Placement place = PlacementOf(command_);
  switch (state_) {
    case State::kIdle:
      return false;
    case State::kSpeaking:  // the word is out: the helper reacts
      if (now >= until_) {
        state_ = State::kHelper;
        until_ = now + timing_.helper_reaction_s;
      }
      return false;
    case State::kHelper:  // the helper clicks it and answers
      if (now >= until_) {
        execute(command_);
        state_ = State::kOk;
        until_ = now + timing_.ok_s;
      }
      return false;
    case State::kOk:
      if (now < until_) return false;
      state_ = State::kIdle;
      return true;
    case State::kReaching:
      if (now >= until_) {
        pressed_[place.arm][place.button] = true;
        ++presses_;
        ++tries_;
        if (tries_ > 1) ++repeats_;
        state_ = State::kHolding;
        until_ = now + timing_.press_hold_s;
      }
      return false;
    case State::kHolding:
      if (FeltAck(perceived) && ack_felt_at_ < 0) ack_felt_at_ = now;
      if (now >= until_) {
        pressed_[place.arm][place.button] = false;
        released_at_ = now;
        state_ = State::kConfirming;
      }
      return false;
    case State::kConfirming: {
      if (FeltAck(perceived) && ack_felt_at_ < 0) ack_felt_at_ = now;
      if (ack_felt_at_ >= 0 && now >= ack_felt_at_ + timing_.tactile_reaction_s) {
        state_ = State::kIdle;
        return true;
      }
      // No pulse felt: a look at the monitor or the robot, until the change shows.
      if (now < released_at_ + timing_.glance_s) return false;
      if (SeenDone(Seen(now))) {
        state_ = State::kIdle;
        return true;
      }
      if (now < released_at_ + timing_.glance_s + timing_.look_timeout_s) return false;
      if (tries_ >= kMaxTries) {
        gave_up_ = true;
        state_ = State::kIdle;
        return true;
      }
      state_ = State::kReaching;  // it did not take: press again
      until_ = now + timing_.press_reach_s;
      return false;
    }
  }
  return false;
}

void OperatorCommands::StartGraspWait(double) {
  still_since_ = -1.0;
  last_opening_t_ = -1.0;
  squeeze_felt_at_ = -1.0;
}

bool OperatorCommands::GraspSensed(double now) {
  const CommandPerception& perceived = Felt();
  // Felt: the right finger belt squeezes as the grasp force builds.
  if (perceived.squeeze[1][1] >= kGraspSqueeze && squeeze_felt_at_ < 0) squeeze_felt_at_ = now;
  if (squeeze_felt_at_ >= 0 && now >= squeeze_felt_at_ + timing_.tactile_reaction_s) return true;
  // Seen: the jaws closed on something and have looked still for grasp_settle_s (judged on
  // views 0.1 s apart: a rate over one cycle reads nothing but noise).
  const double opening = Seen(now).gripper_opening;
  if (last_opening_t_ < 0) {
    last_opening_ = opening;
    last_opening_t_ = now;
  } else if (now - last_opening_t_ >= 0.1) {
    const double rate = std::abs(opening - last_opening_) / (now - last_opening_t_);
    const bool still = rate < kStillRate && opening > 0.05 && opening < 0.9;  // stopped on something
    if (!still) still_since_ = -1.0;
    else if (still_since_ < 0) still_since_ = last_opening_t_;  // still since the previous look
    last_opening_ = opening;
    last_opening_t_ = now;
  }
  return still_since_ >= 0 && now - still_since_ >= timing_.grasp_settle_s;
}

}  // namespace marionette
