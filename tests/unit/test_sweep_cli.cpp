// `repose sweep` from the outside: a reduced sweep through the binary, its files, resuming without
// rerunning, a failing case, Ctrl-C, and bad input. Every case is a tiny tube (scale 0.15) stopped
// a moment after the lift starts, a test of the machinery, not of the physics.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"
#include "common/input_error.h"
#include "sweep/sweep.h"
#include "sweep/sweep_table.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

/// The reduced case settings. At scale 0.15 the 0.75 m tube is too short for the random fill of
/// 7.6 mm grains (it stalls a grain or two short), so the tube is made taller; the mass stays.
const std::vector<std::string> cReduced{"repose.scale=0.15", "repose.cylinder_height=1.0", "repose.settle_time=0.1",
                                        "simulation.duration=0.25"};

std::string ReducedSets() {
  std::string text;
  for (const std::string& setting : cReduced) text += " --set " + setting;
  return text;
}

nlohmann::json ReadJson(const fs::path& path) { return nlohmann::json::parse(ReadText(path)); }

/// Everything written to a tmpfile() so far.
std::string Drain(std::FILE* file) {
  std::rewind(file);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  std::rewind(file);
  return text;
}

}  // namespace

TEST_CASE("a reduced sweep writes its table, fit, plot and report, and a rerun runs nothing", "[host][sweep]") {
  TempDir dir("reduced");
  const fs::path out = dir.path / "out";
  const std::string command = "sweep --d 0,7.6 --seeds 1 --jobs 2" + ReducedSets() + " --out " + Quote(out);
  const Outcome first = RunRepose(command, dir.path);
  INFO("stdout: " << first.out << "\nstderr: " << first.err);
  REQUIRE(first.exitCode == repose::cExitOk);
  CHECK(first.out.find("0 cases done, 2 to run") != std::string::npos);
  CHECK(first.out.find("d = 0 mm, seed 1: alpha ") != std::string::npos);
  CHECK(first.out.find("d = 7.6 mm, seed 1: alpha ") != std::string::npos);
  CHECK(first.out.find("2 of 2 cases done") != std::string::npos);

  // table3.csv: two rows sorted by d, each matching its case's result.json.
  const std::vector<repose::Table3Row> rows = repose::ParseTable3Csv(ReadText(out / "table3.csv"), "table3.csv");
  CHECK(ReadText(out / "table3.csv").rfind(std::string(repose::cTable3Header) + "\n", 0) == 0);
  REQUIRE(rows.size() == 2);
  const char* const cases[] = {"d0_s1", "d7.6_s1"};
  for (std::size_t i = 0; i < 2; ++i) {
    INFO("case " << cases[i]);
    const nlohmann::json result = ReadJson(out / "cases" / cases[i] / "result.json");
    CHECK(result["end"] == "completed");
    CHECK(result["seed"] == 1);
    CHECK(result["threads"] == 1);
    CHECK(rows[i].repetition == 1);
    CHECK(rows[i].alphaXDeg == Approx(result["alpha_x_deg"].get<double>()).margin(5e-4));
    CHECK(rows[i].alphaZDeg == Approx(result["alpha_z_deg"].get<double>()).margin(5e-4));
    CHECK(rows[i].alphaMeanDeg == Approx(result["alpha_deg"].get<double>()).margin(5e-4));
    CHECK(rows[i].excludedGrains == result["excluded_grains"].get<std::int64_t>());
    CHECK(rows[i].wallSeconds.value_or(-1.0) == Approx(result["wall_s"].get<double>()).margin(5e-3));
    if (result["alpha_fit_deg"].is_number()) {
      CHECK(rows[i].alphaFitDeg.value_or(-1.0) == Approx(result["alpha_fit_deg"].get<double>()).margin(5e-4));
    } else {
      CHECK_FALSE(rows[i].alphaFitDeg.has_value());
    }
    CHECK(fs::exists(out / "cases" / cases[i] / "log.txt"));
  }
  CHECK(rows[0].dMm == 0.0);
  CHECK(rows[0].dOverDmax == 0.0);
  CHECK(rows[1].dMm == 7.6);
  CHECK(rows[1].dOverDmax == 1.0);
  // d = 7.6 mm is the two-sphere grain: two spheres a body.
  const nlohmann::json clumps = ReadJson(out / "cases" / "d7.6_s1" / "result.json");
  CHECK(clumps["spheres"].get<std::int64_t>() == 2 * clumps["grains"].get<std::int64_t>());

  // Two distinct x: no quadratic, and fit.json says why; the paper's refit is there.
  const nlohmann::json fit = ReadJson(out / "fit.json");
  CHECK(fit["a2"].is_null());
  CHECK(fit["r2"].is_null());
  CHECK(fit["n"] == 2);
  CHECK(fit["reason"].get<std::string>().find("3 distinct") != std::string::npos);
  CHECK(fit["paper"]["a2"].get<double>() == Approx(-12.213).margin(5e-4));

  const std::string svg = ReadText(out / "plot.svg");
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("--d 0,7.6") != std::string::npos);
  const std::string report = ReadText(out / "report.md");
  CHECK(report.find("| 0 | 0.000 | 1 |") != std::string::npos);
  CHECK(report.find("| 7.6 | 1.000 | 1 |") != std::string::npos);
  CHECK(report.find("Runs finished: 2 of 2.") != std::string::npos);

  // The same command again: every case is done, nothing runs, the files stay.
  const auto stamp = fs::last_write_time(out / "cases" / "d0_s1" / "result.json");
  const Outcome second = RunRepose(command, dir.path);
  INFO("second stdout: " << second.out);
  CHECK(second.exitCode == repose::cExitOk);
  CHECK(second.out.find("2 cases done, 0 to run") != std::string::npos);
  CHECK(second.out.find("(0 run now)") != std::string::npos);
  CHECK(fs::last_write_time(out / "cases" / "d0_s1" / "result.json") == stamp);
  CHECK(repose::ParseTable3Csv(ReadText(out / "table3.csv"), "table3.csv").size() == 2);
}

