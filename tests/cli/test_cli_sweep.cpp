// `quell sweep` end to end (docs/sweep.md): the bad inputs of issue 21 (one line, exit 2, the
// store untouched), the exports of every way of running byte-identical (1 thread, 2 threads, 2
// shards merged; under MPI in test_cli_sweep_mpi.cpp), and a sweep killed by SIGINT or SIGKILL
// in its middle continued with --resume to the same export as an uninterrupted run. Oracle: the
// uninterrupted single-thread export, and the store's content before and after a refusal.
#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <thread>

#include "csv_rows.hpp"
#include "sweep_fixture.hpp"

extern char** environ;

namespace quell {
namespace {

// The longest a sweep of the test may take to show its first finished point.
constexpr auto kFirstPointTimeout = std::chrono::seconds(120);

class CliSweepTest : public CliSweepFixture {
 protected:
  static constexpr const char* kGrid = "--over model.zeta=0.01:0.01:0.04 --over controller.r=1,10";

  // `quell sweep small.yaml GRID ARGS` then its export as CSV text ("" when a step failed).
  std::string sweep_export(const std::string& args, const std::string& store) {
    const CliResult run = quell("sweep small.yaml " + std::string(kGrid) + " " + args);
    EXPECT_EQ(run.status, 0) << run.err;
    const CliResult exported = quell("sweep export " + store + " --csv " + store + ".csv");
    EXPECT_EQ(exported.status, 0) << exported.err;
    return file_bytes(dir_ / (store + ".csv"));
  }

  // Starts `quell ARGS` (stderr to sweep.err) and returns its process id once the sweep has
  // stored its first point (the progress line "sweep: 1/").
  pid_t start_until_first_point(const std::vector<std::string>& args) const {
    std::vector<std::string> command{QUELL_EXE};
    command.insert(command.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : command) argv.push_back(a.data());
    argv.push_back(nullptr);
    const fs::path err = dir_ / "sweep.err";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    // SIGINT's default action, whatever the test runner's (an ignored one would be inherited)
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    posix_spawn_file_actions_addchdir_np(&actions, dir_.c_str());
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, QUELL_EXE, &actions, &attributes, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    const auto deadline = std::chrono::steady_clock::now() + kFirstPointTimeout;
    while (file_bytes(err).find("sweep: 1/") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return pid;
  }

  // A sweep stopped by `signal` after its first point, then resumed: its export.
  std::string interrupted_then_resumed(int signal) {
    const std::string grid_points = "model.zeta=0.005:0.0005:0.03";
    const pid_t pid = start_until_first_point(
        {"sweep", "small.yaml", "--over", grid_points, "-o", "cut.db", "--threads", "2"});
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal)
        << file_bytes(dir_ / "sweep.err");
    const CliResult resumed =
        quell("sweep small.yaml --over " + grid_points + " -o cut.db --resume --threads 2");
    EXPECT_EQ(resumed.status, 0) << resumed.err;
    // the resumed run had fewer than all 51 points left: the killed one's are kept
    EXPECT_EQ(resumed.err.find("sweep: 51 points of 51"), std::string::npos) << resumed.err;
    EXPECT_EQ(quell("sweep export cut.db --csv cut.csv").status, 0);
    EXPECT_EQ(quell("sweep small.yaml --over " + grid_points + " -o whole.db --threads 2").status,
              0);
    EXPECT_EQ(quell("sweep export whole.db --csv whole.csv").status, 0);
    EXPECT_EQ(file_bytes(dir_ / "cut.csv"), file_bytes(dir_ / "whole.csv"));
    return file_bytes(dir_ / "cut.csv");
  }

