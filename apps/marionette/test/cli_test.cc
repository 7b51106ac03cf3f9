#include <gtest/gtest.h>

#include "cli_runner.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "marionette/perception/image_io.h"

namespace {

using nlohmann::json;

using marionette::testing::RunCli;
using marionette::testing::WriteFile;
using Output = marionette::testing::CliOutput;
using marionette::RgbImage;
using marionette::WriteRgbImage;


// Branching tree, a link reached only through fixed joints, all joint kinds.
constexpr const char* kUrdf = R"(<robot name="cli_bot">
  <link name="base"/><link name="mount"/><link name="arm"/><link name="slider"/><link name="wheel"/><link name="cam"/>
  <joint name="mount_fixed" type="fixed"><parent link="base"/><child link="mount"/><origin xyz="0 0 0.5" rpy="0 0 0.3"/></joint>
  <joint name="shoulder" type="revolute"><parent link="mount"/><child link="arm"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1.5" velocity="2" effort="30"/></joint>
  <joint name="rail" type="prismatic"><parent link="base"/><child link="slider"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.4" velocity="0.3" effort="200"/></joint>
  <joint name="spin" type="continuous"><parent link="slider"/><child link="wheel"/><origin xyz="0 0.2 0"/><axis xyz="0 0 1"/></joint>
  <joint name="cam_fixed" type="fixed"><parent link="arm"/><child link="cam"/><origin xyz="0.3 0 0.05" rpy="0.2 0.1 0"/></joint>
</robot>)";

TEST(CliModelInfo, ListsMovableJointsInFileOrderWithLimits) {
  const Output o = RunCli("model info " + WriteFile("cli_bot.urdf", kUrdf).string());
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["root"], "base");
  ASSERT_EQ(j["joints"].size(), 3u);
  EXPECT_EQ(j["joints"][0]["name"], "shoulder");
  EXPECT_EQ(j["joints"][0]["type"], "revolute");
  EXPECT_EQ(j["joints"][0]["limits"]["upper"], 1.5);
  EXPECT_EQ(j["joints"][1]["limits"]["velocity"], 0.3);
  EXPECT_EQ(j["joints"][2]["type"], "continuous");
  EXPECT_TRUE(j["joints"][2]["limits"]["lower"].is_null());
  EXPECT_EQ(j["links"].size(), 6u);
}

TEST(CliModelKin, PoseAndJacobianOfALinkBehindFixedJoints) {
  const auto path = WriteFile("cli_bot.urdf", kUrdf);
  const Output o = RunCli("model kin " + path.string() + " --link cam --q 0.4,0.1,2.0");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_EQ(j["jacobian"].size(), 6u);
  ASSERT_EQ(j["jacobian"][0].size(), 3u);
  EXPECT_EQ(j["joints"], json({"shoulder", "rail", "spin"}));
  // Columns of joints off the chain (rail, spin) are zero; shoulder's angular column is its axis.
  for (int r = 0; r < 6; ++r) {
    EXPECT_EQ(j["jacobian"][r][1], 0.0);
    EXPECT_EQ(j["jacobian"][r][2], 0.0);
  }
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(j["jacobian"][3][0].get<double>(), -s, 1e-12);
  EXPECT_NEAR(j["jacobian"][4][0].get<double>(), c, 1e-12);
  // Finite differences of the position through the CLI itself.
  const Output o2 = RunCli("model kin " + path.string() + " --link cam --q 0.400001,0.1,2.0");
  const json j2 = json::parse(o2.out);
  for (int k = 0; k < 3; ++k) {
    const double fd = (j2["position"][k].get<double>() - j["position"][k].get<double>()) / 1e-6;
    EXPECT_NEAR(fd, j["jacobian"][k][0].get<double>(), 1e-5);
  }
  // A rotation matrix, row-major.
  double det = 0;
  const auto& R = j["rotation"];
  det = R[0][0].get<double>() * (R[1][1].get<double>() * R[2][2].get<double>() - R[1][2].get<double>() * R[2][1].get<double>()) -
        R[0][1].get<double>() * (R[1][0].get<double>() * R[2][2].get<double>() - R[1][2].get<double>() * R[2][0].get<double>()) +
        R[0][2].get<double>() * (R[1][0].get<double>() * R[2][1].get<double>() - R[1][1].get<double>() * R[2][0].get<double>());
  EXPECT_NEAR(det, 1.0, 1e-12);
}

