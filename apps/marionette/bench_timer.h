#pragma once
// Timing helper for `marionette bench`: runs a callable in batches and reports the median and
// 99th percentile of the per-call time over batches (robust to the odd interruption).

#include <algorithm>
#include <chrono>
#include <vector>

#include <nlohmann/json.hpp>

namespace marionette::cli {

struct Timing {
  double median_us = 0.0;
  double p99_us = 0.0;
  long calls = 0;
};

template <typename F>
Timing TimeCalls(F&& f, int batches = 200, int calls_per_batch = 50) {
  for (int i = 0; i < calls_per_batch * 5; ++i) f();  // warm up
  std::vector<double> per_call;
  per_call.reserve(batches);
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls_per_batch; ++i) f();
    const auto stop = std::chrono::steady_clock::now();
    per_call.push_back(std::chrono::duration<double, std::micro>(stop - start).count() / calls_per_batch);
  }
  std::sort(per_call.begin(), per_call.end());
  Timing t;
  t.median_us = per_call[per_call.size() / 2];
  t.p99_us = per_call[std::min(per_call.size() - 1, per_call.size() * 99 / 100)];
  t.calls = static_cast<long>(batches) * calls_per_batch;
  return t;
}

// {"median_us", "p99_us", "calls"}: how every bench prints a timing.
inline nlohmann::json TimingJson(const Timing& t) {
  return {{"median_us", t.median_us}, {"p99_us", t.p99_us}, {"calls", t.calls}};
}

}  // namespace marionette::cli