  // One line on stderr, "quell: error: " + `message`, exit 2.
  void expect_refused(const std::string& args, const std::string& message) {
    const CliResult run = quell(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_EQ(run.err, "quell: error: " + message + "\n") << args;
  }
};

TEST_F(CliSweepTest, EveryWayOfRunningExportsTheSameBytes) {
  const std::string serial = sweep_export("-o one.db --threads 1", "one.db");
  EXPECT_EQ(std::count(serial.begin(), serial.end(), '\n'), 9);  // header + 4 × 2 points
  EXPECT_EQ(serial.rfind("model.zeta,controller.r,modes,", 0), 0u);
  EXPECT_EQ(sweep_export("-o two.db --threads 2", "two.db"), serial);
  for (const char* shard : {"0/2", "1/2"}) {
    const CliResult part = quell("sweep small.yaml " + std::string(kGrid) + " --shard " + shard +
                                 " -o part" + std::string(1, shard[0]) + ".db");
    EXPECT_EQ(part.status, 0) << part.err;
  }
  const CliResult merged = quell("sweep merge merged.db part0.db part1.db --json");
  EXPECT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(merged.out, "{\"merged\":8,\"missing\":[],\"points\":8,\"store\":\"merged.db\"}\n");
  EXPECT_EQ(quell("sweep export merged.db --csv merged.csv").status, 0);
  EXPECT_EQ(file_bytes(dir_ / "merged.csv"), serial);
}

// --samples N --seed S: the same seed gives the same points (on 1 and 2 threads), another seed
// others, each inside its range; a store of seed 7 is not resumed with seed 8.
TEST_F(CliSweepTest, MonteCarloPointsAreSeeded) {
  const std::string draw = "sweep small.yaml --over model.zeta=0.01:0.01:0.05 --samples 3 ";
  ASSERT_EQ(quell(draw + "--seed 7 -o a.db --threads 1").status, 0);
  ASSERT_EQ(quell(draw + "--seed 7 -o b.db --threads 2").status, 0);
  ASSERT_EQ(quell(draw + "--seed 8 -o c.db").status, 0);
  for (const char* store : {"a", "b", "c"})
    ASSERT_EQ(quell(std::string("sweep export ") + store + ".db --csv " + store + ".csv").status,
              0);
  const std::string a = file_bytes(dir_ / "a.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 4);
  EXPECT_EQ(file_bytes(dir_ / "b.csv"), a);
  EXPECT_NE(file_bytes(dir_ / "c.csv"), a);
  std::istringstream rows(a);
  std::string row;
  std::getline(rows, row);  // the header
  while (std::getline(rows, row)) {
    const double zeta = std::stod(row.substr(0, row.find(',')));
    EXPECT_GE(zeta, 0.01);
    EXPECT_LE(zeta, 0.05);
  }
  expect_refused(draw + "--seed 8 -o a.db --resume",
                 "a.db: a store of another grid (monte carlo 3 points, seed 7: "
                 "model.zeta=0.01:0.01:0.05; this sweep's is monte carlo 3 points, seed 8: "
                 "model.zeta=0.01:0.01:0.05): not resumed");
}

TEST_F(CliSweepTest, SummaryAsJson) {
  const CliResult run = quell("sweep small.yaml --over controller.r=1,10 -o s.db --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(run.out);
  EXPECT_EQ(summary["points"], 2);
  EXPECT_EQ(summary["run"], 2);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_EQ(summary["stored"], 2);
  // a progress line with the rate and the ETA, and the closing line
  EXPECT_NE(run.err.find("sweep: 2/2 points (0 failed), "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(" points/s, ETA 0 s\n"), std::string::npos) << run.err;
  const CliResult exported = quell("sweep export s.db --csv s.csv --json");
  EXPECT_EQ(exported.out, "{\"csv\":\"s.csv\",\"missing\":0,\"points\":2,\"rows\":2}\n");
}

// The 2L2JM (examples/two_link/structure.yaml, joint 2 the pose variable q2) as a case: its
// modal model only, 8 modes.
std::string two_link_case_text() {
  return "title: 2L2JM over poses\nmodel:\n  source: '" + kSource +
         "/examples/two_link/structure.yaml'\n  modes: 8\n  inputs: [tau=joint1:rz]\n  "
         "outputs: [tip:uy]\n";
}

// Oracle: `quell modal --pose q2=θ` (the structure placed at the pose by the modal command, its
// modes classified by kind) at each point of a sweep over q2, and `quell modal --poses
// q2=0:30:90deg` (the modes tracked in steps of 30°, not the sweep's 5° path from the first point)
// for the tracked columns.
TEST_F(CliSweepTest, PoseVariableGivesTheModesOfModalAtEachPose) {
  // the same modal analysis of the same structure at the same pose: the eigensolver's rounding
  constexpr double kSameModes = 1e-9;
  file("arm.yaml", two_link_case_text());
  const CliResult run = quell("sweep arm.yaml --over q2=0:30:90deg -o pose.db --threads 2");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(quell("sweep export pose.db --csv pose.csv").status, 0);
  const auto rows = csv_rows(file_bytes(dir_ / "pose.csv"));
  ASSERT_EQ(rows.size(), 4u);
  const CliResult tracked =
      quell("modal '" + kSource + "/examples/two_link/structure.yaml' --modes 8 --json --poses " +
            "q2=0:30:90deg");
  ASSERT_EQ(tracked.status, 0) << tracked.err;
  const nlohmann::json poses = nlohmann::json::parse(tracked.out)["poses"];
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double degrees = 30.0 * double(k);
    EXPECT_NEAR(std::stod(rows[k].at("q2")), degrees * std::numbers::pi / 180.0, 1e-15);
    const CliResult modal =
        quell("modal '" + kSource + "/examples/two_link/structure.yaml' --modes 8 --json --pose " +
              fmt::format("q2={}deg", degrees));
    ASSERT_EQ(modal.status, 0) << modal.err;
    const nlohmann::json f = nlohmann::json::parse(modal.out)["frequencies_hz"];
    ASSERT_EQ(f.size(), 8u);
    for (std::size_t j = 0; j < f.size(); ++j) {
      const std::string column = fmt::format("[{}]", j + 1);
      const double expected = f[j].get<double>();
      EXPECT_NEAR(std::stod(rows[k].at("frequencies_hz" + column)), expected,
                  kSameModes * std::max(1.0, expected))
          << degrees << " deg, mode " << j + 1;
      const double followed = poses[k]["frequencies_hz"][j].get<double>();
      EXPECT_NEAR(std::stod(rows[k].at("tracked_frequencies_hz" + column)), followed,
                  kSameModes * std::max(1.0, followed))
          << degrees << " deg, tracked mode " << j + 1;
      EXPECT_EQ(std::stoi(rows[k].at("tracked_order" + column)), poses[k]["order"][j].get<int>())
          << degrees << " deg, tracked mode " << j + 1;
      EXPECT_GE(std::stod(rows[k].at("tracked_mac" + column)), 0.5);
      // the tracked mode's kind is that of its mode at the pose as `quell modal` classifies it
      const int at = std::stoi(rows[k].at("tracked_order" + column)) - 1;
      EXPECT_EQ(rows[k].at("tracked_kinds" + column),
                nlohmann::json::parse(modal.out)["modes"][std::size_t(at)]["kind"])
          << degrees << " deg, tracked mode " << j + 1;
    }
  }
}

TEST_F(CliSweepTest, APoseVariableTheCaseDoesNotHaveIsOneLineAndExit2) {
  file("arm.yaml", two_link_case_text());
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"sweep arm.yaml --over q3=0,1 -o x.db", "--over q3: pose: "},
           {"sweep arm.yaml --over q2=0:90:270deg -o x.db", "--over q2: pose: q2 = 270 deg"},
           {"sweep small.yaml --over q2=0,1 -o x.db",
            "--over q2: small.yaml's model is " +
                testing::example("cantilever/cantilever_modes.csv").string() +
                ", not a structure"}}) {
    const CliResult refused = quell(args);
    EXPECT_EQ(refused.status, 2) << args;
    EXPECT_EQ(refused.err.rfind("quell: error: " + message, 0), 0u) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.db"));
}

// `quell schedule` (docs/schedule.md) on the 2L2JM over q2: the designs at 0, 30, 60, 90° and
// the frozen loops between them with the plant of the design's 6 modes built as `quell ss` builds
// it (ascending modes, not the aligned basis). Oracles: the grid in radians, the count
// of loops (4 grid poses + 3 intervals × 5), the worst loop the largest of the loops' margins.
TEST_F(CliSweepTest, ScheduleOverAPoseIsStableBetweenItsDesigns) {
  const std::string arm = "schedule '" + kSource +
                          "/examples/two_link/structure.yaml' --inputs tau1=joint1:rz "
                          "'tau2=torque(link2@0:rz,joint2:rz)' --outputs tip:uy joint1:rz "
                          "link2@0:rz --zeta 0.005 --modes 6 --q-output 1e4 --rn 1e-6 "
                          "--between 5";
  const CliResult run = quell(arm + " --poses q2=0:30:90deg --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  ASSERT_EQ(result["grid"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(result["grid"][k].get<double>(), double(k) * std::numbers::pi / 6, 1e-12);
  EXPECT_EQ(result["controller_states"], 12);
  ASSERT_EQ(result["loops"].size(), 19u);
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& loop : result["loops"]) {
    EXPECT_TRUE(loop["stable"].get<bool>()) << loop.dump();
    worst = std::max(worst, loop["worst_pole_margin"].get<double>());
  }
  EXPECT_TRUE(result["stable"].get<bool>());
  EXPECT_EQ(result["worst"]["worst_pole_margin"].get<double>(), worst);
  for (const std::string bad : {" --poses q3=0:30:90deg",
                                " --poses q2=0:30:90deg --move-time 1 "
                                "--road-class Z"}) {
    const CliResult refused = quell(arm + bad);
    EXPECT_EQ(refused.status, 2) << bad;
    EXPECT_EQ(refused.err.rfind("quell: error: ", 0), 0u) << refused.err;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
  }
}

// The arm moving across the grid, q2 from 0 to 90° in 1.5 s, under ISO 8608 class C terrain at
// 10 m/s at its base (the pin's uy): the scheduled controller against the design at 0°. Oracle:
// the run of simulate_moving_loop (tests/schedule) through the command, its records' shapes, and
// the measured ordering (seeded): tip RMS 12.6 mm against 15.9 mm, peak torques 3.4 / 1.7 N·m
// against 25 / 11 N·m; and the designs at every pose of the frozen check (3° apart).
TEST_F(CliSweepTest, ScheduleRunsTheMovingArmOverTerrain) {
  const CliResult run = quell("schedule '" + kSource +
                              "/examples/two_link/structure.yaml' --inputs tau1=joint1:rz "
                              "'tau2=torque(link2@0:rz,joint2:rz)' --outputs tip:uy joint1:rz "
                              "link2@0:rz --zeta 0.005 --modes 6 --q-output 1e4 --rn 1e-6 "
                              "--poses q2=0:30:90deg --move-time 1.5 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json moving = nlohmann::json::parse(run.out)["moving"];
  const nlohmann::json& scheduled = moving["scheduled"];
  const nlohmann::json& fixed = moving["fixed"];
  EXPECT_FALSE(scheduled["diverged"].get<bool>());
  ASSERT_EQ(scheduled["rms"].size(), 3u);
  ASSERT_EQ(scheduled["peak_controls"].size(), 2u);
  EXPECT_GT(scheduled["rms"][0].get<double>(), 0.0);
  EXPECT_LT(scheduled["rms"][0].get<double>(), fixed["rms"][0].get<double>());
  for (std::size_t j = 0; j < 2; ++j)
    EXPECT_LT(scheduled["peak_controls"][j].get<double>(), fixed["peak_controls"][j].get<double>());
  // the designs at every 3° of the frozen check: the 30° schedule's tip RMS within 2% of theirs
  // (measured 0.3%)
  const nlohmann::json& dense = moving["frozen_designs"];
  EXPECT_FALSE(dense["diverged"].get<bool>());
  EXPECT_NEAR(scheduled["rms"][0].get<double>() / dense["rms"][0].get<double>(), 1.0, 0.02);
}

TEST_F(CliSweepTest, BadInputIsOneLineAndExit2) {
  expect_refused("sweep small.yaml --over model.zeta=0.05:0.01:0.01 -o x.db",
                 "--over model.zeta=0.05:0.01:0.01: empty range (0.01 is below 0.05 with a step "
                 "of 0.01)");
  expect_refused("sweep small.yaml --over model.zetta=0.01,0.02 -o x.db",
                 "--over model.zetta: small.yaml has no field model.zetta (did you mean "
                 "'model.zeta'?)");
  expect_refused("sweep small.yaml --over model.source=1,2 -o x.db",
                 "--over model.source: in small.yaml this is '" +
                     testing::example("cantilever/cantilever_modes.csv").string() +
                     "', not a number");
  expect_refused("sweep small.yaml --over model.zeta=0.01,-1 -o x.db",
                 "small.yaml:4:9: model.zeta: must be >= 0, found -1");
  expect_refused("sweep small.yaml --over model.zeta=0.01 --shard 2/2 -o x.db",
                 "--shard 2/2: expected i/N with 0 <= i < N (whole numbers)");
  EXPECT_FALSE(fs::exists(dir_ / "x.db"));
}

TEST_F(CliSweepTest, ResumeRefusesAnotherSweepAndLosesNothing) {
  ASSERT_EQ(quell("sweep small.yaml --over controller.r=1,10 -o s.db").status, 0);
  const std::string before = file_bytes(dir_ / "s.db");
  expect_refused("sweep small.yaml --over controller.r=1,10 -o s.db",
                 "s.db: exists already: give --resume to continue that sweep, or another -o");
  expect_refused("sweep small.yaml --over controller.r=1,100 -o s.db --resume",
                 "s.db: a store of another grid (controller.r=1,10; this sweep's is "
                 "controller.r=1,100): not resumed");
  file("other.yaml", file_bytes(dir_ / "small.yaml") + "# another case\n");
  const CliResult other = quell("sweep other.yaml --over controller.r=1,10 -o s.db --resume");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("s.db: a store of another case (small.yaml, hash "), std::string::npos)
      << other.err;
  EXPECT_EQ(file_bytes(dir_ / "s.db"), before);
  // resuming a finished sweep runs nothing and changes nothing
  const CliResult again = quell("sweep small.yaml --over controller.r=1,10 -o s.db --resume");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("sweep: 0 points of 2 to run"), std::string::npos) << again.err;
}

TEST_F(CliSweepTest, SigintThenResumeGivesTheUninterruptedExport) {
  EXPECT_FALSE(interrupted_then_resumed(SIGINT).empty());
}

TEST_F(CliSweepTest, SigkillThenResumeGivesTheUninterruptedExport) {
  EXPECT_FALSE(interrupted_then_resumed(SIGKILL).empty());
}

// `quell sweep report` (docs/sweep.md "Report") over the 4 × 2 grid of the small case. Second
// path: the CSV export of the same store, whose column's largest value (smallest for the RMS
// reduction, computed here from rms_open and rms_closed) and its row must be the worst point
// the report names. gamma (an LQG case has none) is a warning, not a failure.
TEST_F(CliSweepTest, ReportNamesTheWorstPointOfTheExportedColumns) {
  constexpr double kLimit = 2.5;  // N·m, the effort limit of the feasibility map
  ASSERT_EQ(quell("sweep small.yaml " + std::string(kGrid) + " -o r.db").status, 0);
  ASSERT_EQ(quell("sweep export r.db --csv r.csv").status, 0);
  const CliResult report = quell(fmt::format("sweep report r.db -o rep --effort-limit {}", kLimit));
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.err.find("sweep report: warning: gamma: no point has a value (the case does "
                            "not compute it): no figure\n"),
            std::string::npos)
      << report.err;
  const nlohmann::json results = nlohmann::json::parse(file_bytes(dir_ / "rep/results.json"));
  EXPECT_EQ(results["points"], 8);
  EXPECT_EQ(results["stored"], 8);
  EXPECT_EQ(results["warnings"].size(), 1u) << results["warnings"];
  EXPECT_FALSE(fs::exists(dir_ / "rep/gamma.svg"));
  const auto rows = csv_rows(file_bytes(dir_ / "r.csv"));
  ASSERT_EQ(rows.size(), 8u);
  const auto value = [](const std::map<std::string, std::string>& row, const std::string& q) {
    if (q == "rms_reduction_db")
      return -20.0 * std::log10(std::stod(row.at("rms_open")) / std::stod(row.at("rms_closed")));
    if (q == "effort_ratio") return std::stod(row.at("peak_effort")) / kLimit;
    return std::stod(row.at(q));
  };  // larger is worse (the reduction negated)
  std::map<std::string, nlohmann::json> figures;
  for (const nlohmann::json& f : results["figures"]) figures[f["quantity"]] = f;
  for (const std::string q :
       {"rms_reduction_db", "rms_closed", "peak_effort", "effort_ratio", "worst_pole_margin"}) {
    ASSERT_TRUE(figures.contains(q)) << q;
    std::size_t worst = 0;
    for (std::size_t k = 1; k < rows.size(); ++k)
      if (value(rows[k], q) > value(rows[worst], q)) worst = k;
    const nlohmann::json& w = figures[q]["worst"];
    const double sign = q == "rms_reduction_db" ? -1.0 : 1.0;
    EXPECT_NEAR(w["value"].get<double>(), sign * value(rows[worst], q),
                1e-12 * std::abs(value(rows[worst], q)))
        << q;
    EXPECT_EQ(w["at"]["model.zeta"].get<double>(), std::stod(rows[worst].at("model.zeta"))) << q;
    EXPECT_EQ(w["at"]["controller.r"].get<double>(), std::stod(rows[worst].at("controller.r")))
        << q;
    EXPECT_EQ(w["text"].get<std::string>().rfind("worst " + q + " = ", 0), 0u) << w["text"];
    EXPECT_NE(report.err.find("sweep report: " + w["text"].get<std::string>() + "\n"),
              std::string::npos);
    EXPECT_NE(file_bytes(dir_ / "rep" / (q + ".svg")).find("</svg>"), std::string::npos) << q;
  }
  EXPECT_EQ(figures["modal_map"]["worst"], nullptr);
}

// Over three variables each heat-map cell (model.zeta, controller.r) holds the worst over the
// third (controller.qn); Monte Carlo points are drawn one dot each. Second path: the CSV export.
TEST_F(CliSweepTest, ReportCellsAreTheWorstOverTheOtherVariables) {
  ASSERT_EQ(quell("sweep small.yaml --over model.zeta=0.01,0.03 --over controller.r=1,10 --over "
                  "controller.qn=1,100 -o three.db")
                .status,
            0);
  ASSERT_EQ(quell("sweep export three.db --csv three.csv").status, 0);
  ASSERT_EQ(quell("sweep report three.db -o rep --quantity rms_closed").status, 0);
  std::map<std::pair<std::string, std::string>, double> worst;
  for (const auto& row : csv_rows(file_bytes(dir_ / "three.csv"))) {
    // qn = 100 makes some loops unstable: no disturbance run, rms_closed empty, taken as inf
    const double v = row.at("stable_on_full") == "0" ? std::numeric_limits<double>::infinity()
                                                     : std::stod(row.at("rms_closed"));
    const auto [at, fresh] = worst.try_emplace({row.at("model.zeta"), row.at("controller.r")}, v);
    if (!fresh) at->second = std::max(at->second, v);
  }
  const auto cells = csv_rows(file_bytes(dir_ / "rep/rms_closed.csv"));
  ASSERT_EQ(cells.size(), 4u);
  int blank = 0;  // an infinite worst is drawn blank (nan in the figure's data)
  for (const auto& cell : cells) {
    const double expected = worst.at({cell.at("model.zeta"), cell.at("controller.r")});
    const double drawn = std::stod(cell.at("closed-loop RMS output (tip RMS)"));
    blank += std::isinf(expected);
    if (std::isinf(expected))
      EXPECT_TRUE(std::isnan(drawn)) << cell.at("model.zeta") << ", " << cell.at("controller.r");
    else
      EXPECT_EQ(drawn, expected) << cell.at("model.zeta") << ", " << cell.at("controller.r");
  }
  EXPECT_GT(blank, 0);  // the case has unstable points at qn = 100 (stable_on_full 0)
  const nlohmann::json three = nlohmann::json::parse(file_bytes(dir_ / "rep/results.json"));
  EXPECT_EQ(three["figures"][0]["worst"]["value"], "inf");
  EXPECT_EQ(three["figures"][0]["worst"]["at"]["controller.qn"], 100.0);

  ASSERT_EQ(quell("sweep small.yaml --over model.zeta=0.01:0.01:0.05 --over controller.r=1:1:10 "
                  "--samples 5 -o mc.db")
                .status,
            0);
  ASSERT_EQ(quell("sweep export mc.db --csv mc.csv").status, 0);
  ASSERT_EQ(quell("sweep report mc.db -o mcrep --quantity rms_closed").status, 0);
  double largest = 0.0;
  for (const auto& row : csv_rows(file_bytes(dir_ / "mc.csv")))
    if (!row.at("rms_closed").empty()) largest = std::max(largest, std::stod(row.at("rms_closed")));
  const nlohmann::json results = nlohmann::json::parse(file_bytes(dir_ / "mcrep/results.json"));
  EXPECT_EQ(results["figures"][0]["worst"]["value"].get<double>(), largest);
  EXPECT_EQ(csv_rows(file_bytes(dir_ / "mcrep/rms_closed.csv")).size(), 5u);  // a dot per point
  EXPECT_NE(file_bytes(dir_ / "mcrep/rms_closed.svg").find("</svg>"), std::string::npos);
}

TEST_F(CliSweepTest, ReportOfAnUnknownQuantityIsOneLineAndExit2) {
  ASSERT_EQ(quell("sweep small.yaml --over controller.r=1,10 -o s.db").status, 0);
  expect_refused("sweep report s.db -o rep --quantity rms_closd",
                 "rms_closd: not a recorded quantity (did you mean 'rms_closed'?)");
  const CliResult missing = quell("sweep report missing.db -o rep");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err.rfind("quell: error: missing.db: ", 0), 0u) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "rep"));
}