TEST(CliModelKin, WrongNumberOfValuesIsAClearError) {
  const Output o = RunCli("model kin " + WriteFile("cli_bot.urdf", kUrdf).string() + " --link cam --q 1,2");
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.err.find("expected 3 values"), std::string::npos) << o.err;
  const Output bad_link = RunCli("model kin " + WriteFile("cli_bot.urdf", kUrdf).string() + " --link nope");
  EXPECT_NE(bad_link.err.find("unknown link 'nope'"), std::string::npos) << bad_link.err;
}

TEST(CliErrors, MalformedFilesGiveOneLineErrorsNamingTheFile) {
  const auto urdf = WriteFile("cli_broken.urdf", "<robot name='x'>\n<link name='a'>\n</robot>");
  Output o = RunCli("model info " + urdf.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(urdf.string() + ":"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  const auto mjcf = WriteFile("cli_broken.xml", "<mujoco><worldbody><body><geom type='nonsense'/></body></worldbody></mujoco>");
  o = RunCli("model info " + mjcf.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(mjcf.string()), std::string::npos) << o.err;
  o = RunCli("model info /nonexistent/robot.urdf");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("cannot open"), std::string::npos) << o.err;
  const auto world = WriteFile("cli_broken_world.xml", "<mujoco>\n<worldbody>\n<body name='x'>\n</worldbody></mujoco>");
  o = RunCli("run reach-demo --out /tmp/marionette_cli_out --world " + world.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(world.string()), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  o = RunCli("run no-such-mission --out /tmp/x");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("reach-demo"), std::string::npos) << o.err;
}

TEST(CliHelp, EverySubcommandHasHelp) {
  for (const char* command : {"", "model", "missions", "run", "sweep", "bench", "view"}) {
    const Output o = RunCli(std::string(command) + " --help");
    EXPECT_EQ(o.status, 0) << command;
    EXPECT_NE(o.out.find("usage"), std::string::npos) << command;
  }
  EXPECT_NE(RunCli("missions").out.find("reach-demo"), std::string::npos);
  // Missions' own options are listed in run's help.
  EXPECT_NE(RunCli("run --help").out.find("vtr-three-buttons: --no-vtr"), std::string::npos);
}

TEST(CliStudy, ScoresAnswersIntoJsonAndASpiderPlotAndRefusesABadRow) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "marionette_cli_study";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string csv = "participant,condition,instrument,item,value\n";
  const char* dims[] = {"mental", "physical", "temporal", "performance", "effort", "frustration"};
  for (const char* p : {"p1", "p2"})
    for (const char* c : {"A", "B", "C"}) {
      for (int d = 0; d < 6; ++d) csv += std::string(p) + "," + c + ",tlx," + dims[d] + "," + std::to_string(10 * d + (c[0] - 'A')) + "\n";
      for (int i = 1; i <= 10; ++i) csv += std::string(p) + "," + c + ",sus," + std::to_string(i) + "," + (i % 2 ? "4" : "2") + "\n";
    }
  for (int q = 1; q <= 12; ++q) csv += "p1,A-B,pair," + std::to_string(q) + ",-2\np2,B-C,pair," + std::to_string(q) + ",1\n";
  WriteFile(dir / "answers.csv", csv);
  const Output o = RunCli("study score --answers " + (dir / "answers.csv").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(o.status, 0) << o.err;
  std::ifstream in(dir / "out" / "scores.json");
  const json s = json::parse(in);
  EXPECT_DOUBLE_EQ(s["conditions"]["B"]["tlx"]["mean"].get<double>(), 26.0);  // raw: (0+10+...+50)/6 + 1
  EXPECT_DOUBLE_EQ(s["conditions"]["A"]["sus"]["mean"].get<double>(), 75.0);
  EXPECT_DOUBLE_EQ(s["conditions"]["A"]["sus"]["std"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s["conditions"]["A"]["pair_score"]["1"].get<double>(), 1.0);  // p1 gives A 2, over 2 participants
  // Negative question: p1's A-B -2 gives B 2, p2's B-C +1 gives B 1.
  EXPECT_DOUBLE_EQ(s["conditions"]["B"]["pair_score"]["2"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(s["conditions"]["C"]["pair_score"]["1"].get<double>(), 0.5);
  EXPECT_TRUE(std::filesystem::file_size(dir / "out" / "pair_scores.png") > 1000);
  WriteFile(dir / "bad.csv", "participant,condition,instrument,item,value\np1,A,sus,3,9\n");
  const Output bad = RunCli("study score --answers " + (dir / "bad.csv").string() + " --out " + (dir / "out2").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.csv:2: value 9: expected a SUS answer 1..5"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

TEST(CliRun, AMassOutsideTheRangeIsOneLineAndExitOne) {
  const Output o = RunCli("run mass-estimation --out /tmp/marionette_cli_out --mass 7");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("--mass 7: expected a number in [0.5, 4] (kg)"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
}

TEST(CliRun, AMissionsOwnOptionIsRefusedByOtherMissions) {
  const Output o = RunCli("run tpo-teaching --out /tmp/marionette_cli_out --no-vtr");
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find("--no-vtr is not an option of tpo-teaching (it is for: vtr-three-buttons)"), std::string::npos)
      << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
}

TEST(CliBenchDynamics, TimesOursAndKdlOnTheSameChainsWithTheSameNumbers) {
  const Output o = RunCli("bench dynamics");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_EQ(j["chains"].size(), 2u);
  for (const json& chain : j["chains"]) {
    EXPECT_EQ(chain["num_q"], 8) << chain["tip"];
    for (const char* what : {"rnea", "crba", "gravity", "coriolis"}) {
      EXPECT_GT(chain[what]["ours"]["median_us"].get<double>(), 0.0) << what;
      if (j.contains("min_speedup_vs_kdl")) {
        EXPECT_GT(chain[what]["speedup_vs_kdl"].get<double>(), 0.0) << what;
      }
    }
    if (chain.contains("max_abs_difference_vs_kdl")) {
      EXPECT_LT(chain["max_abs_difference_vs_kdl"]["rnea"].get<double>(), 1e-9);
      EXPECT_LT(chain["max_abs_difference_vs_kdl"]["crba"].get<double>(), 1e-9);
    }
  }
  EXPECT_EQ(j["whole_robot"]["num_q"], 21);
  EXPECT_GT(j["whole_robot"]["rnea"]["ours"]["median_us"].get<double>(), 0.0);
  // A URDF whose joint moves no mass cannot carry dynamics: one line naming the joint and link.
  const auto urdf = WriteFile("cli_massless.urdf",
                              "<robot name='r'><link name='base'/><link name='arm'/>"
                              "<joint name='j' type='continuous'><parent link='base'/><child link='arm'/></joint></robot>");
  const Output bad = RunCli("bench dynamics --urdf " + urdf.string() + " --base base --tips arm");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("joint 'j'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("link 'arm'"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

// bench plan: the contract's keys, every reachable goal solved with paths that stay free, every
// unreachable goal refused without a motion, both configurations on the same goals, a bad
// planner name refused in one line.
TEST(CliBench, PlanSolvesReachableGoalsAndRefusesTheRest) {
  const Output o = RunCli("bench plan --goals 8 --unreachable 4 --seed 5");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["goals"], 8);
  for (const char* config : {"project", "baseline"}) {
    EXPECT_DOUBLE_EQ(j[config]["success_rate"].get<double>(), 1.0) << config << " " << j[config]["failures"];
    EXPECT_EQ(j[config]["paths_in_collision"], 0) << config;
    EXPECT_GT(j[config]["median_ms"].get<double>(), 0.0) << config;
    EXPECT_GE(j[config]["p95_ms"].get<double>(), j[config]["median_ms"].get<double>()) << config;
  }
  EXPECT_TRUE(j["check_agreement"].get<bool>());
  EXPECT_GT(j["baseline_over_project_median"].get<double>(), 0.0);
  EXPECT_EQ(j["unreachable"]["refused"], 4);
  EXPECT_EQ(j["unreachable"]["motions"], 0);
  EXPECT_GT(j["scene"]["octomap_cells_plain"].get<int>(), j["scene"]["octomap_cells_for_collision"].get<int>());
  const Output bad = RunCli("bench plan --goals 2 --planner RRTFast");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("planner 'RRTFast'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("RRTConnect"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

TEST(CliModelInfo, ReadsOurMjcfRobot) {
  const Output o = RunCli(std::string("model info ") + MARIONETTE_TEST_DATA_DIR + "/worlds/centauro_empty.xml");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["root"], "world");
  EXPECT_EQ(j["joints"][0]["name"], "base_x");
  EXPECT_EQ(j["num_q"], 21);
}


TEST(CliLaser, DatasetThenDetectSkipsBadImagesWithAMessage) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_cli_laser";
  std::filesystem::remove_all(dir);
  const Output made = RunCli("laser dataset --out " + dir.string() + " --count 4 --seed 2 --width 320 --height 180");
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_EQ(json::parse(made.out)["images"], 4);
  const auto images = dir / "images";
  std::ofstream(images / "broken.png") << "not an image";
  const auto out = dir / "detections.json";
  const Output d = RunCli("laser detect --images " + images.string() + " --out " + out.string() + " --detector hsv");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NE(d.err.find("broken.png"), std::string::npos) << d.err;
  std::ifstream in(out);
  const json j = json::parse(in);
  ASSERT_EQ(j.size(), 4u);
  for (const auto& e : j) {
    EXPECT_TRUE(e["detected"].is_boolean());
    EXPECT_TRUE(e["u"].is_number());
    EXPECT_GE(e["confidence"].get<double>(), 0.0);
    EXPECT_LE(e["confidence"].get<double>(), 1.0);
  }
  // The network detector on the same directory plus an image too small to look at: skipped
  // with a message naming it, the others detected.
  RgbImage tiny;
  tiny.width = tiny.height = 4;
  tiny.rgb.assign(4 * 4 * 3, 200);
  WriteRgbImage(images / "tiny.png", tiny);
  const Output nn = RunCli("laser detect --images " + images.string() + " --out " + out.string() + " --detector nn");
  ASSERT_EQ(nn.status, 0) << nn.err;
  EXPECT_NE(nn.err.find("tiny.png"), std::string::npos) << nn.err;
  EXPECT_NE(nn.err.find("broken.png"), std::string::npos) << nn.err;
  EXPECT_EQ(json::parse(std::ifstream(out)).size(), 4u);
  // --threshold decides "detected" in place of the weights' own (0: every image); out of
  // [0, 1] it is an error naming the option.
  for (const double t : {0.0, 1.0}) {
    const Output at = RunCli("laser detect --images " + images.string() + " --out " + out.string() + " --threshold " + std::to_string(t));
    ASSERT_EQ(at.status, 0) << at.err;
    for (const auto& e : json::parse(std::ifstream(out))) EXPECT_EQ(e["detected"].get<bool>(), e["confidence"].get<double>() >= t) << e;
  }
  const Output wrong = RunCli("laser detect --images " + images.string() + " --out " + out.string() + " --threshold 1.5");
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.err.find("--threshold 1.5"), std::string::npos) << wrong.err;
  std::filesystem::remove(images / "tiny.png");
  // Evaluation: an image whose size is not the labelled one is skipped and listed.
  const std::string second = json::parse(std::ifstream(dir / "annotations.json"))["images"][1]["file_name"];
  WriteRgbImage(dir / second, tiny);
  const Output eval = RunCli("laser eval --dataset " + dir.string() + " --detector hsv");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const json e = json::parse(eval.out);
  EXPECT_TRUE(e["detectors"].contains("hsv"));
  EXPECT_EQ(e["images"], 3);
  ASSERT_EQ(e["skipped"].size(), 1u);
  EXPECT_NE(e["skipped"][0]["reason"].get<std::string>().find("annotations.json says 320x180"), std::string::npos) << e;
  EXPECT_NE(eval.err.find(std::filesystem::path(second).filename().string()), std::string::npos) << eval.err;
  // An empty directory and an unknown detector are errors naming what is wrong.
  const auto empty = dir / "empty";
  std::filesystem::create_directories(empty);
  const Output none = RunCli("laser detect --images " + empty.string() + " --out " + out.string());
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.err.find("no .png or .jpg"), std::string::npos) << none.err;
  const Output bad = RunCli("laser detect --images " + images.string() + " --out " + out.string() + " --detector yolo");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--detector yolo"), std::string::npos) << bad.err;
  // --objects: a directory of pictures without transparency is an error naming it; the pictures
  // skipped are named (the dataset's own images are opaque).
  const Output opaque = RunCli("laser dataset --out " + (dir / "with_objects").string() + " --count 2 --width 320 --height 180 --objects " +
                               images.string());
  EXPECT_EQ(opaque.status, 1);
  EXPECT_NE(opaque.err.find("--objects " + images.string()), std::string::npos) << opaque.err;
  EXPECT_NE(opaque.err.find("no alpha channel"), std::string::npos) << opaque.err;
  const Output glare = RunCli("laser dataset --out " + (dir / "glare").string() + " --count 2 --spot-brightness 500");
  EXPECT_EQ(glare.status, 1);
  EXPECT_NE(glare.err.find("spot brightness must be in [0.1, 100]"), std::string::npos) << glare.err;
}

TEST(CliLaser, CalibrateStoresTheThresholdItChoseWithTheWeights) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_cli_calibrate";
  std::filesystem::remove_all(dir);
  const Output made = RunCli("laser dataset --out " + dir.string() + " --count 16 --seed 5 --width 320 --height 180");
  ASSERT_EQ(made.status, 0) << made.err;
  const auto weights = dir / "calibrated.pt";
  const Output cal = RunCli("laser calibrate --dataset " + dir.string() + " --false-positives 0 --out " + weights.string());
  ASSERT_EQ(cal.status, 0) << cal.err;
  const json j = json::parse(cal.out);
  const json& chosen = j["chosen"];
  EXPECT_EQ(chosen["images_with_spot"].get<int>() + chosen["images_without_spot"].get<int>(), 16);
  const double threshold = chosen["threshold"];
  EXPECT_GE(threshold, 0.5);
  EXPECT_LE(threshold, 0.999);
  // A zero budget: no spot-free image reaches the threshold (unless even the ceiling is reached).
  if (threshold < 0.999) {
    EXPECT_EQ(chosen["false_positive_rate"].get<double>(), 0.0) << j;
  }
  EXPECT_EQ(j["per_dataset"].size(), 1u);
  EXPECT_EQ(j["operating_points"].size(), 10u);
  // The written weights detect with that threshold by default, and find what the stored ones find.
  const Output eval = RunCli("laser eval --dataset " + dir.string() + " --detector nn --weights " + weights.string());
  ASSERT_EQ(eval.status, 0) << eval.err;
  EXPECT_NEAR(json::parse(eval.out)["detectors"]["nn"]["threshold"].get<double>(), threshold, 1e-9);
  const Output same = RunCli("laser calibrate --dataset " + dir.string() + " --weights " + weights.string());
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_NEAR(json::parse(same.out)["stored"]["threshold"].get<double>(), threshold, 1e-9);
  EXPECT_EQ(json::parse(same.out)["stored"]["recall"], chosen["recall"]);
  // Bad input: a budget outside [0, 1), a directory without labels, no --dataset.
  const Output budget = RunCli("laser calibrate --dataset " + dir.string() + " --false-positives 1.5");
  EXPECT_EQ(budget.status, 1);
  EXPECT_NE(budget.err.find("--false-positives 1.5"), std::string::npos) << budget.err;
  const Output unlabelled = RunCli("laser calibrate --dataset " + (dir / "images").string());
  EXPECT_EQ(unlabelled.status, 1);
  EXPECT_NE(unlabelled.err.find("annotations.json"), std::string::npos) << unlabelled.err;
  const Output missing = RunCli("laser calibrate");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("--dataset"), std::string::npos) << missing.err;
  std::filesystem::remove_all(dir);
}

}  // namespace

// `marionette sweep`: one table row per seed, the summary's success rate, failures kept with the
// check that failed (or the run's error), successes' folders removed.
TEST(CliSweep, TableSummaryAndKeptFailures) {
  const auto out = std::filesystem::temp_directory_path() / "marionette_cli_sweep";
  std::filesystem::remove_all(out);
  Output o = RunCli("sweep reach-demo --seeds 1-2,5 --jobs 2 --out " + out.string());
  ASSERT_EQ(o.status, 0) << o.err;
  json s = json::parse(o.out);
  EXPECT_EQ(s["runs"], 3);
  EXPECT_EQ(s["success_rate"], 1.0);
  EXPECT_TRUE(s["failed_seeds"].empty());
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0);
  EXPECT_EQ(json::parse(std::ifstream(out / "summary.json")), s);
  std::ifstream table(out / "sweep.csv");
  std::string header, line;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("seed,success,failed_checks,exit_code,sim_time_s,wall_time_s,max_joint_velocity_ratio", 0), 0u);
  std::vector<std::string> rows;
  while (std::getline(table, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].rfind("1,true,,0,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[2].rfind("5,true,,0,", 0), 0u) << rows[2];
  EXPECT_FALSE(std::filesystem::exists(out / "seed-1"));

  // A recorded operator who does nothing: the runs end, fail their task checks, and are kept.
  const auto idle = WriteFile("cli_sweep_idle.csv", "t,source,x,y,z,qx,qy,qz,qw,event\n0.0,left,0,0,0,0,0,0,1,\n0.5,left,0,0,0,0,0,0,1,\n");
  std::filesystem::remove_all(out);
  o = RunCli("sweep tpo-arms-workspace --seeds 3 --out " + out.string() + " -- --operator " + idle.string());
  EXPECT_EQ(o.status, 3) << o.err;
  s = json::parse(o.out);
  EXPECT_EQ(s["success_rate"], 0.0);
  EXPECT_EQ(s["failed_seeds"], json({3}));
  const json failed = s["failures"][0]["failed_checks"];
  EXPECT_NE(std::find(failed.begin(), failed.end(), "every_target_reached"), failed.end()) << failed;
  EXPECT_TRUE(std::filesystem::exists(out / "seed-3" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "seed-3" / "run.log"));
  const json run = json::parse(std::ifstream(out / "seed-3" / "summary.json"));
  EXPECT_FALSE(run["success"].get<bool>());
  EXPECT_EQ(run["failed_checks"], failed);

  // A run that cannot start its mission: no summary, its error line kept.
  const auto world = WriteFile("cli_sweep_broken_world.xml", "<mujoco><worldbody><body name='x'></worldbody></mujoco>");
  o = RunCli("sweep reach-demo --seeds 4 --out " + out.string() + " -- --world " + world.string());
  EXPECT_EQ(o.status, 3) << o.err;
  s = json::parse(o.out);
  EXPECT_EQ(s["failures"][0]["failed_checks"], json({"no_summary"}));
  EXPECT_NE(s["failures"][0]["error"].get<std::string>().find(world.string()), std::string::npos) << s.dump();
}

TEST(CliSweep, BadArgumentsAreOneLineErrors) {
  for (const char* args : {"sweep reach-demo --seeds 5-3 --out /tmp/marionette_cli_sweep_bad",
                           "sweep reach-demo --seeds 1-x --out /tmp/marionette_cli_sweep_bad",
                           "sweep reach-demo --seeds 1-2 --jobs 0 --out /tmp/marionette_cli_sweep_bad",
                           "sweep reach-demo --seeds 1-2", "sweep nope --seeds 1 --out /tmp/marionette_cli_sweep_bad",
                           "sweep reach-demo --seeds 1 --out /tmp/marionette_cli_sweep_bad -- --seed 3"}) {
    const Output o = RunCli(args);
    EXPECT_EQ(o.status, 1) << args;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << args << ": " << o.err;
  }
  EXPECT_NE(RunCli("sweep reach-demo --seeds 5-3 --out /tmp/x").err.find("5-3"), std::string::npos);
}
