/// The [model] choices against their own formulas.
/// - LIGGGHTS's rolling model (model.rolling = "liggghts_cdt", ERollingModel::RelativeSpin):
///   between two spheres M = mu_r F_n R* w_hat, w the spin of i relative to j, less its part along
///   the normal; i takes -M, j +M. Two equal spheres pressed together and turning like gears
///   (omega_j = -omega_i across the normal, so their contact points move together and no
///   tangential force arises), with a spin about the normal as well, which the model ignores.
/// - model.rolling_normal_force = "total": the same torque from |F_n + F_nd| of an approaching pair.
/// - model.coulomb_normal_force = "elastic": a sliding contact's |F_t| = mu_s F_n, not mu_s |F_n + F_nd|.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

TEST_CASE("LIGGGHTS's rolling model turns two spheres by mu_r F_n R* along their relative spin, less torsion",
          "[regression][contact][rolling]") {
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038, overlap = 1.0e-5, muR = 0.05;
  const double dt = 1.0e-7;  // short: the overlap hardly changes in the one step measured
  SceneDesc scene = TwoSpheresHeadOn(grain, r, r, 0.0, -overlap, ContactLaw{0.5, 0.5, muR}, dt);
  // Spins: about z opposite (gears), about the normal x on i only.
  scene.bodies[0].angularVelocity = {2.0, 0.0, 5.0};
  scene.bodies[1].angularVelocity = {0.0, 0.0, -5.0};
  scene.rollingModel = ERollingModel::RelativeSpin;
  OwnedWorld world(scene);
  REQUIRE(world->Step(1).Ok());

  // Velocity Verlet: omega(dt) = omega(0) + dt (M(0) + M(dt)) / (2 I), and M barely moves in one step.
  const double fn = HertzConstant(EffectiveYoungsModulus(p, p), EffectiveRadius(r, r)) * std::pow(overlap, 1.5);
  const double w[3] = {2.0, 0.0, 10.0};  // omega_i - omega_j
  const double size = muR * fn * EffectiveRadius(r, r) / std::sqrt(w[0] * w[0] + w[2] * w[2]);
  const double inertia = SphereInertia(SphereMass(grain.density, r), r);
  const double expected = -dt * size * w[2] / inertia;  // the z part; the x part (along n) is removed
  const Vec3 wi = world->Body(0).angularVelocity, wj = world->Body(1).angularVelocity;
  CHECK(RelError(wi.z - 5.0, expected) < 1e-3);
  CHECK(RelError(wj.z + 5.0, -expected) < 1e-3);
  CHECK(std::fabs(wi.x - 2.0) < 1e-9 * std::fabs(expected));  // no torsion torque
  CHECK(std::fabs(wj.x) < 1e-9 * std::fabs(expected));
  CHECK(std::fabs(wi.y) < 1e-9 * std::fabs(expected));

  // EDEM's model on the same scene turns each sphere against its own spin instead, torsion and all.
  scene.rollingModel = ERollingModel::OwnSpin;
  OwnedWorld edem(scene);
  REQUIRE(edem->Step(1).Ok());
  CHECK(edem->Body(0).angularVelocity.x < 2.0);
}

namespace {

/// The one contact of a two-sphere world (recordContacts on).
ContactRecord OnlyContact(const World& world) {
  std::vector<ContactRecord> records(4);
  REQUIRE(world.Contacts(records.data(), 4) == 1);
  return records[0];
}

}  // namespace

TEST_CASE("rolling_normal_force = total takes the rolling torque from |F_n + F_nd|", "[regression][contact][rolling]") {
  const MaterialDesc grain = SoftGrain();
  const double r = 0.0038, overlap = 1.0e-5, muR = 0.05, dt = 1.0e-7;
  // Approaching at 0.2 m/s: the damping adds to the Hertz force.
  SceneDesc scene = TwoSpheresHeadOn(grain, r, r, 0.2, -overlap, ContactLaw{0.1, 0.5, muR}, dt);
  scene.bodies[0].angularVelocity = {0.0, 0.0, 5.0};
  scene.bodies[1].angularVelocity = {0.0, 0.0, -5.0};
  scene.rollingModel = ERollingModel::RelativeSpin;
  scene.recordContacts = true;
  const double inertia = SphereInertia(SphereMass(grain.density, r), r);
  const auto spinChange = [&](ENormalForce normal, double& outTotal, double& outElastic) {
    scene.rollingNormalForce = normal;
    OwnedWorld world(scene);
    const ContactRecord before = OnlyContact(*world);
    REQUIRE(world->Step(1).Ok());
    const ContactRecord after = OnlyContact(*world);
    outTotal = 0.5 * (before.normalForce + after.normalForce);
    const double k = HertzConstant(EffectiveYoungsModulus(Props(grain), Props(grain)), EffectiveRadius(r, r));
    outElastic = 0.5 * k * (std::pow(before.overlap, 1.5) + std::pow(after.overlap, 1.5));
    return world->Body(0).angularVelocity.z - 5.0;
  };
  double total = 0.0, elastic = 0.0;
  const double withTotal = spinChange(ENormalForce::Total, total, elastic);
  REQUIRE(total > 1.5 * elastic);  // the damping is a large part of the normal force here
  CHECK(RelError(withTotal, -dt * muR * total * EffectiveRadius(r, r) / inertia) < 1e-3);
  const double withElastic = spinChange(ENormalForce::Elastic, total, elastic);
  CHECK(RelError(withElastic, -dt * muR * elastic * EffectiveRadius(r, r) / inertia) < 1e-3);
}

TEST_CASE("coulomb_normal_force = elastic limits a sliding contact by mu_s F_n", "[regression][contact]") {
  const MaterialDesc grain = SoftGrain();
  const double r = 0.0038, overlap = 1.0e-5, muS = 0.1, dt = 1.0e-7;
  SceneDesc scene = TwoSpheresHeadOn(grain, r, r, 0.2, -overlap, ContactLaw{0.1, muS, 0.0}, dt);
  scene.bodies[0].velocity.y = 1.0;  // a fast tangential slip: the contact slides from the start
  scene.recordContacts = true;
  const double k = HertzConstant(EffectiveYoungsModulus(Props(grain), Props(grain)), EffectiveRadius(r, r));
  for (const ENormalForce normal : {ENormalForce::Total, ENormalForce::Elastic}) {
    scene.coulombNormalForce = normal;
    OwnedWorld world(scene);
    REQUIRE(world->Step(1).Ok());
    const ContactRecord c = OnlyContact(*world);
    const double elastic = k * std::pow(c.overlap, 1.5);
    REQUIRE(c.normalForce > 1.5 * elastic);
    const double limit = normal == ENormalForce::Total ? c.normalForce : elastic;
    CHECK(RelError(c.tangentialForce, muS * limit) < 1e-9);
  }
}
