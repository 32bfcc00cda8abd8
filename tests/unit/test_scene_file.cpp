// Scene files: a good scene converts field by field; every kind of bad input is an InputError of
// one line that names the key; --set overrides reach the scene; the embedded paper scene parses.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "run/step_schedule.h"
#include "scene/model_presets.h"
#include "scene/scene_file.h"

namespace {

using repose::InputError;
using repose::ParseSceneText;
using repose::SceneFile;

/// A scene with a bit of everything the explicit-body format has.
const std::string cGoodScene = R"(
[simulation]
duration = 0.5
dt = 1.0e-5
gravity = [0.0, -9.81, 0.0]
seed = 7
threads = 1
skin = 0.0005

[materials.grain]
shear_modulus = 3.0e7
poisson = 0.31
density = 1180.0

[materials.steel]
shear_modulus = 1.0e6
poisson = 0.3
density = 7500

[[interactions]]
materials = ["grain", "grain"]
restitution = 0.1
static_friction = 0.2
rolling_friction = 0.01

[[interactions]]
materials = ["steel", "grain"]
restitution = 0.5
static_friction = 0.3

[[bodies]]
material = "grain"
radius = 0.0038
position = [0.0, 0.1, 0.0]
velocity = [0.0, -1.0, 0.0]

[[bodies]]
material = "grain"
spheres = [[0.0, 0.0019, 0.0, 0.0038], [0.0, -0.0019, 0.0, 0.0038]]
position = [0.05, 0.1, 0.0]
angular_velocity = [0.0, 0.0, 2.0]
orientation = [2.0, 0.0, 0.0, 0.0]

[[walls]]
type = "plane"
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 2.0, 0.0]

[[walls]]
type = "cylinder"
material = "steel"
base = [0.0, 0.0, 0.0]
axis = [0.0, 1.0, 0.0]
radius = 0.1
height = 0.75
motion = { start = 0.6, velocity = [0.0, 0.11, 0.0] }

[output]
trace_interval = 1.0e-3
)";

