// The repose program from the outside: exit codes, stderr lines and the files it writes, run as a
// separate process the way scripts use it (docs/design.md section 6).

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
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
#include "report/vtk_series.h"

#include "scene/scene_file.h"

namespace {

namespace fs = std::filesystem;
using namespace repose::test;

/// One sphere dropped onto a plane, 0.01 s: about 500 steps.
const char* const cDropScene = R"(
[simulation]
duration = 0.01
threads = 1

[materials.grain]
shear_modulus = 3.0e7
poisson = 0.31
density = 1180.0

[materials.concrete]
shear_modulus = 1.0e6
poisson = 0.2
density = 2400.0

[[interactions]]
materials = ["grain", "grain"]
restitution = 0.1
static_friction = 0.2

[[interactions]]
materials = ["grain", "concrete"]
restitution = 0.1
static_friction = 0.53
rolling_friction = 0.01

[[bodies]]
material = "grain"
radius = 0.0038
position = [0.0, 0.0045, 0.0]
velocity = [0.0, -0.5, 0.0]

[[walls]]
type = "plane"
material = "concrete"
normal = [0.0, 1.0, 0.0]

[output]
trace_interval = 0.001
)";

}  // namespace

TEST_CASE("repose run writes result.json with the stable keys", "[host]") {
  TempDir dir("run");
  WriteText(dir.path / "drop.toml", cDropScene);
  const Outcome outcome = RunRepose("run " + Quote(dir.path / "drop.toml") + " --out " + Quote(dir.path / "out"),
                                    dir.path);
  INFO("stderr: " << outcome.err);
  REQUIRE(outcome.exitCode == repose::cExitOk);
  CHECK(outcome.err.empty());  // no progress line: stderr is not a terminal
  CHECK(outcome.out.find("completed") != std::string::npos);

  const nlohmann::json result = nlohmann::json::parse(ReadText(dir.path / "out" / "result.json"));
  for (const char* key : {"alpha_x_deg", "alpha_z_deg", "alpha_deg", "pile_height_m", "x_max_m", "z_max_m",
                          "excluded_grains", "grains", "spheres", "steps", "dt_s", "simulated_s", "wall_s",
                          "steps_per_s", "sphere_steps_per_s", "threads", "arena_bytes", "build", "seed", "scene"}) {
    INFO("key " << key);
    CHECK(result.contains(key));
  }
  // Not a repose scene: the pile keys are there, and null.
  CHECK(result["alpha_deg"].is_null());
  CHECK(result["excluded_grains"].is_null());
  for (const char* key : {"bulk_density_kg_m3", "fill_height_m", "fill_mass_kg", "pile_top_height_m",
                          "pile_footprint_diameter_m", "stray_share"}) {
    INFO("key " << key);
    CHECK(result[key].is_null());
  }
  CHECK(result["grains"] == 1);
  CHECK(result["spheres"] == 1);
  CHECK(result["threads"] == 1);
  CHECK(result["interrupted"] == false);
  CHECK(result["steps"].get<long long>() > 0);
  CHECK(result["simulated_s"].get<double>() >= 0.01);
  CHECK(result["arena_bytes"].get<long long>() > 0);
  CHECK(result["scene"]["bodies"][0]["radius"] == 0.0038);

  // trace.csv: a header, then one row for the single body at t = 0 and every 1 ms.
  const std::string trace = ReadText(dir.path / "out" / "trace.csv");
  CHECK(trace.rfind("t,body,x,y,z,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz\n0,0,0,0.0045,0,", 0) == 0);
  CHECK(LineCount(trace) >= 11);
  // No temporary files are left behind by the atomic write.
  for (const auto& entry : fs::directory_iterator(dir.path / "out")) {
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
  }
}

TEST_CASE("the exit codes are the numbers scripts read", "[host]") {
  // Scripts read these numbers, as the batch engine reads its cases': the names may move, the numbers stay.
  CHECK(repose::cExitOk == 0);
  CHECK(repose::cExitBadInput == 2);
  CHECK(repose::cExitRunFailed == 3);
  CHECK(repose::cExitNotStarted == 127);
  CHECK(repose::ExitCodeOfSignal(SIGTERM) == 143);
  CHECK(repose::cExitInterrupted == 130);
}