TEST_CASE("a failing case is reported, the others finish, and a resume reruns only it", "[host][sweep]") {
  TempDir dir("failing");
  // A stand-in for the repose binary that fails the d = 7.6 mm case and runs every other.
  const fs::path program = dir.path / "flaky_repose.sh";
  std::ofstream(program) << "#!/bin/sh\ncase \"$*\" in *repose.d=0.0076*) echo 'repose: run failed: injected' >&2; "
                            "exit 3;; esac\nexec "
                         << Quote(REPOSE_BINARY) << " \"$@\"\n";
  fs::permissions(program, fs::perms::owner_all);

  repose::SweepOptions options;
  options.overrides = cReduced;
  options.dMm = {0.0, 7.6};
  options.seeds = {1};
  options.jobs = 2;
  options.outDir = (dir.path / "out").string();
  options.program = program.string();
  std::FILE* progress = std::tmpfile();
  REQUIRE(progress != nullptr);
  options.progress = progress;
  CHECK(repose::RunSweep(options) == repose::cExitRunFailed);
  const std::string firstLines = Drain(progress);
  CHECK(firstLines.find("d = 7.6 mm, seed 1: FAILED (exit 3); see ") != std::string::npos);
  CHECK(firstLines.find("log.txt\n    repose: run failed: injected\n") != std::string::npos);
  CHECK(firstLines.find("d = 0 mm, seed 1: alpha ") != std::string::npos);
  CHECK(firstLines.find("1 of 2 cases done (1 run now), 1 failed") != std::string::npos);
  const fs::path out = dir.path / "out";
  CHECK(ReadText(out / "cases" / "d7.6_s1" / "log.txt").find("injected") != std::string::npos);
  const std::vector<repose::Table3Row> rows = repose::ParseTable3Csv(ReadText(out / "table3.csv"), "table3.csv");
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].dMm == 0.0);
  const std::string report = ReadText(out / "report.md");
  CHECK(report.find("d = 7.6 mm, seed 1: failed (exit 3), log ") != std::string::npos);
  CHECK(report.find("Runs finished: 1 of 2") != std::string::npos);

  // Resume: the finished case is kept as it is; the failed one runs (and fails) again.
  const auto stamp = fs::last_write_time(out / "cases" / "d0_s1" / "result.json");
  fs::remove(out / "cases" / "d7.6_s1" / "log.txt");
  CHECK(repose::RunSweep(options) == repose::cExitRunFailed);
  CHECK(Drain(progress).find("1 case done, 1 to run") != std::string::npos);
  std::fclose(progress);
  options.progress = stdout;
  CHECK(fs::last_write_time(out / "cases" / "d0_s1" / "result.json") == stamp);
  CHECK(fs::exists(out / "cases" / "d7.6_s1" / "log.txt"));

  // Other settings in the same directory: refused, since the table would mix two scenes.
  options.overrides.push_back("repose.lift_speed=0.2");
  CHECK_THROWS_WITH(repose::RunSweep(options), Catch::Contains("holds a completed run of another scene"));
}

