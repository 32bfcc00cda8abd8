// fuzz_checkpoint: any bytes as a checkpoint file of a small scene, through the reader a resumed
// `repose run` uses (Checkpoint::Load, the same checks as Checkpoint::Read).
//
// The scene: two grains over a floor and one two-sphere grain, made once. Each input is copied
// into the checkpoint's buffer (inputs longer than the buffer count as too long) and loaded.
// Checked: the reader either refuses it with InputError and a one-line message naming the file,
// leaving the world as it was (the state hash unchanged), or takes it, and then the world steps on
// without a crash (only a real checkpoint gets past the checksum: the corpus holds one, made by
// the harness itself when DEM_FUZZ_WRITE_SEED names a path).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "common/input_error.h"
#include "dem/capacity.h"
#include "dem/world.h"
#include "fuzz_support.h"
#include "run/checkpoint.h"
#include "run/owned_world.h"
#include "scene/scene_file.h"

namespace {

constexpr const char* cTarget = "fuzz_checkpoint";
constexpr const char* cScene = R"(
[simulation]
duration = 0.01
threads = 1

[materials.grain]
shear_modulus = 3.0e7
poisson = 0.31
density = 1180.0

[[interactions]]
materials = ["grain", "grain"]
restitution = 0.1
static_friction = 0.2
rolling_friction = 0.01

[[bodies]]
material = "grain"
radius = 0.004
position = [0.0, 0.005, 0.0]

[[bodies]]
material = "grain"
radius = 0.004
position = [0.0, 0.0135, 0.0]

[[bodies]]
material = "grain"
spheres = [[-0.002, 0.0, 0.0, 0.004], [0.002, 0.0, 0.0, 0.004]]
position = [0.01, 0.005, 0.0]

[[walls]]
type = "plane"
material = "grain"
normal = [0.0, 1.0, 0.0]
)";

struct Fixture {
  repose::SceneFile file = repose::ParseSceneText(cScene, "fuzz_checkpoint.toml");
  repose::WorldPtr world = repose::CreateWorld(file.scene, dem::CapacityForScene(file.scene));
  repose::Checkpoint checkpoint{*world, file.checkpointToml};
};

Fixture& Shared() {
  static Fixture f = [] {
    Fixture made;
    if (!made.world->Step(20).Ok()) std::abort();
    return made;
  }();
  return f;
}

std::uint64_t Hash(const dem::World& world) {
  std::uint64_t h = world.StepCount();
  for (std::int64_t b = 0; b < world.BodyCount(); ++b) {
    const dem::BodyState s = world.Body(b);
    const double v[] = {s.position.x, s.position.y, s.position.z, s.velocity.x, s.velocity.y, s.velocity.z};
    h = repose::Fnv1a64(v, sizeof v, h);
  }
  return h;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  Fixture& f = Shared();
  // DEM_FUZZ_WRITE_SEED=DIR: write a real checkpoint of the scene as DIR/checkpoint.bin (the seed).
  if (const char* dir = std::getenv("DEM_FUZZ_WRITE_SEED")) f.checkpoint.Write(dir, *f.world, repose::RunLoopState{});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& f = Shared();
  std::vector<std::byte>& buffer = f.checkpoint.Buffer();
  const std::size_t copied = std::min(size, buffer.size());
  std::memcpy(buffer.data(), data, copied);
  const std::uint64_t before = Hash(*f.world);
  try {
    f.checkpoint.Load(size, "checkpoint.bin", *f.world);
  } catch (const repose::InputError& error) {
    const std::string what = error.what();
    FUZZ_CHECK(cTarget, what.rfind("checkpoint.bin: ", 0) == 0, "message does not name the file: %s", what.c_str());
    FUZZ_CHECK(cTarget, what.find('\n') == std::string::npos, "message of more than one line: %s", what.c_str());
    FUZZ_CHECK(cTarget, Hash(*f.world) == before, "a refused checkpoint changed the world (%s)", what.c_str());
    return 0;
  }
  // Taken: a real checkpoint; the world steps on.
  f.world->Step(5);
  return 0;
}
