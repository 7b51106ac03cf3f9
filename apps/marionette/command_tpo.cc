// `marionette tpo stream FILE.csv`: plays an operator CSV recording over UDP in real time, to a
// mission run with `--operator udp:PORT` (or a robot's TPO node): the same rows a phone or VR
// app would send (operator_input/udp_pose_source.h).

#include <chrono>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "marionette/operator_input/csv_pose_source.h"
#include "marionette/operator_input/udp_pose_source.h"

namespace marionette::cli {
namespace {

constexpr const char* kUsage = R"(usage: marionette tpo stream FILE.csv [--to ADDRESS:PORT] [--speed S]

Sends the rows of an operator CSV recording (header t,source,x,y,z,qx,qy,qz,qw,event) as UDP
datagrams, each row at its time t (divided by --speed, default 1), to ADDRESS:PORT (default
127.0.0.1:5005) -- e.g. to `marionette run tpo-arms-workspace --out DIR --operator udp:5005`.
Rows the CSV reader rejects (NaN, malformed) are reported and not sent. Prints a JSON summary.
)";

}  // namespace

int RunTpoCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--to", "--speed"}, {});
  if (args.help || args.positional.size() != 2 || args.positional[0] != "stream") {
    std::cout << kUsage;
    return args.help ? 0 : 2;
  }
  const std::string to = args.Get("--to", "127.0.0.1:5005");
  std::string address;
  int port = 0;
  if (!ParseAddressPort(to, &address, &port) || address.empty())
    throw std::invalid_argument("--to " + to + ": expected ADDRESS:PORT with PORT 1..65535");
  const double speed = args.GetDouble("--speed", 1.0);
  if (!(speed > 0) || speed > 1000) throw std::invalid_argument("--speed must be in (0, 1000]");

  CsvPoseSource csv(args.positional[1]);
  UdpPoseSender sender(address, port);
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  long sent_samples = 0, sent_events = 0, send_failures = 0;
  const auto start = std::chrono::steady_clock::now();
  // 100 Hz: every 10 ms the rows that are due go out together.
  for (int tick = 0;; ++tick) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * tick));
    const double now = speed * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    samples.clear();
    events.clear();
    const bool more = csv.Poll(now, &samples, &events);
    // Rows are stamped on the played-back clock, so a receiver sees the pace they are sent at.
    for (WristPoseSample& s : samples) s.t /= speed;
    for (OperatorEvent& e : events) e.t /= speed;
    if (!samples.empty() || !events.empty()) {
      if (!sender.SendRows(samples, events)) {
        ++send_failures;
        std::cerr << "marionette tpo stream: " << sender.last_error() << "\n";
      }
      sent_samples += static_cast<long>(samples.size());
      sent_events += static_cast<long>(events.size());
    }
    if (!more) break;
  }
  for (const std::string& line : csv.rejection_log()) std::cerr << "marionette tpo stream: rejected " << line << "\n";
  nlohmann::json summary = {{"file", args.positional[1]},
                            {"to", to},
                            {"sent_samples", sent_samples},
                            {"sent_events", sent_events},
                            {"rejected_rows", csv.rejected_samples()},
                            {"send_failures", send_failures},
                            {"duration_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
  std::cout << summary.dump(2) << "\n";
  return send_failures == 0 ? 0 : 1;
}

}  // namespace marionette::cli