TEST_CASE("Ctrl-C stops a sweep: the cases are told, the files written, exit 130", "[host][sweep]") {
  TempDir dir("interrupt");
  const fs::path out = dir.path / "out";
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // Its lines go to a file, not into the test's output. A case far too long to finish: 100 s.
    const int log = open((dir.path / "sweep.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) dup2(log, 1);
    execl(REPOSE_BINARY, REPOSE_BINARY, "sweep", "--d", "0", "--seeds", "1", "--jobs", "1", "--set",
          "repose.scale=0.15", "--set", "repose.settle_time=0.1", "--set", "simulation.duration=100", "--set",
          "output.trace_interval=10", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(repose::cExitNotStarted);
  }
  // The case is stepping once its trace has the t = 0 rows. The SIGINT goes to the sweep alone
  // (the case runs in its own process group), so the case hears of it only if the sweep forwards it.
  const fs::path caseDir = out / "cases" / "d0_s1";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(caseDir / "trace.csv") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  pid_t reaped = 0;
  while ((reaped = waitpid(child, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (reaped == 0) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL("the sweep did not stop within 30 s of Ctrl-C");
  }
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == repose::cExitInterrupted);
  const nlohmann::json result = ReadJson(caseDir / "result.json");
  CHECK(result["interrupted"] == true);
  CHECK(result["end"] == "interrupted");
  CHECK(repose::ParseTable3Csv(ReadText(out / "table3.csv"), "table3.csv").empty());
  CHECK(ReadText(out / "report.md").find("Runs finished: 0 of 1") != std::string::npos);
  const std::string lines = ReadText(dir.path / "sweep.txt");
  CHECK(lines.find("d = 0 mm, seed 1: stopped (exit 130)") != std::string::npos);
  CHECK(lines.find("rerun the same command to continue") != std::string::npos);
}

TEST_CASE("bad sweep input exits 2 with one line, before any case runs", "[host][sweep]") {
  TempDir dir("bad");
  const std::string out = " --out " + Quote(dir.path / "out");
  const Outcome d = RunRepose("sweep --set repose.d=0.001" + out, dir.path);
  CHECK(d.exitCode == repose::cExitBadInput);
  CHECK(LineCount(d.err) == 1);
  CHECK(d.err.find("use --d") != std::string::npos);
  const Outcome seed = RunRepose("sweep --set simulation.seed=4" + out, dir.path);
  CHECK(seed.exitCode == repose::cExitBadInput);
  CHECK(seed.err.find("use --seeds") != std::string::npos);
  const Outcome list = RunRepose("sweep --d 1,x" + out, dir.path);
  CHECK(list.exitCode == repose::cExitBadInput);
  CHECK(list.err.find("--d: not a number of mm") != std::string::npos);
  const Outcome tooLong = RunRepose("sweep --d 9" + out, dir.path);  // d_max is 7.6 mm
  CHECK(tooLong.exitCode == repose::cExitBadInput);
  CHECK(LineCount(tooLong.err) == 1);
  CHECK(tooLong.err.find("repose.d: must be in [0, 2 x sphere_radius]") != std::string::npos);
  const Outcome jobs = RunRepose("sweep --jobs 0" + out, dir.path);
  CHECK(jobs.exitCode == repose::cExitBadInput);
  CHECK(jobs.err.find("--jobs") != std::string::npos);
  const Outcome key = RunRepose("sweep --set repose.scal=0.2" + out, dir.path);
  CHECK(key.exitCode == repose::cExitBadInput);
  CHECK(key.err.find("repose.scal") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path / "out"));  // nothing was started

  const Outcome help = RunRepose("sweep --help", dir.path);
  CHECK(help.exitCode == repose::cExitOk);
  CHECK(help.out.find("MILLIMETRES") != std::string::npos);
}
