// Checkpoint and restart through the binary, as a user meets them: a small repose run stopped by
// SIGINT or SIGTERM (after a checkpoint at its interval) and resumed, perhaps several times and on
// another thread count, ends in the same state hash, angles and trace as the run that never
// stopped; bad checkpoints are refused with one line each.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/run_repose.h"

#include "common/exit_codes.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

/// The small rig of the calibration tests: about 1,100 steps of stepping a second on one core.
std::vector<std::string> SmallRig(bool clumps, int threads) {
  return {"--set", std::string("repose.d=") + (clumps ? "0.0038" : "0"), "--set", "repose.scale=0.25",
          "--set", "repose.cylinder_height=0.4", "--set", "repose.settle_time=0.25", "--set", "simulation.duration=1.4",
          "--set", "simulation.threads=" + std::to_string(threads), "--set", "output.trace_interval=0.1"};
}

nlohmann::json Result(const fs::path& out) { return nlohmann::json::parse(ReadText(out / "result.json")); }

/// Starts `repose <all>`, waits until `checkpoint` exists, sends `signal` and waits for the
/// program. Returns the exit code.
int StartAndStop(std::vector<std::string> all, const fs::path& checkpoint, int signal) {
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1), dup2(devnull, 2);
    std::vector<char*> argv{const_cast<char*>(REPOSE_BINARY)};
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(REPOSE_BINARY, argv.data());
    _exit(repose::cExitNotStarted);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// `repose run <args> --out out`, stopped by `signal` once it has written a checkpoint.
int RunAndStop(const std::vector<std::string>& args, const fs::path& out, int signal) {
  std::vector<std::string> all{"run"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--no-progress", "--out", out.string()});
  return StartAndStop(all, out / "checkpoint.bin", signal);
}

/// The physics of a result.json, which a resumed run must reproduce.
void CheckSamePhysics(const nlohmann::json& a, const nlohmann::json& b) {
  for (const char* key : {"state_hash", "alpha_deg", "alpha_x_deg", "alpha_z_deg", "steps", "simulated_s",
                          "kinetic_energy_j", "excluded_grains", "pile_height_m", "neighbour_rebuilds"}) {
    INFO(key);
    CHECK(a[key] == b[key]);
  }
}

}  // namespace

