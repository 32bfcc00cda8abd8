// fuzz_guards: scenes of a few bodies over a floor, from the corners of the stability map
// (docs/stability.md), through every guard a user's run meets, and whether one of them stops each
// run that goes wrong.
//
// The bytes decode (fuzz_support.h's ByteReader) into a scene file: a grain material with
// G 1e5-1e11 Pa, nu 0-0.49, rho 300-20000 kg/m^3, a floor material likewise, e 0.01-1 and friction
// for both pairs; 1-6 bodies (spheres of 1-10 x a base radius of 0.1-10 mm, or two-sphere grains of
// such spheres 0-2 R apart) stacked in a column over the floor, each a few steps of travel above the
// one below (or sunk into it), moving at up to 0.01-50 m/s with spin; a step of 0.05-1.5 Rayleigh
// steps (as a fraction or as an explicit dt), double or float, gravity or none, optionally a
// ceiling coming down at up to 5 m/s with as much again along the floor (a closing wall that
// squeezes the column and throws what it hits), and optionally the floor rising at up to 2 m/s,
// sliding likewise (a wall that throws grains up). The run is cSteps steps.
//
// The guards, in the order a run meets them: the scene file's checks (ParseSceneText: the Rayleigh
// step, initial overlaps), the setup checks (CheckContacts: steps per contact, contact depth), the
// kernel's own stops (StepStatus) and the run loop's watchdog at its cadence (every cWatchdogEvery
// steps and at the end, as run_scene.cpp). A refusal or a stop ends the input.
//
// Checked (the guards' property, docs/stability.md): a run no guard stops keeps every state finite and within the
// energy bound, both evaluated at *every* step (Watchdog::StateFinite, Watchdog::CheckEnergy),
// not only where the watchdog looks. A violation names the step and the decoded scene. With a
// moving wall the energy bound (which counts the walls' work as the kernel sums it,
// World::WallWork) is not asserted: fuzzing finds columns squeezed to a quarter of a radius at
// half a Rayleigh step that make energy between the watchdog's checks, which no guard stops yet
// (docs/stability.md, "What stays open"); the finite-state check holds for them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>

#include "common/input_error.h"
#include "dem/capacity.h"
#include "dem/world.h"
#include "fuzz_support.h"
#include "run/owned_world.h"
#include "run/setup_checks.h"
#include "run/watchdog.h"
#include "scene/scene_file.h"

