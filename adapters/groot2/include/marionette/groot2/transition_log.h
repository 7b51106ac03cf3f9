#pragma once
// State-transition log of a behavior tree in Groot2's .btlog format (BehaviorTree.CPP's
// FileLogger2), so a run can be replayed in Groot2 or with ReadTransitionLog:
//
//   "BTCPP4-FileLogger2"  uint8 protocol (1)  int32 xml_size  xml (the tree with _uid, as
//   the Groot2 monitor sends it)  int64 t0_us  then 9 bytes per transition:
//   uint48 t_us (since t0)  uint16 node uid  uint8 new status (0 IDLE 1 RUNNING 2 SUCCESS
//   3 FAILURE 4 SKIPPED), all little-endian.
//
// Times come from the tree's clock (deterministic with a ManualClock).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "marionette/core/bt/tree.h"

namespace marionette::groot2 {

struct Transition {
  uint64_t time_us = 0;  // since the log's t0
  uint16_t uid = 0;
  bt::NodeStatus status = bt::NodeStatus::kIdle;
};

struct TransitionLog {
  std::string tree_xml;
  int64_t start_time_us = 0;
  std::vector<Transition> transitions;
};

// Records every status change of `tree` while alive. Throws std::invalid_argument when the
// file cannot be written or does not end in ".btlog".
class TransitionLogWriter {
 public:
  TransitionLogWriter(bt::Tree& tree, const std::filesystem::path& file);
  ~TransitionLogWriter();
  TransitionLogWriter(const TransitionLogWriter&) = delete;
  TransitionLogWriter& operator=(const TransitionLogWriter&) = delete;
  void Flush();
  std::size_t transitions_written() const { return count_; }

 private:
  bt::Tree& tree_;
  std::ofstream out_;
  int observer_ = 0;
  int64_t start_us_ = 0;
  std::size_t count_ = 0;
};

// Reads a .btlog file. Throws std::invalid_argument naming the file and what is wrong.
TransitionLog ReadTransitionLog(const std::filesystem::path& file);

// Replays a log up to `time_us`: the status of every node uid seen, as it was then.
std::vector<std::pair<uint16_t, bt::NodeStatus>> StatusesAt(const TransitionLog& log, uint64_t time_us);

}  // namespace marionette::groot2