TEST_CASE("a run stopped by SIGINT or SIGTERM and resumed ends in the bits of the run that never stopped",
          "[host][checkpoint][rig]") {
  for (const bool clumps : {false, true}) {
    INFO("two-sphere grains " << clumps);
    TempDir dir(clumps ? "checkpoint_clumps" : "checkpoint_spheres");
    const fs::path straight = dir.path / "straight", cut = dir.path / "cut";
    std::string args;
    for (const std::string& a : SmallRig(clumps, 1)) args += " " + (a[0] == '-' ? a : "'" + a + "'");
    REQUIRE(RunRepose("run" + args + " --no-progress --out " + Quote(straight), dir.path).exitCode == repose::cExitOk);
    CHECK_FALSE(fs::exists(straight / "checkpoint.bin"));  // a finished run leaves none

    // Written on two threads with a checkpoint every 0.2 s, stopped by SIGTERM; resumed on one
    // thread and stopped again by SIGINT; resumed to the end on two.
    std::vector<std::string> first = SmallRig(clumps, 2);
    first.insert(first.end(), {"--set", "output.checkpoint_interval=0.2"});
    CHECK(RunAndStop(first, cut, SIGTERM) == repose::ExitCodeOfSignal(SIGTERM));
    const nlohmann::json stopped = Result(cut);
    CHECK(stopped["end"] == "interrupted");
    CHECK(stopped["stop_signal"] == SIGTERM);
    CHECK(stopped["checkpoints_written"].get<int>() >= 1);
    REQUIRE(fs::exists(cut / "checkpoint.bin"));

    const pid_t second = fork();
    REQUIRE(second >= 0);
    if (second == 0) {
      const int devnull = ::open("/dev/null", O_WRONLY);
      dup2(devnull, 1), dup2(devnull, 2);
      execl(REPOSE_BINARY, REPOSE_BINARY, "run", "--resume", cut.c_str(), "--set", "simulation.threads=1", "--no-progress",
            static_cast<char*>(nullptr));
      _exit(repose::cExitNotStarted);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(second, SIGINT);
    int status = 0;
    waitpid(second, &status, 0);
    // It may have finished before the SIGINT came; either way the next resume (or none) ends the run.
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    CHECK((code == repose::cExitOk || code == repose::ExitCodeOfSignal(SIGINT)));
    if (code != 0) {
      const Outcome last = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
      INFO(last.err);
      REQUIRE(last.exitCode == repose::cExitOk);
    }
    const nlohmann::json resumed = Result(cut);
    CHECK(resumed["end"] == "completed");
    CHECK(resumed["resumed_at_step"].get<long>() > 0);
    CheckSamePhysics(Result(straight), resumed);
    CHECK(ReadText(straight / "trace.csv") == ReadText(cut / "trace.csv"));
    CHECK_FALSE(fs::exists(cut / "checkpoint.bin"));
  }
}

TEST_CASE("bad checkpoints are refused with one line naming the problem", "[host][checkpoint][rig]") {
  TempDir dir("checkpoint_bad");
  const fs::path cut = dir.path / "cut";
  std::vector<std::string> args = SmallRig(false, 1);
  args.insert(args.end(), {"--set", "output.checkpoint_interval=0.05"});
  REQUIRE(RunAndStop(args, cut, SIGINT) == repose::ExitCodeOfSignal(SIGINT));
  const fs::path file = cut / "checkpoint.bin";
  const std::string good = ReadText(file);
  REQUIRE(good.size() > 1000);
  const auto refused = [&](const std::string& bytes, const std::string& why) {
    WriteText(file, bytes);
    const Outcome o = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
    INFO(o.err);
    CHECK(o.exitCode == repose::cExitBadInput);
    CHECK(LineCount(o.err) == 1);
    CHECK(o.err.find(why) != std::string::npos);
  };
  refused(good.substr(0, good.size() - 10), "truncated");
  refused(good.substr(0, 40), "truncated");
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  refused(flipped, "corrupt (the checksum does not match)");
  std::string version = good;
  version[8] = 9;  // the format version follows the 8-byte magic
  refused(version, "checkpoint format version 9; this build reads version 2");
  // Another build: the build string sits at bytes 16-111 and the checksum at 136-143 (checkpoint.cpp).
  const auto withBuild = [&](const std::string& build) {
    std::string bytes = good;
    std::string field = build;
    field.resize(96, '\0');
    bytes.replace(16, 96, field);
    bytes.replace(136, 8, std::string(8, '\0'));
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
    for (int k = 0; k < 8; ++k) bytes[136 + k] = static_cast<char>((hash >> (8 * k)) & 0xff);
    return bytes;
  };
  refused(withBuild("simd=avx2 deterministic=off fp-contract=on"), "whose bits differ from this build's");
  refused("not a checkpoint at all, but long enough to have a header of its own, so it is read as one........"
          "................................................................................................",
          "not a repose checkpoint");
  // Another deterministic build (another ISA, the same bits): taken.
  WriteText(file, withBuild("simd=scalar deterministic=on fp-contract=off"));
  const Outcome otherIsa = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
  INFO(otherIsa.err);
  CHECK(otherIsa.exitCode == repose::cExitOk);
  // Another scene: the run's scene.toml changed under its checkpoint.
  WriteText(file, good);
  const std::string scene = ReadText(cut / "scene.toml");
  std::string edited = scene;
  const std::size_t at = edited.find("settle_time = 0.25");
  REQUIRE(at != std::string::npos);
  edited.replace(at, 18, "settle_time = 0.26");
  WriteText(cut / "scene.toml", edited);
  const Outcome other = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
  CHECK(other.exitCode == repose::cExitBadInput);
  CHECK(other.err.find("a checkpoint of another scene") != std::string::npos);
  WriteText(cut / "scene.toml", scene);
  fs::remove(file);
  const Outcome none = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
  CHECK(none.exitCode == repose::cExitBadInput);
  CHECK(none.err.find("no checkpoint to resume from") != std::string::npos);
  const Outcome withScene = RunRepose("run some.toml --resume " + Quote(cut), dir.path);
  CHECK(withScene.exitCode == repose::cExitBadInput);
  CHECK(withScene.err.find("--set only simulation.threads") != std::string::npos);
}

TEST_CASE("a sweep stopped part way continues its case from the checkpoint", "[host][checkpoint][rig]") {
  TempDir dir("checkpoint_sweep");
  const fs::path out = dir.path / "out";
  const std::string rig = " --set repose.scale=0.25 --set repose.cylinder_height=0.4 --set repose.settle_time=0.25"
                          " --set simulation.duration=1.4 --set output.checkpoint_interval=0.2";
  const std::string sweep = "sweep --d 3.8 --seeds 1 --jobs 1" + rig + " --out " + Quote(out);
  const fs::path caseDir = out / "cases" / "d3.8_s1";
  // The sweep passes the signal on to its case.
  std::vector<std::string> args{"sweep", "--d", "3.8", "--seeds", "1", "--jobs", "1", "--out", out.string()};
  for (const char* set : {"repose.scale=0.25", "repose.cylinder_height=0.4", "repose.settle_time=0.25",
                          "simulation.duration=1.4", "output.checkpoint_interval=0.2"})
    args.insert(args.end(), {"--set", set});
  CHECK(StartAndStop(args, caseDir / "checkpoint.bin", SIGTERM) == repose::ExitCodeOfSignal(SIGTERM));
  REQUIRE(fs::exists(caseDir / "checkpoint.bin"));
  REQUIRE(Result(caseDir)["end"] == "interrupted");

  const Outcome again = RunRepose(sweep, dir.path);
  INFO(again.out << again.err);
  REQUIRE(again.exitCode == repose::cExitOk);
  CHECK(again.out.find("sweep: 1 case continues from its checkpoint") != std::string::npos);
  const nlohmann::json resumed = Result(caseDir);
  CHECK(resumed["resumed_at_step"].get<long>() > 0);
  // The same case run straight through.
  const Outcome straight = RunRepose("run --no-progress --set repose.d=0.0038 --set simulation.seed=1 --set simulation.threads=1" +
                                         rig + " --out " + Quote(dir.path / "straight"),
                                     dir.path);
  REQUIRE(straight.exitCode == repose::cExitOk);
  CheckSamePhysics(Result(dir.path / "straight"), resumed);
}

TEST_CASE("a run killed without warning continues from its last checkpoint at the interval", "[host][checkpoint][rig]") {
  TempDir dir("checkpoint_killed");
  const fs::path straight = dir.path / "straight", cut = dir.path / "cut";
  std::vector<std::string> args = SmallRig(true, 1);
  std::string line;
  for (const std::string& a : args) line += " " + (a[0] == '-' ? a : "'" + a + "'");
  REQUIRE(RunRepose("run" + line + " --no-progress --out " + Quote(straight), dir.path).exitCode == repose::cExitOk);
  args.insert(args.end(), {"--set", "output.checkpoint_interval=0.3"});
  CHECK(RunAndStop(args, cut, SIGKILL) == -1);  // killed: no result.json, only the interval's checkpoint
  CHECK_FALSE(fs::exists(cut / "result.json"));
  const Outcome resumed = RunRepose("run --no-progress --resume " + Quote(cut), dir.path);
  INFO(resumed.err);
  REQUIRE(resumed.exitCode == repose::cExitOk);
  CheckSamePhysics(Result(straight), Result(cut));
  CHECK(ReadText(straight / "trace.csv") == ReadText(cut / "trace.csv"));
}
