#pragma once
// The rigs' RunUntil: cycles a rig (its `Cycle(extra)` returning false when the viewer was
// closed) until `done()` holds, checked after every cycle, or `seconds` of simulated time pass.
// True when done.
#include <functional>
#include <vector>

namespace marionette {

template <typename Rig>
bool RunRigUntil(Rig& rig, double seconds, const std::function<bool()>& done, const std::vector<double>* extra) {
  static const std::vector<double> kNone;
  const double end = rig.time() + seconds;
  while (rig.time() < end) {
    if (!rig.Cycle(extra ? *extra : kNone)) return false;
    if (done && done()) return true;
  }
  return false;
}

}  // namespace marionette
