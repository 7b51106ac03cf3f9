#pragma once
// The time source of a behavior tree (Sleep, Delay, Timeout, transition timestamps). The engine
// never sleeps and never reads a system clock: the owner of the tree injects one. ManualClock
// is the deterministic one used by `marionette bt run` and the tests (advanced per tick).

#include <chrono>

namespace marionette::bt {

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic time since an arbitrary epoch.
  virtual std::chrono::nanoseconds Now() const = 0;
};

class ManualClock final : public Clock {
 public:
  explicit ManualClock(std::chrono::nanoseconds start = std::chrono::nanoseconds(0)) : now_(start) {}
  std::chrono::nanoseconds Now() const override { return now_; }
  void Advance(std::chrono::nanoseconds dt) { now_ += dt; }
  void Set(std::chrono::nanoseconds t) { now_ = t; }

 private:
  std::chrono::nanoseconds now_;
};

}  // namespace marionette::bt