TEST_CASE("repose run with a bad key exits 2 with one line naming it", "[host]") {
  TempDir dir("badkey");
  WriteText(dir.path / "drop.toml", cDropScene);
  const std::string scene = Quote(dir.path / "drop.toml");
  const std::string out = " --out " + Quote(dir.path / "out");

  const Outcome typo = RunRepose("run " + scene + out + " --set simulation.dtt=1e-6", dir.path);
  CHECK(typo.exitCode == repose::cExitBadInput);
  CHECK(LineCount(typo.err) == 1);
  CHECK(typo.err.rfind("repose: error: simulation.dtt: unknown key", 0) == 0);

  const Outcome range = RunRepose("run " + scene + out + " --set bodies[0].radius=-0.001", dir.path);
  CHECK(range.exitCode == repose::cExitBadInput);
  CHECK(LineCount(range.err) == 1);
  CHECK(range.err.find("bodies[0].radius: must be > 0, got -0.001") != std::string::npos);

  WriteText(dir.path / "typo.toml", std::string(cDropScene) + "\n[outptu]\n");
  const Outcome section = RunRepose("run " + Quote(dir.path / "typo.toml") + out, dir.path);
  CHECK(section.exitCode == repose::cExitBadInput);
  CHECK(section.err.find("outptu: unknown key") != std::string::npos);

  const Outcome missing = RunRepose("run " + Quote(dir.path / "nope.toml") + out, dir.path);
  CHECK(missing.exitCode == repose::cExitBadInput);
  CHECK(LineCount(missing.err) == 1);

  const Outcome option = RunRepose("run --frobnicate", dir.path);
  CHECK(option.exitCode == repose::cExitBadInput);
  CHECK(LineCount(option.err) == 1);
}

TEST_CASE("repose run exits 3 when the run fails", "[host]") {
  TempDir dir("failed");
  // A second body started deep inside the first (allowed on purpose) is thrown out far faster
  // than anything in the scene could make it go: the watchdog stops the run (docs/stability.md).
  WriteText(dir.path / "drop.toml", std::string(cDropScene) + R"(
[[bodies]]
material = "grain"
radius = 0.0038
position = [0.0, 0.0085, 0.0]
)");
  const std::string out = " --out " + Quote(dir.path / "out");
  const Outcome outcome = RunRepose("run " + Quote(dir.path / "drop.toml") + out + " --set simulation.allow_initial_overlap=true",
                                    dir.path);
  CHECK(outcome.exitCode == repose::cExitRunFailed);
  CHECK(outcome.err.find("repose: run failed: watchdog: ") == 0);
  const nlohmann::json result = nlohmann::json::parse(ReadText(dir.path / "out" / "result.json"));
  CHECK(result["failed"] == true);
  CHECK(result["failure"].get<std::string>().find("body ") != std::string::npos);

  // A body shot at 1e9 m/s (it would leave the indexable domain in the first step) is refused
  // before any step: no step resolves its contacts.
  WriteText(dir.path / "shot.toml", std::string(cDropScene) + R"(
[[bodies]]
material = "grain"
radius = 0.0038
position = [0.1, 0.0045, 0.0]
velocity = [1.0e9, 0.0, 0.0]
)");
  const Outcome shot = RunRepose("run " + Quote(dir.path / "shot.toml") + out, dir.path);
  CHECK(shot.exitCode == repose::cExitBadInput);
  CHECK(shot.err.find("repose: error: simulation.dt_rayleigh_fraction: ") == 0);
}

TEST_CASE("repose scene prints the embedded paper scene", "[host]") {
  TempDir dir("scene");
  const Outcome outcome = RunRepose("scene", dir.path);
  CHECK(outcome.exitCode == repose::cExitOk);
  CHECK(outcome.out == repose::DefaultSceneText());
}

