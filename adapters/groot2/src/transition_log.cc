#include "marionette/groot2/transition_log.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <map>
#include <stdexcept>

#include "marionette/bt_xml/bt_xml.h"

namespace marionette::groot2 {
namespace {

constexpr char kMagic[] = "BTCPP4-FileLogger2";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;

template <typename T>
void WriteLittleEndian(std::ofstream& out, T value, std::size_t bytes = sizeof(T)) {
  char buffer[8];
  for (std::size_t i = 0; i < bytes; ++i) buffer[i] = static_cast<char>((static_cast<uint64_t>(value) >> (8 * i)) & 0xFF);
  out.write(buffer, static_cast<std::streamsize>(bytes));
}

uint64_t ReadLittleEndian(const std::string& data, std::size_t offset, std::size_t bytes) {
  uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(data[offset + i])) << (8 * i);
  return v;
}

}  // namespace

TransitionLogWriter::TransitionLogWriter(bt::Tree& tree, const std::filesystem::path& file) : tree_(tree) {
  if (file.extension() != ".btlog")
    throw std::invalid_argument(file.string() + ": a transition log file must end in .btlog");
  out_.open(file, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::invalid_argument(file.string() + ": cannot open for writing");
  const std::string xml = bt_xml::WriteTreeToXml(tree, true, true);
  out_.write(kMagic, kMagicSize);
  out_.put(static_cast<char>(1));
  WriteLittleEndian<int32_t>(out_, static_cast<int32_t>(xml.size()));
  out_.write(xml.data(), static_cast<std::streamsize>(xml.size()));
  start_us_ = std::chrono::duration_cast<std::chrono::microseconds>(tree.clock().Now()).count();
  WriteLittleEndian<int64_t>(out_, start_us_);
  observer_ = tree.AddStatusObserver(
      [this](std::chrono::nanoseconds t, const bt::TreeNode& node, bt::NodeStatus, bt::NodeStatus status) {
        const int64_t us = std::chrono::duration_cast<std::chrono::microseconds>(t).count() - start_us_;
        WriteLittleEndian<uint64_t>(out_, static_cast<uint64_t>(std::max<int64_t>(us, 0)), 6);
        WriteLittleEndian<uint16_t>(out_, node.uid());
        WriteLittleEndian<uint8_t>(out_, static_cast<uint8_t>(status));
        ++count_;
      });
}

TransitionLogWriter::~TransitionLogWriter() {
  tree_.RemoveStatusObserver(observer_);
  out_.flush();
}

void TransitionLogWriter::Flush() { out_.flush(); }

TransitionLog ReadTransitionLog(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read the file");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& why) { throw std::invalid_argument(file.string() + ": not a .btlog file: " + why); };
  if (data.size() < kMagicSize + 1 + 4 || data.compare(0, kMagicSize, kMagic) != 0) fail("bad header");
  if (static_cast<unsigned char>(data[kMagicSize]) != 1) fail("unsupported protocol version");
  std::size_t offset = kMagicSize + 1;
  const auto xml_size = static_cast<int32_t>(ReadLittleEndian(data, offset, 4));
  offset += 4;
  if (xml_size < 0 || data.size() < offset + static_cast<std::size_t>(xml_size) + 8) fail("truncated tree XML");
  TransitionLog log;
  log.tree_xml = data.substr(offset, static_cast<std::size_t>(xml_size));
  offset += static_cast<std::size_t>(xml_size);
  log.start_time_us = static_cast<int64_t>(ReadLittleEndian(data, offset, 8));
  offset += 8;
  if ((data.size() - offset) % 9 != 0) fail("truncated transition record");
  for (; offset < data.size(); offset += 9) {
    Transition t;
    t.time_us = ReadLittleEndian(data, offset, 6);
    t.uid = static_cast<uint16_t>(ReadLittleEndian(data, offset + 6, 2));
    const auto status = static_cast<uint8_t>(data[offset + 8]);
    if (status > 4) fail("bad status value " + std::to_string(status));
    t.status = static_cast<bt::NodeStatus>(status);
    log.transitions.push_back(t);
  }
  return log;
}

std::vector<std::pair<uint16_t, bt::NodeStatus>> StatusesAt(const TransitionLog& log, uint64_t time_us) {
  std::map<uint16_t, bt::NodeStatus> status;
  for (const Transition& t : log.transitions) {
    if (t.time_us > time_us) break;
    status[t.uid] = t.status;
  }
  return {status.begin(), status.end()};
}

}  // namespace marionette::groot2
