// One hash of the state after a fixed run, the same constant for every build: scalar, AVX2 and
// AVX-512 kernels, gcc and clang. A change of physics changes it on purpose (update the constant
// and say why in the commit); a build that disagrees with the others is a bug.
#include <cstdio>

#include <catch2/catch.hpp>

#include "dem/physics_version.h"
#include "support/scenes.h"

using namespace dem;

namespace {

std::uint64_t HashAfter(SceneDesc scene, int steps, int threads = 1) {
  scene.threads = threads;
  test::OwnedWorld world(scene);
  REQUIRE(world->Threads() == threads);
  REQUIRE(world->Step(steps).Ok());
  return test::StateHash(*world);
}

}  // namespace

TEST_CASE("golden state hash: spheres", "[determinism]") {
  const std::uint64_t hash = HashAfter(test::MiniRepose(false), 4000);
  std::printf("MEASURED: golden hash spheres %016llx (%s)\n", static_cast<unsigned long long>(hash), BuildConfigString());
  CHECK(hash == 0xcdf082ffe1a3bb2aull);
}

TEST_CASE("golden state hash: clumps", "[determinism]") {
  const std::uint64_t hash = HashAfter(test::MiniRepose(true), 4000);
  std::printf("MEASURED: golden hash clumps %016llx (%s)\n", static_cast<unsigned long long>(hash), BuildConfigString());
  // The clump rotation's sine and cosine are a series of + and * (step/small_angle.h), not libm:
  // the same rotation to well below an ulp, and independent of the machine's libm.
  CHECK(hash == 0x734d8047f27b5f60ull);
}

TEST_CASE("golden state hash: long grains", "[determinism]") {
  // Grains whose two spheres lie in different cells, so a body's spheres lie apart in the store.
  const std::uint64_t hash = HashAfter(test::LongGrainRepose(), 4000);
  std::printf("MEASURED: golden hash long grains %016llx (%s)\n", static_cast<unsigned long long>(hash), BuildConfigString());
  CHECK(hash == 0x3a95c322d76e9b25ull);
}

TEST_CASE("the golden hashes belong to physics version 1", "[determinism]") {
  // Re-blessing a hash above is a new physics version: bump dem::cPhysicsVersion with it, so that
  // no batch reuses a finished run of the old physics (batch/finished_runs.h), and this number.
  CHECK(cPhysicsVersion == 1);
}

TEST_CASE("one thread and two threads give the same bits", "[determinism]") {
  // Alike spheres; clumps (not alike); clumps with the body lever, the other normal forces, the
  // end-of-step damper and recorded contacts; the float law (whose crossing pairs stay on one thread); clumps under
  // LIGGGHTS's rolling model; long grains (a body's spheres apart in the store).
  enum Variant { kSpheres, kClumps, kBodyLeverRecorded, kFloat, kRelativeSpin, kLongGrains };
  for (Variant variant : {kSpheres, kClumps, kBodyLeverRecorded, kFloat, kRelativeSpin, kLongGrains}) {
    INFO("variant " << variant);
    const bool clumps = variant == kClumps || variant == kBodyLeverRecorded || variant == kRelativeSpin;
    SceneDesc one = variant == kLongGrains ? test::LongGrainRepose() : test::MiniRepose(clumps);
    if (variant == kBodyLeverRecorded) {
      one.rollingLever = ERollingLever::Body, one.recordContacts = true;
      one.rollingNormalForce = ENormalForce::Total, one.coulombNormalForce = ENormalForce::Elastic;
      one.dampingStep = EDampingStep::EndOfStep;
    }
    if (variant == kFloat) one.precision = EPrecision::Float;
    if (variant == kRelativeSpin) one.rollingModel = ERollingModel::RelativeSpin;
    SceneDesc two = one;
    one.threads = 1;
    two.threads = 2;
    test::OwnedWorld a(one), b(two);
    REQUIRE(b->Threads() == 2);
    // Short: on a loaded machine every barrier of the two-thread world waits for a reschedule.
    for (int k = 0; k < 10; ++k) {
      REQUIRE(a->Step(60).Ok());
      REQUIRE(b->Step(60).Ok());
      REQUIRE(test::StateHash(*a) == test::StateHash(*b));
    }
    CHECK(a->NeighbourRebuilds() > 1);  // the partition was redone at least once
  }
}
