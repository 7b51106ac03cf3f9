#include "marionette/operator_input/csv_pose_source.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace marionette {
namespace {

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string ErrorOf(const std::filesystem::path& path) {
  try {
    CsvPoseSource source(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Line numbers in the comments; "\r\n" line ends throughout.
constexpr const char* kMixed =
    "  t,source,x,y,z,qx,qy,qz,qw,event  \r\n"            // 1 header, padded
    "# a recorded operator\r\n"                            // 2 comment
    "0.00,right,0.1,0.2,0.3,0,0,0,2,\r\n"                  // 3 sample (quaternion normalised)
    "0.00,right,,,,,,,,activate\r\n"                       // 4 event
    "\r\n"                                                 // 5 blank
    "0.01,left, 0.5 ,0,0,0,0,0,1,\r\n"                     // 6 sample, padded field
    "0.01,left,abc,0,0,0,0,0,1,\r\n"                       // 7 text in a number
    "0.02,left,nan,0,0,0,0,0,1,\r\n"                       // 8 NaN
    "0.02,left,0,inf,0,0,0,0,1,\r\n"                       // 9 inf
    "0.02,left,0,0,0,0,0,0,1\r\n"                          // 10 9 fields
    "0.02,middle,0,0,0,0,0,0,1,\r\n"                       // 11 unknown source
    "0.02,left,,,,,,,,jump\r\n"                            // 12 unknown event
    "0.02,left,0,0,0,0,0,0,1,activate\r\n"                 // 13 pose and event
    "0.02,left,,,,,,,,\r\n"                                // 14 neither
    "0.005,left,0,0,0,0,0,0,1,\r\n"                        // 15 back in time
    "0.02,left,0,0,0,0,0,0,0,\r\n"                         // 16 zero quaternion
    "0.02,left,0,0,,0,0,0,1,\r\n"                          // 17 pose with a missing field
    "0.03,right,,,,,,,,cp=right_hand\r\n"                  // 18 event
    "0.03,right,,,,,,,,mirror=on\r\n"                      // 19 event
    "0.04,right,,,,,,,,blocking=off\r\n"                   // 20 event
    "0.04,right,,,,,,,,mirror=maybe\r\n"                   // 21 bad toggle
    "0.05,right,,,,,,,,reset_reference\r\n"                // 22 event
    "0.05,left,,,,,,,,record\r\n"                          // 23 extension
    "0.06,left,,,,,,,,replay\r\n"                          // 24 extension
    "0.07,right,,,,,,,,deactivate\r\n"                     // 25 event
    "0.08,right,0.1,0.2,0.3,0,0,0.7071067811865476,0.7071067811865476,\r\n";  // 26 sample

TEST(CsvPoseSource, ForwardsGoodRowsAndCountsEachBadOne) {
  CsvPoseSource source(Write("marionette_operator_mixed.csv", kMixed));
  EXPECT_EQ(source.samples().size(), 3u);
  EXPECT_EQ(source.events().size(), 8u);
  EXPECT_EQ(source.rejected_samples(), 12);
  ASSERT_EQ(source.rejection_log().size(), 12u);

  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_FALSE(source.Poll(1.0, &samples, &events));
  ASSERT_EQ(samples.size(), 3u);
  ASSERT_EQ(events.size(), 8u);

  // Samples: side, position, normalised quaternion.
  EXPECT_EQ(samples[0].side, InputSide::kRight);
  EXPECT_EQ(samples[0].X_OI.translation, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_TRUE(samples[0].X_OI.rotation.isIdentity(1e-15));
  EXPECT_EQ(samples[1].side, InputSide::kLeft);
  EXPECT_DOUBLE_EQ(samples[1].X_OI.translation.x(), 0.5);
  EXPECT_DOUBLE_EQ(samples[2].t, 0.08);
  const Eigen::Matrix3d Rz90 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(samples[2].X_OI.rotation.isApprox(Rz90, 1e-12));

  // Events in file order, with their payloads.
  using Type = OperatorEventType;
  const std::vector<Type> types = {Type::kActivate, Type::kSetControlPoint, Type::kMirror,
                                   Type::kBlocking, Type::kResetReference, Type::kRecordPose,
                                   Type::kReplay, Type::kDeactivate};
  for (std::size_t i = 0; i < types.size(); ++i) EXPECT_EQ(events[i].type, types[i]) << i;
  EXPECT_EQ(events[1].control_point, "right_hand");
  EXPECT_TRUE(events[2].enabled);
  EXPECT_FALSE(events[3].enabled);
  EXPECT_EQ(events[5].side, InputSide::kLeft);
  EXPECT_DOUBLE_EQ(events[7].t, 0.07);
}

TEST(CsvPoseSource, RejectionMessagesNameFileLineAndReason) {
  CsvPoseSource source(Write("marionette_operator_mixed.csv", kMixed));
  const std::vector<std::string>& log = source.rejection_log();
  ASSERT_EQ(log.size(), 12u);
  const std::vector<std::string> expected = {
      "marionette_operator_mixed.csv:7: x: 'abc' is not a number",
      "marionette_operator_mixed.csv:8: x: 'nan' is not finite",
      "marionette_operator_mixed.csv:9: y: 'inf' is not finite",
      "marionette_operator_mixed.csv:10: expected 10 fields (t,source,x,y,z,qx,qy,qz,qw,event), found 9",
      "marionette_operator_mixed.csv:11: source: 'middle', expected 'left' or 'right'",
      "marionette_operator_mixed.csv:12: event: unknown 'jump', expected activate",
      "marionette_operator_mixed.csv:13: has both pose fields and an event 'activate'",
      "marionette_operator_mixed.csv:14: has neither a pose",
      "marionette_operator_mixed.csv:15: t = 0.005 goes back in time (previous row t = 0.01)",
      "marionette_operator_mixed.csv:16: quaternion (qx,qy,qz,qw) has zero norm",
      "marionette_operator_mixed.csv:17: z: empty, a pose row needs all 7 numbers",
      "marionette_operator_mixed.csv:21: event: 'mirror=maybe', expected mirror=on or mirror=off",
  };
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(Contains(log[i], expected[i])) << log[i] << "\n  expected: " << expected[i];
}

TEST(CsvPoseSource, WrongHeaderThrowsWithFileLineAndFoundText) {
  const std::string e = ErrorOf(Write("marionette_operator_bad_header.csv",
                                      "time,source,x,y,z,qx,qy,qz,qw,event\n0,left,0,0,0,0,0,0,1,\n"));
  EXPECT_TRUE(Contains(e, "marionette_operator_bad_header.csv:1: expected header "
                          "'t,source,x,y,z,qx,qy,qz,qw,event', found "
                          "'time,source,x,y,z,qx,qy,qz,qw,event'")) << e;
  // A header missing its last column, and a file with no header at all.
  EXPECT_TRUE(Contains(ErrorOf(Write("marionette_operator_short_header.csv", "t,source,x,y,z,qx,qy,qz,qw\n")),
                       "short_header.csv:1: expected header")) << e;
  EXPECT_TRUE(Contains(ErrorOf(Write("marionette_operator_no_header.csv", "0,left,0,0,0,0,0,0,1,\n")),
                       "no_header.csv:1: expected header 't,source,x,y,z,qx,qy,qz,qw,event', found "
                       "'0,left,0,0,0,0,0,0,1,'"));
  EXPECT_TRUE(Contains(ErrorOf(Write("marionette_operator_empty.csv", "")), "empty.csv:1: expected header"));
}

TEST(CsvPoseSource, MissingFileThrowsNamingIt) {
  const std::string e = ErrorOf("/nonexistent/marionette_operator.csv");
  EXPECT_TRUE(Contains(e, "/nonexistent/marionette_operator.csv: cannot read operator CSV")) << e;
  EXPECT_TRUE(Contains(ErrorOf(std::filesystem::temp_directory_path()), "is a directory"));
}

TEST(CsvPoseSource, HeaderOnlyAndCommentsBeforeHeaderAreFine) {
  CsvPoseSource source(Write("marionette_operator_header_only.csv",
                             "\xEF\xBB\xBF# exported\n\nt,source,x,y,z,qx,qy,qz,qw,event\n"));
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_FALSE(source.Poll(0.0, &samples, &events));
  EXPECT_TRUE(samples.empty());
  EXPECT_EQ(source.rejected_samples(), 0);
}

TEST(CsvPoseSource, PollReleasesRowsByTimeAndReportsExhaustion) {
  auto source = CsvPoseSource::FromText(
      "t,source,x,y,z,qx,qy,qz,qw,event\n"
      "0.00,right,0,0,0,0,0,0,1,\n"
      "0.01,right,0,0,0,0,0,0,1,\n"
      "0.01,right,,,,,,,,activate\n"
      "0.02,left,0,0,0,0,0,0,1,\n"
      "0.03,left,,,,,,,,deactivate\n",
      "timed.csv");
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_TRUE(source.Poll(-0.5, &samples, &events));
  EXPECT_TRUE(samples.empty());
  EXPECT_TRUE(source.Poll(0.005, &samples, &events));
  EXPECT_EQ(samples.size(), 1u);
  EXPECT_TRUE(source.Poll(0.01, &samples, &events));  // rows at exactly `now` are released
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(events.size(), 1u);
  EXPECT_TRUE(source.Poll(0.025, &samples, &events));
  EXPECT_EQ(samples.size(), 3u);
  EXPECT_FALSE(source.Poll(0.03, &samples, &events));  // the last row is out
  EXPECT_EQ(events.size(), 2u);
  EXPECT_FALSE(source.Poll(10.0, &samples, &events));
  EXPECT_EQ(samples.size(), 3u);
  EXPECT_DOUBLE_EQ(source.end_time(), 0.03);

  // Rewind plays the file again.
  source.Rewind();
  samples.clear();
  events.clear();
  EXPECT_FALSE(source.Poll(1.0, &samples, &events));
  EXPECT_EQ(samples.size(), 3u);
}

TEST(CsvPoseSource, TimeOffsetShiftsPlaybackOntoTheControllerClock) {
  auto source = CsvPoseSource::FromText(
      "t,source,x,y,z,qx,qy,qz,qw,event\n"
      "10.0,left,0,0,0,0,0,0,1,\n"
      "10.5,left,0,0,0,0,0,0,1,\n",
      "offset.csv");
  // CSV time 10 plays at controller time 0.
  source.SetTimeOffset(10.0);
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_TRUE(source.Poll(0.0, &samples, &events));
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_DOUBLE_EQ(samples[0].t, 0.0);
  EXPECT_FALSE(source.Poll(0.5, &samples, &events));
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_DOUBLE_EQ(samples[1].t, 0.5);
  // The stored rows keep their CSV times.
  EXPECT_DOUBLE_EQ(source.samples()[1].t, 10.5);
  EXPECT_THROW(source.SetTimeOffset(NAN), std::invalid_argument);
}

TEST(CsvPoseSource, RejectionLogIsCappedButEveryRowCounted) {
  std::string text = "t,source,x,y,z,qx,qy,qz,qw,event\n";
  for (int i = 0; i < 1500; ++i) text += "0,left,oops,0,0,0,0,0,1,\n";
  text += "1,left,0,0,0,0,0,0,1,\n";
  const auto source = CsvPoseSource::FromText(text, "many.csv");
  EXPECT_EQ(source.rejected_samples(), 1500);
  EXPECT_EQ(source.rejection_log().size(), CsvPoseSource::kMaxLoggedRejections);
  EXPECT_EQ(source.rejection_log().back(), "many.csv:1001: x: 'oops' is not a number");
  EXPECT_EQ(source.samples().size(), 1u);
}

TEST(CsvPoseSource, StrictNumbersAndEvents) {
  const auto source = CsvPoseSource::FromText(
      "t,source,x,y,z,qx,qy,qz,qw,event\n"
      "0,left,1e400,0,0,0,0,0,1,\n"       // 2 overflow
      "0,left,0x10,0,0,0,0,0,1,\n"        // 3 hexadecimal
      "0,left,1.5.2,0,0,0,0,0,1,\n"       // 4 trailing garbage
      "0,left,+0.5,-0.5,1e-3,0,0,0,1,\n"  // 5 fine: signs and exponents
      ",left,0,0,0,0,0,0,1,\n"            // 6 no time
      "0,Left,0,0,0,0,0,0,1,\n"           // 7 case matters
      "0,left,,,,,,,,cp=\n"               // 8 no control point name
      "0,left,,,,,,,,Activate\n"          // 9 case matters
      "0,left,0,0,0,0,0,0,1,,\n"          // 10 11 fields
      "0,left,,,,,,,,cp= left_hand \n",   // 11 fine: the name is trimmed
      "strict.csv");
  EXPECT_EQ(source.samples().size(), 1u);
  ASSERT_EQ(source.events().size(), 1u);
  EXPECT_EQ(source.events()[0].control_point, "left_hand");
  EXPECT_EQ(source.rejected_samples(), 8);
  const std::vector<std::string>& log = source.rejection_log();
  ASSERT_EQ(log.size(), 8u);
  EXPECT_EQ(log[0], "strict.csv:2: x: '1e400' is out of the range of a double");
  EXPECT_EQ(log[1], "strict.csv:3: x: '0x10' is not a number");
  EXPECT_EQ(log[2], "strict.csv:4: x: '1.5.2' is not a number");
  EXPECT_EQ(log[3], "strict.csv:6: t: empty, expected a time in seconds");
  EXPECT_EQ(log[4], "strict.csv:7: source: 'Left', expected 'left' or 'right'");
  EXPECT_EQ(log[5], "strict.csv:8: event: 'cp=' names no control point, expected cp=<name>");
  EXPECT_TRUE(Contains(log[6], "strict.csv:9: event: unknown 'Activate'"));
  EXPECT_EQ(log[7], "strict.csv:10: expected 10 fields (t,source,x,y,z,qx,qy,qz,qw,event), found 11");
}

TEST(CsvPoseSource, RandomGarbageIsRejectedNeverForwardedAsNonFinite) {
  // Mutations of good rows (fixed seed): every row is either forwarded finite or counted.
  const std::string good[] = {"0.5,left,0.1,-0.2,0.3,0,0,0.3,1,", "0.5,right,,,,,,,,cp=arm",
                              "0.5,left,,,,,,,,mirror=off"};
  const std::string alphabet = "0123456789.,-+eE nanif\t\r#=abcdlrt";
  std::mt19937 random(7);
  std::string text = "t,source,x,y,z,qx,qy,qz,qw,event\n";
  long rows = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string row = good[random() % 3];
    for (int edits = 1 + random() % 3; edits > 0; --edits) {
      const std::size_t at = random() % (row.size() + 1);
      switch (random() % 3) {
        case 0: row.insert(at, 1, alphabet[random() % alphabet.size()]); break;
        case 1: if (at < row.size()) row.erase(at, 1); break;
        default: if (at < row.size()) row[at] = static_cast<char>(random() % 256); break;
      }
    }
    if (row.find('\n') != std::string::npos) continue;
    text += row + "\n";
    ++rows;
  }
  const auto source = CsvPoseSource::FromText(text, "fuzz.csv");
  long skipped = 0;  // rows that became blank or a comment
  for (std::size_t begin = text.find('\n') + 1; begin < text.size();) {
    const std::size_t end = text.find('\n', begin);
    std::string_view line = std::string_view(text).substr(begin, end - begin);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t' || line.front() == '\r'))
      line.remove_prefix(1);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
      line.remove_suffix(1);
    if (line.empty() || line.front() == '#') ++skipped;
    begin = end + 1;
  }
  EXPECT_EQ(static_cast<long>(source.samples().size() + source.events().size()) + source.rejected_samples() +
                skipped, rows);
  EXPECT_GT(source.rejected_samples(), rows / 2);
  for (const WristPoseSample& s : source.samples()) {
    EXPECT_TRUE(std::isfinite(s.t) && s.X_OI.AllFinite());
    EXPECT_NEAR(std::abs(s.X_OI.rotation.determinant()), 1.0, 1e-9);
  }
}

TEST(WriteOperatorCsv, RoundTripsThroughCsvPoseSource) {
  std::vector<WristPoseSample> samples;
  for (int i = 0; i < 50; ++i) {
    WristPoseSample s;
    s.t = 0.01 * i;
    s.side = i % 2 ? InputSide::kLeft : InputSide::kRight;
    s.X_OI.translation = Eigen::Vector3d(0.1 * i, -1.0 / 3.0, 1e-7 * i);
    s.X_OI.rotation = Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    samples.push_back(s);
  }
  std::vector<OperatorEvent> events(8);
  const OperatorEventType types[] = {OperatorEventType::kActivate,        OperatorEventType::kSetControlPoint,
                                     OperatorEventType::kMirror,          OperatorEventType::kBlocking,
                                     OperatorEventType::kResetReference,  OperatorEventType::kRecordPose,
                                     OperatorEventType::kReplay,          OperatorEventType::kDeactivate};
  for (int i = 0; i < 8; ++i) {
    events[i].t = 0.05 * i;
    events[i].side = i % 3 ? InputSide::kLeft : InputSide::kRight;
    events[i].type = types[i];
    events[i].enabled = i == 2;
  }
  events[1].control_point = "left_forearm";

  const auto path = std::filesystem::temp_directory_path() / "marionette_operator_out" / "recording.csv";
  std::filesystem::remove_all(path.parent_path());
  WriteOperatorCsv(path, samples, events);
  CsvPoseSource source(path);
  EXPECT_EQ(source.rejected_samples(), 0) << (source.rejection_log().empty() ? "" : source.rejection_log()[0]);
  ASSERT_EQ(source.samples().size(), samples.size());
  ASSERT_EQ(source.events().size(), events.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(source.samples()[i].t, samples[i].t);  // exact: shortest round-trip numbers
    EXPECT_EQ(source.samples()[i].side, samples[i].side);
    EXPECT_EQ(source.samples()[i].X_OI.translation, samples[i].X_OI.translation);
    EXPECT_TRUE(source.samples()[i].X_OI.rotation.isApprox(samples[i].X_OI.rotation, 1e-14)) << i;
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(source.events()[i].t, events[i].t);
    EXPECT_EQ(source.events()[i].side, events[i].side);
    EXPECT_EQ(source.events()[i].type, events[i].type);
    EXPECT_EQ(source.events()[i].enabled, events[i].enabled);
    EXPECT_EQ(source.events()[i].control_point, events[i].control_point);
  }
}

TEST(WriteOperatorCsv, WritesTheDocumentedRowsInTimeOrder) {
  WristPoseSample s;
  s.t = 0.5;
  s.side = InputSide::kRight;
  s.X_OI.translation = Eigen::Vector3d(0.1, 0, -2);
  OperatorEvent activate{0.5, InputSide::kRight, OperatorEventType::kActivate, "", false};
  OperatorEvent early{0.25, InputSide::kLeft, OperatorEventType::kMirror, "", true};
  EXPECT_EQ(FormatOperatorCsv({s}, {activate, early}),
            "t,source,x,y,z,qx,qy,qz,qw,event\n"
            "0.25,left,,,,,,,,mirror=on\n"
            "0.5,right,0.1,0,-2,0,0,0,1,\n"
            "0.5,right,,,,,,,,activate\n");
}

TEST(WriteOperatorCsv, RefusesWhatCannotBeReadBack) {
  WristPoseSample bad;
  bad.X_OI.translation.x() = NAN;
  try {
    FormatOperatorCsv({WristPoseSample{}, bad}, {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "samples[1]: pose X_OI is not finite");
  }
  OperatorEvent cp{0.0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "a,b", false};
  EXPECT_THROW(FormatOperatorCsv({}, {cp}), std::invalid_argument);
  cp.control_point = "";
  EXPECT_THROW(FormatOperatorCsv({}, {cp}), std::invalid_argument);
  EXPECT_THROW(WriteOperatorCsv("/proc/marionette/forbidden.csv", {}, {}), std::runtime_error);
}

}  // namespace
}  // namespace marionette