/// The message of the InputError that parsing throws, or "" when it parses.
std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ParseSceneText(text, "scene.toml", overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

/// cGoodScene with the first occurrence of `from` replaced by `to`.
std::string GoodSceneWith(const std::string& from, const std::string& to) {
  std::string text = cGoodScene;
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

void CheckOneLineNaming(const std::string& message, const std::string& expected) {
  INFO("message: " << message);
  CHECK(message.find('\n') == std::string::npos);
  CHECK(message.find(expected) != std::string::npos);
}

}  // namespace

TEST_CASE("a good scene converts every field", "[host]") {
  const SceneFile file = ParseSceneText(cGoodScene, "scene.toml");
  const dem::SceneDesc& scene = file.scene;

  CHECK(file.run.duration == 0.5);
  CHECK(file.run.seed == 7);
  CHECK(file.run.threads == 1);
  CHECK(scene.threads == 1);
  CHECK(scene.dt == 1.0e-5);
  CHECK(scene.skin == 0.0005);
  CHECK(scene.precision == dem::EPrecision::Double);
  CHECK(scene.rollingLever == dem::ERollingLever::Sphere);
  CHECK(scene.gravity.y == -9.81);
  CHECK_FALSE(file.repose.has_value());
  REQUIRE(file.output.traceInterval.has_value());
  CHECK(*file.output.traceInterval == 1.0e-3);

  // Materials are indexed in name order; an integer density is a number like any other.
  REQUIRE(scene.materials.size() == 2);
  CHECK(scene.materials[0].name == "grain");
  CHECK(scene.materials[1].name == "steel");
  CHECK(scene.materials[1].density == 7500.0);

  REQUIRE(scene.interactions.size() == 2);
  CHECK(scene.interactions[1].materialA == 1);
  CHECK(scene.interactions[1].materialB == 0);
  CHECK(scene.interactions[1].restitution == 0.5);
  CHECK(scene.interactions[1].rollingFriction == 0.0);  // default

  REQUIRE(scene.bodies.size() == 2);
  CHECK(scene.bodies[0].radius == 0.0038);
  CHECK(scene.bodies[0].spheres.empty());
  CHECK(scene.bodies[0].velocity.y == -1.0);
  REQUIRE(scene.bodies[1].spheres.size() == 2);
  CHECK(scene.bodies[1].spheres[1].offset.y == -0.0019);
  CHECK(scene.bodies[1].spheres[1].radius == 0.0038);
  CHECK(scene.bodies[1].angularVelocity.z == 2.0);
  CHECK(scene.bodies[1].orientation.w == 1.0);  // normalised

  REQUIRE(scene.walls.size() == 2);
  CHECK(scene.walls[0].type == dem::EWallType::Plane);
  CHECK(scene.walls[0].material == 1);
  CHECK(scene.walls[0].normal.y == 1.0);  // normalised
  CHECK_FALSE(scene.walls[0].moving);
  CHECK(scene.walls[1].type == dem::EWallType::Cylinder);
  CHECK(scene.walls[1].radius == 0.1);
  CHECK(scene.walls[1].height == 0.75);
  CHECK(scene.walls[1].moving);
  CHECK(scene.walls[1].motion.start == 0.6);
  CHECK(scene.walls[1].motion.velocity.y == 0.11);

  // The effective TOML reads back to the same scene.
  const SceneFile again = ParseSceneText(file.effectiveToml, "effective.toml");
  CHECK(again.scene.bodies.size() == 2);
  CHECK(again.scene.walls[1].motion.velocity.y == 0.11);
}

TEST_CASE("bad values are errors naming the key and the value", "[host]") {
  CheckOneLineNaming(ErrorOf(GoodSceneWith("radius = 0.0038", "radius = -0.001")),
                     "bodies[0].radius: must be > 0, got -0.001");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("[\"steel\", \"grain\"]", "[\"stell\", \"grain\"]")),
                     "interactions[1].materials: unknown material \"stell\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("restitution = 0.5", "restitution = 0")),
                     "interactions[1].restitution: must be in (0, 1], got 0");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("restitution = 0.5", "restitution = 1.5")),
                     "interactions[1].restitution: must be in (0, 1], got 1.5");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("poisson = 0.31", "poisson = 0.5")),
                     "materials.grain.poisson: must be in [0, 0.5), got 0.5");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("density = 1180.0", "density = 0.0")),
                     "materials.grain.density: must be > 0, got 0");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("normal = [0.0, 2.0, 0.0]", "normal = [0.0, 0.0, 0.0]")),
                     "walls[0].normal: must be non-zero");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("normal = [0.0, 2.0, 0.0]", "normal = [0.0, 1.0]")),
                     "walls[0].normal: must be an array of 3 numbers, got [0, 1]");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("type = \"plane\"", "type = \"sphere\"")),
                     "walls[0].type: must be \"plane\" or \"cylinder\", got \"sphere\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("duration = 0.5", "duration = \"long\"")),
                     "simulation.duration: must be a number, got \"long\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("threads = 1", "threads = 1.5")),
                     "simulation.threads: must be an integer, got 1.5");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("threads = 1", "threads = 1\nprecision = \"half\"")),
                     "simulation.precision: must be \"double\" or \"float\", got \"half\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("threads = 1", "threads = 1\nrolling_lever = \"tip\"")),
                     "simulation.rolling_lever: must be \"sphere\" or \"body\", got \"tip\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("dt = 1.0e-5", "dt = 1.0e-5\ndt_rayleigh_fraction = 0.25")),
                     "simulation.dt: give dt or dt_rayleigh_fraction, not both");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("radius = 0.0038", "radius = 0.0038\nspheres = [[0, 0, 0, 0.001]]")),
                     "bodies[0].spheres: give radius (one sphere) or spheres (a clump), not both");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("[0.0, -0.0019, 0.0, 0.0038]", "[0.0, -0.0019, 0.0, 0.0]")),
                     "bodies[1].spheres[1]: radius (4th number) must be > 0");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("position = [0.0, 0.1, 0.0]\nvelocity", "velocity")),
                     "bodies[0].position: missing key");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("start = 0.6", "start = -1.0")),
                     "walls[1].motion.start: must be >= 0, got -1");
}