// The modal map of a sweep over a pose variable given in degrees: its data are the tracked
// frequencies of the CSV export (second path) against q2 in degrees; the case has no controller,
// so every quantity is a warning.
TEST_F(CliSweepTest, ReportDrawsTheTrackedModesAgainstThePoseInDegrees) {
  file("arm.yaml", two_link_case_text());
  ASSERT_EQ(quell("sweep arm.yaml --over q2=0:30:90deg -o pose.db").status, 0);
  ASSERT_EQ(quell("sweep export pose.db --csv pose.csv").status, 0);
  const CliResult report = quell("sweep report pose.db -o rep --quantity modes");
  ASSERT_EQ(report.status, 0) << report.err;
  const nlohmann::json results = nlohmann::json::parse(file_bytes(dir_ / "rep/results.json"));
  EXPECT_EQ(results["variables"][0]["degrees"], true);
  ASSERT_EQ(results["figures"].size(), 2u);
  EXPECT_EQ(results["figures"][0]["worst"]["text"], "worst modes = 8 at q2 = 0°");
  EXPECT_EQ(results["figures"][1]["file"], "modal_map.svg");
  const auto rows = csv_rows(file_bytes(dir_ / "pose.csv"));
  const auto map = csv_rows(file_bytes(dir_ / "rep/modal_map.csv"));
  ASSERT_EQ(map.size(), rows.size());
  // each curve named by its kind at q2 = 0: "mode 3 (2nd vertical)", the 2nd of the first three
  // kinds there that is vertical
  std::vector<std::string> names;
  for (int m = 1; m <= 8; ++m) {
    const std::string kind = rows[0].at(fmt::format("tracked_kinds[{}]", m));
    int same = 0;
    for (int i = 1; i <= m; ++i) same += rows[0].at(fmt::format("tracked_kinds[{}]", i)) == kind;
    const char* suffix = same == 1 ? "st" : same == 2 ? "nd" : same == 3 ? "rd" : "th";
    names.push_back(fmt::format("mode {} ({}{} {})", m, same, suffix, kind));
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(std::stod(map[k].at("q2 [deg]")), 30.0 * double(k), 1e-12);
    for (int m = 1; m <= 8; ++m)
      EXPECT_EQ(std::stod(map[k].at(names[std::size_t(m - 1)])),
                std::stod(rows[k].at(fmt::format("tracked_frequencies_hz[{}]", m))))
          << k << ", mode " << m;
  }
}

