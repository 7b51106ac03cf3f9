// Steady-state ticking allocates nothing: counts global operator new while ticking the
// benchmark trees (after a first warm-up run has filled the caches).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "bt_test_helpers.h"

// GCC pairs the replaced operator new/delete with malloc/free and warns (a false positive).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace marionette::bt {
namespace {

using testing::Harness;
using testing::N;

long AllocationsPerRun(NodeDescription control) {
  Harness h;
  h.Build(N("Repeat", {{"num_cycles", "50"}}, {std::move(control)}));
  h.bb().Set("x", 0);
  while (h.tree->TickOnce() == NodeStatus::kRunning) {
  }
  g_allocations = 0;
  g_counting = true;
  while (h.tree->TickOnce() == NodeStatus::kRunning) {
  }
  g_counting = false;
  return g_allocations;
}

NodeDescription Leaves(const std::string& control, const NodeDescription& leaf) {
  return N(control, {}, std::vector<NodeDescription>(20, leaf));
}

TEST(BtAllocations, SteadyStateTicksDoNotAllocate) {
  EXPECT_EQ(AllocationsPerRun(Leaves("Sequence", N("AlwaysSuccess"))), 0);
  EXPECT_EQ(AllocationsPerRun(Leaves("ReactiveSequence", N("AlwaysSuccess"))), 0);
  EXPECT_EQ(AllocationsPerRun(Leaves("Sequence", N("ScriptCondition", {{"code", "x < 1000000"}}))), 0);
  EXPECT_EQ(AllocationsPerRun(Leaves("Fallback", N("Inverter", {}, {N("AlwaysSuccess")}))), 0);
  EXPECT_EQ(AllocationsPerRun(Leaves("Sequence", N("Script", {{"code", "x += 1"}, {"_skipIf", "x < 0"}}))), 0);
}

}  // namespace
}  // namespace marionette::bt