TEST_CASE("unknown keys are errors, with a suggestion for typos", "[host]") {
  CheckOneLineNaming(ErrorOf(GoodSceneWith("dt = 1.0e-5", "dtt = 1.0e-5")), "simulation.dtt: unknown key");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("dt = 1.0e-5", "dtt = 1.0e-5")), "did you mean \"dt\"");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("[simulation]", "[simulaton]")), "simulaton: unknown key");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("poisson = 0.31", "poisson = 0.31\ncolour = \"red\"")),
                     "materials.grain.colour: unknown key");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("normal = [0.0, 2.0, 0.0]", "normal = [0.0, 2.0, 0.0]\nradius = 0.1")),
                     "walls[0].radius: unknown key (a plane wall takes");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("start = 0.6", "begin = 0.6")), "walls[1].motion.begin: unknown key");
}

TEST_CASE("TOML syntax errors give file, line and column", "[host]") {
  const std::string message = ErrorOf(GoodSceneWith("seed = 7", "seed = = 7"));
  CheckOneLineNaming(message, "scene.toml:6:");
  CheckOneLineNaming(message, "TOML syntax error");
}

TEST_CASE("a missing interaction names the pair that can touch", "[host]") {
  // Remove the steel-grain entry: the bodies (grain) can touch the walls (steel).
  std::string text = cGoodScene;
  const std::size_t begin = text.find("[[interactions]]\nmaterials = [\"steel\"");
  const std::size_t end = text.find("[[bodies]]");
  REQUIRE(begin != std::string::npos);
  text.erase(begin, end - begin);
  CheckOneLineNaming(ErrorOf(text), "interactions: no entry for materials [\"grain\", \"steel\"]");

  CheckOneLineNaming(ErrorOf(GoodSceneWith("[\"grain\", \"grain\"]", "[\"steel\", \"steel\"]")),
                     "interactions: no entry for materials [\"grain\", \"grain\"]");
  CheckOneLineNaming(ErrorOf(GoodSceneWith("[\"steel\", \"grain\"]", "[\"grain\", \"grain\"]")),
                     "interactions[1].materials: pair [\"grain\", \"grain\"] is already given in interactions[0]");
}

TEST_CASE("overrides set values before the scene is converted", "[host]") {
  const SceneFile file = ParseSceneText(cGoodScene, "scene.toml",
                                        {"simulation.threads=2", "materials.grain.density=1200",
                                         "simulation.gravity=[0,-1.62,0]", "bodies[0].radius=0.002",
                                         "bodies.1.position[0]=0.07", "walls[1].motion.start=0.25",
                                         "output.trace_interval=0.01", "simulation.seed=11",
                                         "simulation.precision=float"});
  CHECK(file.run.threads == 2);
  CHECK(file.scene.precision == dem::EPrecision::Float);
  CHECK(ParseSceneText(cGoodScene, "scene.toml", {"simulation.rolling_lever=body"}).scene.rollingLever ==
        dem::ERollingLever::Body);
  CHECK(file.scene.threads == 2);
  CHECK(file.scene.materials[0].density == 1200.0);
  CHECK(file.scene.gravity.y == -1.62);
  CHECK(file.scene.bodies[0].radius == 0.002);
  CHECK(file.scene.bodies[1].position.x == 0.07);
  CHECK(file.scene.walls[1].motion.start == 0.25);
  CHECK(*file.output.traceInterval == 0.01);
  CHECK(file.run.seed == 11);
  // The effective scene has the overrides in it.
  CHECK(file.effectiveToml.find("1200") != std::string::npos);
}