namespace {

constexpr const char* cTarget = "fuzz_guards";
constexpr std::int64_t cSteps = 1000;  // five of the watchdog's checks
const bool cVerbose = std::getenv("DEM_FUZZ_VERBOSE") != nullptr;

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string Vector(double x, double y, double z) { return "[" + Number(x) + ", " + Number(y) + ", " + Number(z) + "]"; }

/// One sphere of a clump, [x, y, z, r].
std::string ClumpSphere(double x, double r) { return "[" + Number(x) + ", 0.0, 0.0, " + Number(r) + "]"; }

/// A material table from three bytes' worth of choices.
std::string MaterialText(const char* name, dem::fuzz::ByteReader& in, double& shear, double& poisson, double& density) {
  shear = in.Log16(1.0e5, 1.0e11);
  poisson = 0.49 * in.Unit8();
  density = in.Log8(300.0, 20000.0);
  return std::string("[materials.") + name + "]\nshear_modulus = " + Number(shear) + "\npoisson = " + Number(poisson) +
         "\ndensity = " + Number(density) + "\n\n";
}

std::string InteractionText(const char* a, const char* b, dem::fuzz::ByteReader& in) {
  const std::uint8_t e = in.U8();
  const double restitution = e == 255 ? 1.0 : 0.01 + 0.99 * e / 255.0;
  const double friction = 1.0 * in.Unit8();
  const std::uint8_t r = in.U8();
  const double rolling = r < 128 ? 0.0 : 0.2 * (r - 128) / 127.0;
  return std::string("[[interactions]]\nmaterials = [\"") + a + "\", \"" + b + "\"]\nrestitution = " + Number(restitution) +
         "\nstatic_friction = " + Number(friction) + "\nrolling_friction = " + Number(rolling) + "\n\n";
}

/// Rayleigh step of a sphere (docs/design.md section 2), to place bodies a few steps of travel apart.
double RayleighStep(double radius, double shear, double poisson, double density) {
  return std::numbers::pi * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

/// The scene file the bytes decode to.
std::string Decode(dem::fuzz::ByteReader& in) {
  double gGrain, nuGrain, rhoGrain, gFloor, nuFloor, rhoFloor;
  std::string materials = MaterialText("grain", in, gGrain, nuGrain, rhoGrain);
  materials += MaterialText("floor", in, gFloor, nuFloor, rhoFloor);
  std::string interactions = InteractionText("grain", "grain", in) + InteractionText("grain", "floor", in);

  const double base = in.Log8(1.0e-4, 1.0e-2);  // m
  const double speed = in.Log8(1.0e-2, 50.0);   // m/s
  const double fraction = in.Log8(0.05, 1.5);
  const std::uint8_t flags = in.U8();
  const bool explicitDt = (flags & 1u) != 0, useFloat = (flags & 2u) != 0, gravity = (flags & 4u) == 0;
  const bool ceiling = (flags & 8u) != 0, allowOverlap = (flags & 16u) != 0, risingFloor = (flags & 32u) != 0;

  const int bodies = 1 + in.Below(6);
  double smallest = INFINITY;
  struct Spec {
    double r, d, gap, vx, vy, vz, wx, wy, wz;
  };
  Spec specs[6];
  for (int k = 0; k < bodies; ++k) {
    Spec& s = specs[k];
    s.r = base * in.Log8(1.0, 10.0);
    s.d = in.Bit() ? 2.0 * s.r * in.Unit8() : 0.0;  // a two-sphere grain, or a sphere
    s.gap = in.Unit8();                              // decoded into metres below, once dt is known
    s.vx = speed * in.Signed8(), s.vy = -speed * in.Unit8(), s.vz = speed * in.Signed8();
    const double spin = speed / s.r * in.Signed8();
    s.wx = spin * in.Signed8(), s.wy = spin * in.Signed8(), s.wz = spin * in.Signed8();
    smallest = std::min(smallest, s.r);
  }
  const double dt = fraction * RayleighStep(smallest, gGrain, nuGrain, rhoGrain);

  std::string text = "[simulation]\nduration = " + Number(static_cast<double>(cSteps) * dt) + "\nthreads = 1\n";
  text += explicitDt ? "dt = " + Number(dt) + "\n" : "dt_rayleigh_fraction = " + Number(fraction) + "\n";
  text += std::string("precision = \"") + (useFloat ? "float" : "double") + "\"\n";
  text += std::string("gravity = ") + (gravity ? "[0.0, -9.81, 0.0]" : "[0.0, 0.0, 0.0]") + "\n";
  if (allowOverlap) text += "allow_initial_overlap = true\n";
  text += "\n" + materials + interactions;

  // A column: each body a gap above the top of the one below, the gap from 1 to 300 steps of
  // travel at the scene's speed (byte 0 to 223), or sunk up to 0.3 R into it (224 to 255).
  double top = 0.0;
  for (int k = 0; k < bodies; ++k) {
    const Spec& s = specs[k];
    const double g = s.gap * 255.0;
    const double gap = g < 224.0 ? speed * dt * std::pow(300.0, g / 223.0) : -0.3 * s.r * (g - 223.0) / 32.0;
    const double y = top + gap + s.r;
    text += "[[bodies]]\nmaterial = \"grain\"\nposition = " + Vector(0.0, y, 0.0) + "\n";
    if (s.d > 0.0) {
      text += "spheres = [" + ClumpSphere(-0.5 * s.d, s.r) + ", " + ClumpSphere(0.5 * s.d, s.r) + "]\n";
    } else {
      text += "radius = " + Number(s.r) + "\n";
    }
    text += "velocity = " + Vector(s.vx, s.vy, s.vz) + "\nangular_velocity = " + Vector(s.wx, s.wy, s.wz) + "\n\n";
    top = y + s.r;
  }
  text += "[[walls]]\ntype = \"plane\"\nmaterial = \"floor\"\nnormal = [0.0, 1.0, 0.0]\n";
  if (risingFloor) {
    const double wallSpeed = in.Log8(1.0e-2, 2.0), slide = wallSpeed * in.Signed8();
    text += "motion = { start = " + Number(dt * in.Below(100)) + ", velocity = " + Vector(slide, wallSpeed, 0.0) + " }\n";
  }
  text += "\n";
  if (ceiling) {
    const double wallSpeed = in.Log8(1.0e-2, 5.0), slide = wallSpeed * in.Signed8();
    text += "[[walls]]\ntype = \"plane\"\nmaterial = \"floor\"\npoint = " + Vector(0.0, top + speed * dt * 10.0, 0.0) +
            "\nnormal = [0.0, -1.0, 0.0]\nmotion = { start = 0.0, velocity = " + Vector(slide, -wallSpeed, 0.0) + " }\n";
  }
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dem::fuzz::ByteReader in(data, size);
  const std::string text = Decode(in);
  if (cVerbose) std::fprintf(stderr, "%s", text.c_str());

  // The guards before the first step: a refusal is a guard doing its job.
  repose::SceneFile file;
  repose::WorldPtr world;
  try {
    file = repose::ParseSceneText(text, "fuzz_guards.toml");
    repose::CheckContacts(file.scene);
    world = repose::CreateWorld(file.scene, dem::CapacityForScene(file.scene));
  } catch (const repose::InputError&) {
    return 0;
  }

  repose::Watchdog watchdog(file.scene, *world);
  const bool wallMoves = std::any_of(file.scene.walls.begin(), file.scene.walls.end(), [](const dem::WallDesc& w) { return w.moving; });
  std::optional<std::string> missed;  // the first bad state no guard has stopped yet
  for (std::int64_t done = 1; done <= cSteps; ++done) {
    if (!world->Step(1).Ok()) return 0;  // the kernel stopped it (left the domain, a capacity)
    if (!missed) {
      if (!repose::Watchdog::StateFinite(*world)) {
        missed = "a non-finite state at step " + std::to_string(done);
      } else if (!wallMoves) {
        if (const std::optional<repose::WatchdogFailure> energy = watchdog.CheckEnergy(*world, done)) missed = energy->text;
      }
    }
    if (done == watchdog.NextCheck() || done == cSteps) {
      if (watchdog.Check(*world, done)) return 0;  // the run loop's watchdog stopped it
    }
  }
  if (missed && !cVerbose) std::fprintf(stderr, "%s", text.c_str());
  FUZZ_CHECK(cTarget, !missed, "no guard stopped the run: %s", missed ? missed->c_str() : "");
  return 0;
}
