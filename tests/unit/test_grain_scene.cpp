// The repose test's own grain and size distribution: [repose.grain] and [repose.size] read with
// errors that name the key, size classes as a lab gives them, counts that keep the mass fractions,
// a step that follows the smallest sphere, and a mixed fill without overlaps.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "fidelity/fidelity_plan.h"
#include "report/result_json.h"
#include "repose/grain_mix.h"
#include "repose/repose_protocol.h"
#include "scene/grain_sizes.h"
#include "scene/scene_file.h"

using namespace repose;

namespace {

/// The paper's scene without its two-sphere keys (d, sphere_radius), plus `tables`.
std::string PaperWithout2Sphere(const std::string& tables) {
  std::string text(DefaultSceneText());
  for (const char* key : {"\nd = ", "\nsphere_radius = "}) {
    const std::size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.erase(at + 1, text.find('\n', at + 1) - at);
  }
  return text + "\n" + tables;
}

/// The paper's scene plus `tables` (the two-sphere grain of d and sphere_radius).
std::string PaperWith(const std::string& tables) { return std::string(DefaultSceneText()) + "\n" + tables; }

const char* const cWheat = "[repose.grain]\nspheres = [[-0.003, 0, 0, 0.0016], [-0.001, 0, 0, 0.0019], "
                           "[0.001, 0, 0, 0.0019], [0.003, 0, 0, 0.0016]]\n";
const char* const cSieve = "[repose.size]\ndistribution = \"sieve\"\nsieve_mm = [4.0, 5.6, 8.0]\nmass_fraction = [0.3, 0.7]\n";
const char* const cLognormal = "[repose.size]\ndistribution = \"lognormal\"\nmedian = 1.0\nspread = 0.1\nclasses = 4\n";

std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    ParseSceneText(text, "scene.toml", overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

void CheckNames(const std::string& message, const std::string& expected) {
  INFO("message: " << message);
  CHECK(message.find('\n') == std::string::npos);
  CHECK(message.find(expected) != std::string::npos);
}

/// T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766) of the paper's grain material (docs/design.md).
double Rayleigh(const SceneFile& file, double radius) {
  const dem::MaterialDesc& m = file.scene.materials[static_cast<std::size_t>(file.repose->grainMaterial)];
  return std::numbers::pi * radius * std::sqrt(m.density / m.shearModulus) / (0.1631 * m.poisson + 0.8766);
}

std::string Digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace

TEST_CASE("a grain of its own spheres is read in its frame", "[host][grain]") {
  const SceneFile file = ParseSceneText(PaperWithout2Sphere(cWheat), "wheat.toml", {"repose.count=40"});
  REQUIRE(file.repose->grainSpheres.size() == 4);
  CHECK(file.repose->grainSpheres[1].offset.x == -0.001);
  CHECK(file.repose->grainSpheres[3].radius == 0.0016);
  const GrainMix mix = ReposeGrainMix(file);
  REQUIRE(mix.shapes.size() == 1);
  CHECK(mix.Total() == 40);
  // Four spheres overlapping in three lenses of 1.6/1.9 and 1.9/1.9 mm spheres 2 mm apart.
  const auto sphere = [](double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; };
  const auto lens = [](double a, double b, double d) {
    return std::numbers::pi * (a + b - d) * (a + b - d) * (d * d + 2 * d * (a + b) - 3 * (a - b) * (a - b)) / (12 * d);
  };
  const double volume = 2 * sphere(0.0016) + 2 * sphere(0.0019) - 2 * lens(0.0016, 0.0019, 0.002) - lens(0.0019, 0.0019, 0.002);
  CHECK(mix.shapes[0].volume == Approx(volume).epsilon(1e-5));
  // The paper's grain stays: 20,500 spheres of 3.8 mm make 5.56 kg (docs/design.md section 4).
  CHECK(ReposeGrainCount(ParseSceneText(DefaultSceneText(), "paper")) == 20500);
}

TEST_CASE("a bad grain is an error naming its key", "[host][grain]") {
  CheckNames(ErrorOf(PaperWithout2Sphere("[repose.grain]\nspheres = [[0, 0, 0, 0.002], [0.001, 0, 0, 0]]\n")),
             "repose.grain.spheres[1]: radius (4th number) must be > 0");
  CheckNames(ErrorOf(PaperWithout2Sphere("[repose.grain]\nspheres = []\n")), "repose.grain.spheres: must list at least one sphere");
  std::string many = "[repose.grain]\nspheres = [";
  for (int k = 0; k < 17; ++k) many += (k ? ", [" : "[") + std::to_string(0.001 * k) + ", 0, 0, 0.001]";
  CheckNames(ErrorOf(PaperWithout2Sphere(many + "]\n")), "repose.grain.spheres: holds at most 16 spheres, got 17");
  CheckNames(ErrorOf(PaperWithout2Sphere("[repose.grain]\nradius = 0.002\n")), "repose.grain.spheres: missing key");
  CheckNames(ErrorOf(PaperWith(cWheat)), "repose.d: belongs to the two-sphere grain");
  CheckNames(ErrorOf(PaperWithout2Sphere(cWheat), {"repose.d=0.002"}), "repose.d: belongs to the two-sphere grain");
  CheckNames(ErrorOf(PaperWithout2Sphere("[repose.grain]\nspheres = [[0, 0, 0, 0.2]]\n")),
             "repose.cylinder_diameter: must be wider than one grain (0.4 m)");
}

TEST_CASE("sieve classes keep the lab's mass fractions", "[host][grain]") {
  const SceneFile file = ParseSceneText(PaperWith(cSieve), "sieve.toml", {"repose.scale=0.3"});
  const GrainMix mix = ReposeGrainMix(file);
  REQUIRE(mix.shapes.size() == 2);
  // Each class is as wide as the geometric mean of its sieves: spheres of sqrt(4 x 5.6) and sqrt(5.6 x 8) mm.
  const double d0 = std::sqrt(4.0 * 5.6) * 1e-3, d1 = std::sqrt(5.6 * 8.0) * 1e-3;
  REQUIRE(mix.shapes[0].spheres.size() == 1);
  CHECK(mix.shapes[0].spheres[0].radius == Approx(0.5 * d0).epsilon(1e-12));
  CHECK(mix.shapes[1].spheres[0].radius == Approx(0.5 * d1).epsilon(1e-12));
  const double rho = file.scene.materials[static_cast<std::size_t>(file.repose->grainMaterial)].density;
  const double m0 = rho * std::numbers::pi * d0 * d0 * d0 / 6.0, m1 = rho * std::numbers::pi * d1 * d1 * d1 / 6.0;
  const double total = 5.56 * 0.3 * 0.3 * 0.3;
  const double mass0 = static_cast<double>(mix.counts[0]) * m0, mass1 = static_cast<double>(mix.counts[1]) * m1;
  CHECK(std::fabs(mass0 + mass1 - total) < m1);      // the fill's mass to one grain
  CHECK(std::fabs(mass0 - 0.3 * total) < 2.0 * m1);  // each class's to a couple of grains
  // The step follows the smallest sphere; the paper's grain keeps its own step.
  const dem::SceneDesc scene = BuildReposeScene(file);
  CHECK(dem::SceneTimeStep(scene) == Approx(0.25 * Rayleigh(file, 0.5 * d0)).epsilon(1e-12));
  const SceneFile paper = ParseSceneText(DefaultSceneText(), "paper", {"repose.scale=0.2"});
  CHECK(dem::SceneTimeStep(BuildReposeScene(paper)) == Approx(0.25 * Rayleigh(paper, 0.0038)).epsilon(1e-12));
  // An explicit step is checked against the smallest sphere's Rayleigh step too.
  const double between = 0.5 * (Rayleigh(file, 0.5 * d0) + Rayleigh(file, 0.0038));
  CheckNames(ErrorOf(PaperWith(cSieve), {"simulation.dt=" + Digits(between)}), "simulation.dt: must be <=");
  CHECK(ErrorOf(PaperWith(""), {"simulation.dt=" + Digits(between)}).empty());
}

TEST_CASE("a mixed fill places every class without overlaps, the same for a seed", "[host][grain][fill]") {
  const SceneFile file = ParseSceneText(PaperWith(cSieve), "sieve.toml", {"repose.scale=0.25"});
  const GrainMix mix = ReposeGrainMix(file);
  const dem::SceneDesc scene = BuildReposeScene(file);
  REQUIRE(static_cast<std::int64_t>(scene.bodies.size()) == mix.Total());
  std::map<double, std::int64_t> byRadius;
  for (const dem::BodyDesc& b : scene.bodies) ++byRadius[b.radius];
  REQUIRE(byRadius.size() == 2);
  CHECK(byRadius.begin()->second == mix.counts[0]);
  // Classes are mixed through the tube, not layered: both sizes among the first tenth placed.
  std::map<double, int> early;
  for (std::size_t k = 0; k < scene.bodies.size() / 10; ++k) ++early[scene.bodies[k].radius];
  CHECK(early.size() == 2);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    for (std::size_t j = i + 1; j < scene.bodies.size(); ++j) {
      const dem::Vec3 a = scene.bodies[i].position, b = scene.bodies[j].position;
      REQUIRE(std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) >= scene.bodies[i].radius + scene.bodies[j].radius);
    }
  const dem::SceneDesc again = BuildReposeScene(file);
  CHECK(again.bodies.back().position.x == scene.bodies.back().position.x);
  SceneFile other = ParseSceneText(PaperWith(cSieve), "sieve.toml", {"repose.scale=0.25", "simulation.seed=2"});
  CHECK(BuildReposeScene(other).bodies.back().position.x != scene.bodies.back().position.x);
}

TEST_CASE("lognormal and uniform classes sit at their quantiles", "[host][grain]") {
  const SceneFile file = ParseSceneText(PaperWith(cLognormal), "lognormal.toml", {"repose.size.spread=0.2"});
  const SizeClasses sizes = GrainSizeClasses(*file.repose);
  REQUIRE(sizes.classes.size() == 4);
  CHECK_FALSE(sizes.byMass);
  // Classes of equal number at p = 1/8 and 3/8 and their mirrors: exp(+-0.2 z), z the normal quantile.
  CHECK(sizes.classes[0].scale == Approx(std::exp(-0.2 * 1.1503493803760083)).epsilon(1e-9));
  CHECK(sizes.classes[1].scale == Approx(std::exp(-0.2 * 0.3186393639643752)).epsilon(1e-9));
  CHECK(sizes.classes[0].scale * sizes.classes[3].scale == Approx(1.0).epsilon(1e-12));
  CHECK(SmallestGrainSphere(*file.repose) == Approx(0.0038 * sizes.classes[0].scale).epsilon(1e-12));
  // Truncated at the median: every class below it.
  const SizeClasses below = GrainSizeClasses(*ParseSceneText(PaperWith(cLognormal), "l", {"repose.size.max=1"}).repose);
  CHECK(below.classes.back().scale < 1.0);
  const SceneFile uniform = ParseSceneText(
      PaperWith("[repose.size]\ndistribution = \"uniform\"\nmin = 0.8\nmax = 1.2\nclasses = 2\n"), "u", {"repose.d=0.004"});
  const GrainMix mix = ReposeGrainMix(uniform);
  REQUIRE(mix.shapes.size() == 2);
  CHECK(mix.shapes[0].spheres[1].offset.x == Approx(0.5 * 0.004 * 0.9).epsilon(1e-12));  // d scales with the grain
  CHECK(mix.shapes[1].spheres[0].radius == Approx(0.0038 * 1.1).epsilon(1e-12));
  CHECK(std::abs(mix.counts[0] - mix.counts[1]) <= 1);
}

TEST_CASE("bad size keys are errors naming the key, also through --set", "[host][grain]") {
  CheckNames(ErrorOf(PaperWith(""), {"repose.size.spread=0.2"}), "repose.size.distribution: missing key");
  CheckNames(ErrorOf(PaperWith(cLognormal), {"repose.size.sprad=0.2"}),
             "repose.size.sprad: unknown key (a lognormal distribution takes median, spread");
  CheckNames(ErrorOf(PaperWith(""), {"repose.size.distribution=lognormal", "repose.size.sprad=0.2"}),
             "repose.size.sprad: unknown key");  // the typo, not the spread it leaves missing
  CheckNames(ErrorOf(PaperWith(""), {"repose.size.distribution=lognormal"}), "repose.size.spread: missing key");
  CheckNames(ErrorOf(PaperWith(cLognormal), {"repose.size.spread=-1"}), "repose.size.spread: must be > 0");
  CheckNames(ErrorOf(PaperWith(cLognormal), {"repose.size.classes=17"}), "repose.size.classes: must be in [1, 16], got 17");
  CheckNames(ErrorOf(PaperWith(cSieve), {"repose.size.mass_fraction=[0.25, 0.5]"}),
             "repose.size.mass_fraction: must sum to 1 (within 0.01), got 0.75");
  CheckNames(ErrorOf(PaperWith(cSieve), {"repose.size.mass_fraction=[1.0]"}), "repose.size.mass_fraction: must list 2 to 2");
  CheckNames(ErrorOf(PaperWith(cSieve), {"repose.size.sieve_mm=[4.0, 3.0, 8.0]"}),
             "repose.size.sieve_mm[1]: apertures must be > 0 and ascending");
  CheckNames(ErrorOf(PaperWith(cSieve), {"repose.size.distribution=normal"}), "repose.size.distribution: must be \"sieve\"");
  CheckNames(ErrorOf(PaperWith("[repose.size]\ndistribution = \"uniform\"\nmin = 1.2\nmax = 0.8\n")),
             "repose.size.max: must be > min (1.2), got 0.8");
  CheckNames(ErrorOf(PaperWith(cSieve), {"repose.size.spread=0.2"}), "repose.size.spread: unknown key (a sieve distribution");
}

TEST_CASE("result.json names each size class's count and spheres, what a peer code is given", "[host][grain]") {
  const SceneFile file = ParseSceneText(
      PaperWith("[repose.size]\ndistribution = \"uniform\"\nmin = 0.8\nmax = 1.2\nclasses = 2\n"), "u.toml", {"repose.count=101"});
  const nlohmann::json result = nlohmann::json::parse(ResultJsonText(RunReport{}, file));
  const nlohmann::json& classes = result["grain_classes"];
  REQUIRE(classes.size() == 2);
  std::int64_t total = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const double r = 0.0038 * (k == 0 ? 0.9 : 1.1);  // the classes' medians of U(0.8, 1.2), by number
    REQUIRE(classes[k]["spheres"].size() == 1);
    CHECK(classes[k]["spheres"][0][3].get<double>() == Approx(r).epsilon(1e-12));
    CHECK(classes[k]["volume_m3"].get<double>() == Approx(4.0 / 3.0 * std::numbers::pi * r * r * r).epsilon(1e-12));
    total += classes[k]["count"].get<std::int64_t>();
  }
  CHECK(total == 101);
  CHECK(std::abs(classes[0]["count"].get<std::int64_t>() - classes[1]["count"].get<std::int64_t>()) == 1);
}