TEST_CASE("an override of one alternative replaces the other", "[host]") {
  const SceneFile byFraction = ParseSceneText(cGoodScene, "scene.toml", {"simulation.dt_rayleigh_fraction=0.1"});
  CHECK(byFraction.scene.dt == 0.0);
  CHECK(byFraction.scene.dtRayleighFraction == 0.1);

  const SceneFile clump = ParseSceneText(cGoodScene, "scene.toml", {"bodies[0].spheres=[[0, 0, 0, 0.001]]"});
  CHECK(clump.scene.bodies[0].spheres.size() == 1);

  const SceneFile counted = ParseSceneText(repose::DefaultSceneText(), "paper", {"repose.count=100"});
  CHECK(counted.repose->count == 100);
}

TEST_CASE("override values: bare words are strings, shell-style numbers are numbers", "[host]") {
  const SceneFile file = ParseSceneText(cGoodScene, "scene.toml",
                                        {"walls[0].type=plane", "walls[1].material=\"grain\"", "simulation.duration=.25",
                                         "simulation.dt=2e-6"});
  CHECK(file.scene.walls[1].material == 0);
  CHECK(file.run.duration == 0.25);
  CHECK(file.scene.dt == 2.0e-6);
  CheckOneLineNaming(ErrorOf(cGoodScene, {"walls[0].type=cyl"}), "walls[0].type: must be \"plane\" or \"cylinder\", got \"cyl\"");
}

TEST_CASE("bad overrides are errors naming the key", "[host]") {
  CheckOneLineNaming(ErrorOf(cGoodScene, {"simulation.dtt=1"}), "simulation.dtt: unknown key");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"simulaton.dt=1"}), "simulaton: unknown key");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"bodies[5].radius=1"}), "bodies[5]: no such element");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"simulation.duration.x=1"}), "simulation.duration: is a value, not a table");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"bodies.radius=1"}), "bodies: is an array");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"no-equals-sign"}), "--set no-equals-sign: expected KEY=VALUE");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"bodies[0].radius=-1"}), "bodies[0].radius: must be > 0, got -1");
}

TEST_CASE("the default paper scene parses with the paper's values", "[host]") {
  const SceneFile file = ParseSceneText(repose::DefaultSceneText(), "paper_repose.toml");
  CHECK(file.run.duration == 2.5);
  CHECK(file.scene.dt == 0.0);
  CHECK(file.scene.dtRayleighFraction == 0.25);
  CHECK(file.scene.gravity.y == -9.81);
  CHECK(file.run.seed == 1);
  CHECK_FALSE(file.output.traceInterval.has_value());
  REQUIRE(file.scene.materials.size() == 3);
  REQUIRE(file.scene.interactions.size() == 3);
  CHECK(file.scene.bodies.empty());
  REQUIRE(file.repose.has_value());
  const repose::ReposeSettings& r = *file.repose;
  CHECK(r.d == 0.0);
  CHECK(r.sphereRadius == 0.0038);
  CHECK(r.cylinderDiameter == 0.2);
  CHECK(r.cylinderHeight == 0.75);
  CHECK(r.totalMass == 5.56);
  CHECK(r.count == 0);
  CHECK(r.settleTime == 0.6);
  CHECK(r.liftSpeed == 0.11);
  CHECK(r.pileGapRatio == 0.1);
  const auto& materials = file.scene.materials;
  CHECK(materials[r.grainMaterial].name == "grain");
  CHECK(materials[r.grainMaterial].shearModulus == 3.0e7);
  CHECK(materials[r.cylinderMaterial].name == "steel");
  CHECK(materials[r.floorMaterial].name == "concrete");
  // Table 2: only grain-concrete has a different static friction.
  for (const dem::InteractionDesc& i : file.scene.interactions) {
    const bool floor = i.materialA == r.floorMaterial || i.materialB == r.floorMaterial;
    CHECK(i.restitution == 0.1);
    CHECK(i.staticFriction == (floor ? 0.53 : 0.2));
    CHECK(i.rollingFriction == 0.01);
  }
}

