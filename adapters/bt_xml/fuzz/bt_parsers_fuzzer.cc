// libFuzzer target for the behavior-tree parsers: every input is parsed (and evaluated) as a
// script, and parsed as a BehaviorTree.CPP XML document, instantiated with the builtin nodes
// and ticked a few times. Bad input must end in an exception, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "marionette/bt_xml/bt_xml.h"
#include "marionette/core/bt/script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace marionette;
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const bt::Factory factory;

  try {
    auto bb = bt::Blackboard::Create();
    bb->Set("x", 1);
    bb->Set("s", std::string("text"));
    const bt::EnumsTable enums = {{"RED", 1}};
    bt::Script::Parse(text).Evaluate({bb.get(), &enums});
  } catch (const std::exception&) {
  }

  // Includes would read arbitrary files (/dev/zero...): not for fuzzing.
  if (text.find("include") != std::string::npos) return 0;
  try {
    bt::ManualClock clock;
    bt::TreeOptions options;
    options.clock = &clock;
    bt::Tree tree = bt::BuildTree(bt_xml::ParseDocument(text, "fuzz.xml"), factory, options);
    for (int i = 0; i < 5; ++i) {
      // Without the immediate re-ticks: Repeat num_cycles="-1" of a synchronous child would
      // otherwise loop forever, as in the reference.
      if (tree.TickExactlyOnce() != bt::NodeStatus::kRunning) break;
      clock.Advance(std::chrono::milliseconds(10));
    }
  } catch (const std::exception&) {
  }
  return 0;
}
