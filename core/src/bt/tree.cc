#include "marionette/core/bt/tree.h"

#include <algorithm>

namespace marionette::bt {

Tree::Tree()
    : context_(std::make_unique<TreeContext>()),
      own_clock_(std::make_unique<ManualClock>()),
      mutex_(std::make_unique<std::mutex>()) {
  context_->clock = own_clock_.get();
}

Tree::~Tree() {
  if (complete_ && !nodes_.empty()) {
    try {
      HaltTree();
    } catch (const std::exception&) {
      // A failing _onHalted script during destruction is ignored.
    }
  }
}

Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

NodeStatus Tree::Tick(bool honour_wake_up) {
  const std::lock_guard<std::mutex> lock(*mutex_);
  TreeNode* r = root();
  if (r == nullptr) throw RuntimeError("Empty Tree");
  NodeStatus status = r->ExecuteTick();
  // A node asked to be ticked again at once (the reference's wake-up signal, polled with a
  // zero timeout: reading it clears it).
  // Bounded, unlike the reference, so that e.g. Repeat num_cycles="-1" of a synchronous child
  // returns RUNNING after a while instead of never returning.
  constexpr long kMaxImmediateReticks = 1'000'000;
  for (long reticks = 0; honour_wake_up && status == NodeStatus::kRunning && reticks < kMaxImmediateReticks;
       ++reticks) {
    const bool woken = context_->wake_up;
    context_->wake_up = false;
    if (!woken) break;
    status = r->ExecuteTick();
  }
  if (IsCompleted(status)) r->ResetStatus();
  return status;
}

NodeStatus Tree::TickOnce() { return Tick(true); }
NodeStatus Tree::TickExactlyOnce() { return Tick(false); }

void Tree::HaltTree() {
  const std::lock_guard<std::mutex> lock(*mutex_);
  TreeNode* r = root();
  if (r == nullptr) return;
  r->HaltNode();
  // As the reference: then every node, in case one did not propagate the halt.
  for (const auto& node : nodes_) node->HaltNode();
  r->ResetStatus();
}

int Tree::AddStatusObserver(StatusChangeCallback callback) {
  const int id = next_observer_id_++;
  context_->observers.emplace_back(id, std::move(callback));
  return id;
}

void Tree::RemoveStatusObserver(int id) {
  auto& v = context_->observers;
  v.erase(std::remove_if(v.begin(), v.end(), [id](const auto& p) { return p.first == id; }), v.end());
}

}  // namespace marionette::bt