// The robust margins per point (an `uncertainty:` case, examples/two_link/case_robust.yaml):
// `quell sweep` over uncertainty.samples records robstab's margin bounds and the Monte-Carlo
// stable fraction. Oracle: a second path, `quell run` of the same case (its samples: 200), whose
// results.json `robust` holds the same numbers.
TEST_F(CliSweepTest, RobustMarginsPerPointAreTheRunsOnes) {
  constexpr double kSameStudy = 1e-9;  // the same computation: rounding only
  const std::string robust_case = "'" + kSource + "/examples/two_link/case_robust.yaml'";
  const CliResult sweep =
      quell("sweep " + robust_case + " --over uncertainty.samples=20,200 -o r.db --threads 1");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  ASSERT_EQ(quell("sweep export r.db --csv r.csv").status, 0);
  const auto rows = csv_rows(file_bytes(dir_ / "r.csv"));
  ASSERT_EQ(rows.size(), 2u);
  // with the sweep's one BLAS thread per point: this design's margin moves by 6 % with the BLAS
  // summation order (a closed-loop pole 1.5e-9 from the axis: 2.985e-4 on one thread, 2.820e-4
  // on two), an ill-conditioned figure, not a difference of the two paths
  const CliResult run =
      shell_command("OPENBLAS_NUM_THREADS=1 " QUELL_EXE " run " + robust_case + " -o out");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::json robust =
      nlohmann::json::parse(file_bytes(dir_ / "out" / "results.json"))["robust"];
  ASSERT_TRUE(robust["nominal_stable"].get<bool>());
  const auto& row = rows[1];  // samples = 200, as the case
  EXPECT_EQ(row.at("error"), "");
  EXPECT_NEAR(std::stod(row.at("robust_margin_lower")), robust["lower"].get<double>(),
              kSameStudy * robust["lower"].get<double>());
  if (robust["upper"].is_null())  // no destabilizing perturbation found: +inf
    EXPECT_EQ(row.at("robust_margin_upper"), "inf");
  else
    EXPECT_NEAR(std::stod(row.at("robust_margin_upper")), robust["upper"].get<double>(),
                kSameStudy * robust["upper"].get<double>());
  EXPECT_DOUBLE_EQ(std::stod(row.at("monte_carlo_stable_fraction")),
                   robust["monte_carlo"]["stable_fraction"].get<double>());
  // the margin does not depend on the Monte-Carlo sample count
  EXPECT_EQ(rows[0].at("robust_margin_lower"), row.at("robust_margin_lower"));
}

}  // namespace
}  // namespace quell