TEST_CASE("the embedded paper scene is host/scenes/paper_repose.toml", "[host]") {
  // DEM_TEST_DATA_DIR is <source>/tests/data (which need not exist): go up lexically.
  const std::filesystem::path source = std::filesystem::path(DEM_TEST_DATA_DIR).parent_path().parent_path();
  std::ifstream in(source / "host" / "scenes" / "paper_repose.toml", std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(text.str() == repose::DefaultSceneText());
}

TEST_CASE("repose settings are checked", "[host]") {
  const std::string paper(repose::DefaultSceneText());
  CheckOneLineNaming(ErrorOf(paper, {"repose.d=0.008"}), "repose.d: must be in [0, 2 x sphere_radius] = [0, 0.0076], got 0.008");
  CheckOneLineNaming(ErrorOf(paper, {"repose.settle_time=3"}), "repose.settle_time: must be < simulation.duration (2.5), got 3");
  CheckOneLineNaming(ErrorOf(paper, {"repose.count=0"}), "repose.count: must be >= 1, got 0");
  CheckOneLineNaming(ErrorOf(paper, {"repose.floor_material=wood"}), "repose.floor_material: unknown material \"wood\"");
  CheckOneLineNaming(ErrorOf(paper, {"repose.lift=0.1"}), "repose.lift: unknown key");
  CheckOneLineNaming(ErrorOf(paper, {"interactions[2].materials=[\"grain\", \"steel\"]"}),
                     "interactions[2].materials: pair [\"grain\", \"steel\"] is already given in interactions[1]");
  // The d = 7.6 mm grain of Table 3 is allowed (the spheres touch in one point).
  CHECK(ParseSceneText(paper, "paper", {"repose.d=0.0076"}).repose->d == 0.0076);
}

TEST_CASE("a scene with nothing to run is an error", "[host]") {
  std::string text = cGoodScene;
  text.erase(text.find("[[bodies]]"), text.find("[[walls]]") - text.find("[[bodies]]"));
  CheckOneLineNaming(ErrorOf(text), "bodies: the scene has no [[bodies]] and no [repose] section");
}

TEST_CASE("steps to reach a duration forgive rounding", "[host]") {
  CHECK(repose::StepsForDuration(2.5, 2.5e-5) == 100000);
  CHECK(repose::StepsForDuration(0.01, 3.0e-3) == 4);
  // docs/design.md section 2: 2.5 s at 0.25 T_R for the paper's grain is 123,835 steps.
  const double rayleigh = M_PI * 0.0038 * std::sqrt(1180.0 / 3.0e7) / (0.1631 * 0.31 + 0.8766);
  CHECK(repose::StepsForDuration(2.5, 0.25 * rayleigh) == 123835);
}

TEST_CASE("the [model] table picks the rolling model and lever, and --model sets it whole", "[host]") {
  const SceneFile plain = ParseSceneText(cGoodScene, "scene.toml", {});
  CHECK(plain.scene.rollingModel == dem::ERollingModel::OwnSpin);
  const SceneFile liggghts = ParseSceneText(cGoodScene, "scene.toml", repose::ModelPresetOverrides("liggghts"));
  CHECK(liggghts.scene.rollingModel == dem::ERollingModel::RelativeSpin);
  CHECK(liggghts.scene.rollingLever == dem::ERollingLever::Sphere);
  std::vector<std::string> edem = repose::ModelPresetOverrides("edem");
  CHECK(ParseSceneText(cGoodScene, "scene.toml", edem).scene.rollingLever == dem::ERollingLever::Body);
  edem.push_back("model.rolling_lever=sphere");  // a --set after the preset wins
  CHECK(ParseSceneText(cGoodScene, "scene.toml", edem).scene.rollingLever == dem::ERollingLever::Sphere);
  CHECK_THROWS_WITH(repose::ModelPresetOverrides("yade"), Catch::Contains("--model: must be edem, edem27 or liggghts"));

  const auto withModel = [](const std::string& lines) {
    return GoodSceneWith("[materials.grain]", "[model]\n" + lines + "\n\n[materials.grain]");
  };
  CheckOneLineNaming(ErrorOf(withModel("rolling = \"epsd\"")),
                     "model.rolling: must be \"edem_cdt\" or \"liggghts_cdt\", got \"epsd\"");
  CheckOneLineNaming(ErrorOf(withModel("rolling_lever = \"tip\"")),
                     "model.rolling_lever: must be \"sphere\" or \"body\", got \"tip\"");
  CheckOneLineNaming(ErrorOf(withModel("damping = 1")), "model.damping: unknown key");
  CheckOneLineNaming(ErrorOf(withModel("coulomb_normal_force = \"hertz\"")),
                     "model.coulomb_normal_force: must be \"elastic\" (the Hertz part) or \"total\" (with the damping), got \"hertz\"");
  const SceneFile edemFile = ParseSceneText(cGoodScene, "scene.toml", repose::ModelPresetOverrides("edem"));
  CHECK(edemFile.scene.coulombNormalForce == dem::ENormalForce::Elastic);
  CHECK(edemFile.scene.rollingNormalForce == dem::ENormalForce::Elastic);
  CHECK(plain.scene.coulombNormalForce == dem::ENormalForce::Total);
  CHECK(plain.scene.dampingStep == dem::EDampingStep::HalfStep);
  // The float law has the defaults only: a choice it lacks is refused by its key.
  CheckOneLineNaming(ErrorOf(cGoodScene, {"simulation.precision=float", "model.rolling_lever=body"}),
                     "model.rolling_lever: \"body\" needs simulation.precision = \"double\"");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"simulation.precision=float", "model.damping_step=end_of_step"}),
                     "model.damping_step: \"end_of_step\" needs simulation.precision = \"double\"");
  CheckOneLineNaming(ErrorOf(cGoodScene, {"model.rolling=liggghts_cdt", "model.rolling_lever=body"}),
                     "model.rolling_lever: \"body\" belongs to model.rolling = \"edem_cdt\"");
  // edem27 is the defaults with the one choice the paper's EDEM 2.7 runs differ in.
  const SceneFile paperFile = ParseSceneText(cGoodScene, "scene.toml", repose::ModelPresetOverrides("edem27"));
  CHECK(paperFile.scene.rollingLever == dem::ERollingLever::Body);
  CHECK(paperFile.scene.rollingModel == plain.scene.rollingModel);
  CHECK(paperFile.scene.coulombNormalForce == plain.scene.coulombNormalForce);
  CHECK(paperFile.scene.rollingNormalForce == plain.scene.rollingNormalForce);
  CHECK(ParseSceneText(withModel("damping_step = \"end_of_step\""), "scene.toml", {}).scene.dampingStep ==
        dem::EDampingStep::EndOfStep);
  CheckOneLineNaming(ErrorOf(withModel("damping_step = \"full\"")),
                     "model.damping_step: must be \"half_step\" or \"end_of_step\", got \"full\"");
  const std::string twice = GoodSceneWith("threads = 1", "threads = 1\nrolling_lever = \"body\"");
  const std::string model = "[model]\nrolling_lever = \"body\"\n\n[materials.grain]";
  CheckOneLineNaming(ErrorOf(twice.substr(0, twice.find("[materials.grain]")) + model +
                             twice.substr(twice.find("[materials.grain]") + std::string("[materials.grain]").size())),
                     "model.rolling_lever: given twice: also as simulation.rolling_lever, its old key; keep one");
}