TEST_CASE("the fidelity map's size knob: one class, or half the spread, as scenes that parse", "[host][grain][fidelity]") {
  const auto levels = [](const SceneFile& file) {
    std::map<std::string, std::vector<std::string>> out;
    for (const FidelityVariant& v : SingleKnobVariants(file)) {
      if (!v.knobs.empty() && v.knobs.front() == "size") out[v.name] = v.sets;
    }
    return out;
  };
  CHECK(levels(ParseSceneText(PaperWith(""), "paper.toml")).empty());

  const std::string uniformText = PaperWith("[repose.size]\ndistribution = \"uniform\"\nmin = 0.8\nmax = 1.2\n");
  const auto uniform = levels(ParseSceneText(uniformText, "u.toml"));
  REQUIRE(uniform.size() == 2);
  CHECK(uniform.at("size1") == std::vector<std::string>{"repose.size.classes=1"});
  const SceneFile half = ParseSceneText(uniformText, "u.toml", uniform.at("spread0.5"));
  CHECK(half.repose->size.min == Approx(0.9));
  CHECK(half.repose->size.max == Approx(1.1));

  const auto lognormal = levels(ParseSceneText(PaperWith(cLognormal), "l.toml"));
  CHECK(ParseSceneText(PaperWith(cLognormal), "l.toml", lognormal.at("spread0.5")).repose->size.spread == Approx(0.05));

  // Sieve: the mass median lies in the 5.6-8.0 mm class (0.3 below it), which the variant keeps alone.
  const auto sieve = levels(ParseSceneText(PaperWith(cSieve), "s.toml"));
  REQUIRE(sieve.size() == 1);
  const SceneFile one = ParseSceneText(PaperWith(cSieve), "s.toml", sieve.at("size1"));
  CHECK(one.repose->size.sieveMm == std::vector<double>{5.6, 8.0});
  CHECK(GrainSizeClasses(*one.repose).classes.size() == 1);
}