TEST_CASE("repose --version and --help exit 0", "[host]") {
  TempDir dir("version");
  const Outcome version = RunRepose("--version", dir.path);
  CHECK(version.exitCode == repose::cExitOk);
  CHECK(version.out.rfind("repose ", 0) == 0);
  const Outcome help = RunRepose("--help", dir.path);
  CHECK(help.exitCode == repose::cExitOk);
  CHECK(help.out.find("run") != std::string::npos);
  const Outcome runHelp = RunRepose("run --help", dir.path);
  CHECK(runHelp.exitCode == repose::cExitOk);
  CHECK(runHelp.out.find("--set") != std::string::npos);
}

// A reduced repose run (tube scaled to 0.2: 164 grains, lift from 0.15 s, end at 0.4 s) completes,
// reports a pile, and a second run gives the same physics fields bit for bit.
TEST_CASE("a reduced repose run completes and repeats exactly", "[host][repose]") {
  TempDir dir("protocol");
  const std::string settings =
      "--set repose.scale=0.2 --set repose.settle_time=0.15 --set simulation.duration=0.4 --set simulation.threads=1";
  const Outcome first = RunRepose("run " + settings + " --out " + Quote(dir.path / "a"), dir.path);
  REQUIRE(first.exitCode == repose::cExitOk);
  const Outcome second = RunRepose("run " + settings + " --out " + Quote(dir.path / "b"), dir.path);
  REQUIRE(second.exitCode == repose::cExitOk);
  nlohmann::json a, b;
  std::ifstream(dir.path / "a" / "result.json") >> a;
  std::ifstream(dir.path / "b" / "result.json") >> b;
  CHECK(a["grains"] == 164);
  CHECK(a["spheres"] == 164);
  REQUIRE(a["alpha_deg"].is_number());
  CHECK(a["alpha_deg"].get<double>() > 0.0);
  CHECK(a["alpha_deg"].get<double>() < 45.0);
  CHECK(a["excluded_grains"].get<long>() + a["pile_grains"].get<long>() == 164);
  for (const char* key : {"alpha_x_deg", "alpha_z_deg", "alpha_deg", "alpha_fit_deg", "pile_height_m", "x_max_m",
                          "z_max_m", "excluded_grains", "steps", "dt_s", "simulated_s"}) {
    INFO(key);
    CHECK(a[key] == b[key]);
  }
}

TEST_CASE("Ctrl-C stops a run, keeps what it had and exits 130", "[host]") {
  TempDir dir("interrupt");
  WriteText(dir.path / "drop.toml", cDropScene);
  const std::string scene = (dir.path / "drop.toml").string();
  const std::string out = (dir.path / "out").string();
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // A run far too long to finish: 10^4 s of simulated time.
    execl(REPOSE_BINARY, REPOSE_BINARY, "run", scene.c_str(), "--out", out.c_str(), "--set",
          "simulation.duration=1e4", "--set", "output.trace_interval=1", static_cast<char*>(nullptr));
    _exit(repose::cExitNotStarted);
  }
  // Wait until the run is stepping (its trace exists), then interrupt it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(fs::path(out) / "trace.csv") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == repose::cExitInterrupted);
  const nlohmann::json result = nlohmann::json::parse(ReadText(fs::path(out) / "result.json"));
  CHECK(result["interrupted"] == true);
  CHECK(result["simulated_s"].get<double>() < 1.0e4);
  CHECK(LineCount(ReadText(fs::path(out) / "trace.csv")) >= 2);
}

TEST_CASE("ParaView series: particles and walls at the times asked for, and run.pvd listing them", "[host]") {
  TempDir dir("vtk");
  WriteText(dir.path / "drop.toml", cDropScene);
  const Outcome outcome = RunRepose("run " + Quote(dir.path / "drop.toml") + " --set \"output.vtk_times=[0.0, 0.005]\" --out " +
                                        Quote(dir.path / "out"),
                                    dir.path);
  REQUIRE(outcome.exitCode == repose::cExitOk);
  for (const char* name : {"particles_0000.vtp", "particles_0001.vtp"}) {
    const std::string text = ReadText(dir.path / "out" / name);
    CHECK(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0) == 0);
    CHECK(text.find("NumberOfPoints=\"1\" NumberOfVerts=\"1\"") != std::string::npos);
    for (const char* array : {"\"radius\"", "\"velocity\"", "\"angular_velocity\"", "\"body\"", "\"material\""})
      CHECK(text.find(std::string("Name=") + array) != std::string::npos);
    CHECK(text.find("format=\"binary\"") != std::string::npos);
    CHECK(text.find("format=\"ascii\"") == std::string::npos);
  }
  CHECK(ReadText(dir.path / "out" / "walls_0001.vtp").find("NumberOfPolys=\"1\"") != std::string::npos);  // the floor
  const std::string pvd = ReadText(dir.path / "out" / "run.pvd");
  CHECK(pvd.find("<DataSet timestep=\"0\" part=\"0\" file=\"particles_0000.vtp\"/>") != std::string::npos);
  CHECK(pvd.find("part=\"1\" file=\"walls_0001.vtp\"") != std::string::npos);
}

TEST_CASE("base64 of VTK's binary arrays follows RFC 4648", "[host]") {
  CHECK(repose::Base64("") == "");
  CHECK(repose::Base64("f") == "Zg==");
  CHECK(repose::Base64("fo") == "Zm8=");
  CHECK(repose::Base64("foo") == "Zm9v");
  CHECK(repose::Base64("foobar") == "Zm9vYmFy");
  CHECK(repose::Base64(std::string("\xff\x00\x10", 3)) == "/wAQ");
}

TEST_CASE("simulation.rest_speed ends a run once the grains rest, at a step fixed by the scene", "[host]") {
  TempDir dir("rest");
  std::string scene = cDropScene;
  scene.replace(scene.find("duration = 0.01"), 15, "duration = 1.0\nrest_speed = 0.01\nrest_window = 0.05");
  scene.replace(scene.find("velocity = [0.0, -0.5, 0.0]"), 27, "velocity = [0.0, 0.0, 0.0]");
  WriteText(dir.path / "rest.toml", scene);
  nlohmann::json results[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir.path / ("out" + std::to_string(k));
    const Outcome outcome = RunRepose("run " + Quote(dir.path / "rest.toml") + " --out " + Quote(out), dir.path);
    REQUIRE(outcome.exitCode == repose::cExitOk);
    results[k] = nlohmann::json::parse(ReadText(out / "result.json"));
  }
  CHECK(results[0]["end"] == "completed");
  CHECK(results[0]["stopped_at_rest"] == true);
  CHECK(results[0]["simulated_s"].get<double>() < 0.1);  // the window and a check or two, not the duration
  CHECK(results[0]["rest_rms_speed_m_s"].get<double>() < 0.01);
  CHECK(results[0]["steps"] == results[1]["steps"]);

  // A repose test rests only once the tube has cleared every grain: not at 0.25 s of a 0.75 m tube.
  const Outcome repose = RunRepose("run --set repose.scale=0.15 --set repose.settle_time=0.1 --set "
                                   "simulation.duration=0.25 --set simulation.rest_speed=1000 --out " +
                                       Quote(dir.path / "repose"),
                                   dir.path);
  REQUIRE(repose.exitCode == repose::cExitOk);
  const nlohmann::json tube = nlohmann::json::parse(ReadText(dir.path / "repose" / "result.json"));
  CHECK(tube["stopped_at_rest"] == false);
  CHECK(tube["steps"] == tube["planned_steps"]);

  const Outcome alone = RunRepose("run --set simulation.rest_window=0.1 --out " + Quote(dir.path / "bad"), dir.path);
  CHECK(alone.exitCode == repose::cExitBadInput);
  CHECK(alone.err.find("simulation.rest_window: needs simulation.rest_speed") != std::string::npos);
}
