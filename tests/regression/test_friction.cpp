/// Sliding friction (Mindlin spring with the Coulomb limit), rolling friction off:
///  - a sphere launched sliding without spin on a plane ends rolling at v0 / (1 + I/(m a^2)),
///    which is 5/7 v0 for a = R;
///  - an oblique impact that slides throughout rebounds with the rigid-body tangential speed and
///    spin v_t' = v_t - mu (1+e) v_n, omega' = 5/2 mu (1+e) v_n / R;
///  - in a busy poured scene, |F_t| <= mu_s |F_n + F_nd| on every contact at every step.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

namespace {

constexpr double cGravity = 9.81;

}  // namespace

TEST_CASE("A sphere launched sliding on a plane ends rolling at 5/7 of its speed",
          "[regression][contact][friction]") {
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038;
  const double m = SphereMass(p.density, r);
  const double inertia = SphereInertia(m, r);
  const double mu = 0.3;
  const double v0 = 0.5;
  // Start at the static overlap, so the sphere begins in vertical equilibrium.
  const double staticOverlap = StaticOverlap(m * cGravity, EffectiveYoungsModulus(p, p), r);
  // e = 0.5: its tangential damping lets the stick oscillation at the onset of rolling die out.
  SceneDesc scene = SphereAbovePlane(grain, grain, r, r - staticOverlap, {v0, 0.0, 0.0}, {},
                                     ContactLaw{0.5, mu, 0.0}, {0.0, -cGravity, 0.0}, 0.0);
  OwnedWorld world(scene);
  const double dt = world->Dt();

  // Exact theory with the lever arm of the static contact, and the a = R value 5/7.
  const double leverArm = ContactLeverArm(r, staticOverlap);
  const double ratioExact = SlideToRollSpeedRatio(m, inertia, leverArm);
  const double slideTime = SlideDuration(v0, ratioExact, mu, cGravity);
  const double settle = 0.02;    // after rolling starts, for the stick oscillation to decay
  const double average = 0.01;   // then average the speed over this window
  const auto steps = std::int64_t((slideTime + settle + average) / dt) + 1;

  double prevSlip = v0;
  double prevTime = 0.0;
  double rollStart = -1.0;
  double sumSpeed = 0.0, sumSlip = 0.0, sumOverlap = 0.0;
  int samples = 0;
  for (std::int64_t i = 0; i < steps; ++i) {
    REQUIRE(world->Step(1).Ok());
    const BodyState b = world->Body(0);
    const double t = world->Time();
    const double overlap = r - b.position.y;
    // Velocity of the contact point (0, -a, 0) from the centre: v + omega x r_c, x component.
    const double slip = b.velocity.x + b.angularVelocity.z * ContactLeverArm(r, overlap);
    if (rollStart < 0.0 && slip <= 0.0) {
      rollStart = prevTime + (t - prevTime) * prevSlip / (prevSlip - slip);
    }
    if (t > slideTime + settle) {
      sumSpeed += b.velocity.x;
      sumSlip += slip;
      sumOverlap += overlap;
      ++samples;
    }
    prevSlip = slip;
    prevTime = t;
  }
  REQUIRE(rollStart > 0.0);
  REQUIRE(samples > 0);
  const double ratio = sumSpeed / samples / v0;
  const double meanOverlap = sumOverlap / samples;
  const double errExact = RelError(ratio, ratioExact);
  const double err57 = RelError(ratio, 5.0 / 7.0);
  const double errTime = RelError(rollStart, slideTime);
  const double slipRel = std::fabs(sumSlip / samples) / (ratio * v0);
  std::printf(
      "MEASURED: slide-to-roll: v_f/v0 %.6f (exact %.6f with a = R - delta/2, err %.3e; 5/7 err "
      "%.3e), rolling from t = %.5f s (theory %.5f, err %.3e), residual slip %.2e of v_f, "
      "static overlap %.3e m (theory %.3e)\n",
      ratio, ratioExact, errExact, err57, rollStart, slideTime, errTime, slipRel, meanOverlap,
      staticOverlap);
  std::fflush(stdout);

  CHECK(errExact < 0.01);
  CHECK(err57 < 0.01);
  // Friction decelerates at mu g while it slides: the slide lasts (v0 - v_f) / (mu g).
  CHECK(errTime < 0.01);
  // Rolling without slip once it rolls.
  CHECK(slipRel < 0.01);
  // It stays on the plane at the static overlap (vertical equilibrium undisturbed by friction).
  CHECK(RelError(meanOverlap, staticOverlap) < 0.01);
}

TEST_CASE("An oblique impact that slides throughout rebounds with the rigid-body spin",
          "[regression][contact][friction][wall]") {
  struct Case {
    const char* label;
    MaterialDesc material;
    double radius, vn, vt;
  };
  const Case c = GENERATE(Case{"grain R3.8mm v_n 0.5 v_t 2", SoftGrain(), 0.0038, 0.5, 2.0},
                          Case{"steel R5mm v_n 1 v_t 4", Steel(), 0.005, 1.0, 4.0});
  // e = 0.9: the unclamped normal force turns attractive near the end of a damped contact, and the
  // Coulomb limit uses its magnitude, so the tangential impulse exceeds mu x the normal impulse by
  // the attractive part. That excess is 0.2% at e = 0.9 (6.7% at e = 0.5; a 1-D integration of
  // the normal law), well inside the criterion. The rigid-body spin uses R; the contact's lever
  // arm R - delta/2 lowers it by about 0.4 delta_max / R (0.44% for the grain, 0.1% for steel).
  const double e = 0.9;
  const double mu = 0.3;
  REQUIRE(ObliqueImpactSlidesThroughout(c.vt, c.vn, mu, e));
  const MaterialProps p = Props(c.material);
  const double m = SphereMass(p.density, c.radius);
  const HertzImpact elastic{m, c.radius, EffectiveYoungsModulus(p, p), c.vn};
  const double dt = ContactDuration(elastic) / 200.0;
  const double gap = 10.0 * dt * c.vn;
  SceneDesc scene = SphereAbovePlane(c.material, c.material, c.radius, c.radius + gap,
                                     {c.vt, -c.vn, 0.0}, {}, ContactLaw{e, mu, 0.0},
                                     {0.0, 0.0, 0.0}, dt);
  OwnedWorld world(scene);
  const ImpactMeasurement meas = MeasureImpact(*world, SpherePlaneOverlap(c.radius), 4000);
  REQUIRE(meas.ok);
  REQUIRE(meas.ended);

  const ObliqueRebound theory = RigidObliqueRebound(c.vt, c.vn, mu, e, c.radius);
  const BodyState& b = meas.body0;
  // Moving +x over a floor with normal +y, friction acts in -x at (0, -a, 0): omega_z < 0.
  const double spin = -b.angularVelocity.z;
  const double errVt = RelError(b.velocity.x, theory.tangentialSpeed);
  const double errSpin = RelError(spin, theory.spin);
  const double errVn = RelError(b.velocity.y / c.vn, e);
  std::printf(
      "MEASURED: oblique impact %s e=%.1f mu=%.1f: v_t' %.6f m/s (rigid %.6f, err %.3e), "
      "omega' %.4f rad/s (rigid %.4f, err %.3e), v_n'/v_n %.6f (err %.3e)\n",
      c.label, e, mu, b.velocity.x, theory.tangentialSpeed, errVt, spin, theory.spin, errSpin,
      b.velocity.y / c.vn, errVn);
  std::fflush(stdout);

  INFO(c.label);
  CHECK(errVt < 0.02);
  CHECK(errSpin < 0.02);
  CHECK(errVn < 0.01);
  // The impact is in the x-y plane: no spin about other axes, no sideways motion.
  CHECK(std::fabs(b.angularVelocity.x) < 1e-9 * theory.spin);
  CHECK(std::fabs(b.angularVelocity.y) < 1e-9 * theory.spin);
  CHECK(std::fabs(b.velocity.z) < 1e-12);
}

TEST_CASE("The tangential force never exceeds mu_s times the normal force in a busy scene",
          "[regression][contact][friction][coulomb]") {
  const double muGrain = 0.5;
  const double muWall = 0.3;
  SceneDesc scene = PouredBox(300, 0x5EEDull, ContactLaw{0.3, muGrain, 0.0},
                              ContactLaw{0.5, muWall, 0.0});
  scene.recordContacts = true;
  OwnedWorld world(scene);
  // About 0.12 s: the grains hit the floor and each other, slide, stick and start to pile up.
  const std::int64_t steps = std::int64_t(0.12 / world->Dt());

  std::vector<ContactRecord> records(4096);
  std::int64_t checked = 0, violations = 0, wrongMu = 0, atLimit = 0, sticking = 0;
  std::int64_t wallContacts = 0, pairContacts = 0;
  double worst = 0.0;  // max |F_t| / (mu |F_n + F_nd|)
  for (std::int64_t s = 0; s < steps; ++s) {
    const StepStatus status = world->Step(1);
    INFO("step " << s << ": " << Describe(status));
    REQUIRE(status.Ok());
    std::int64_t n = world->Contacts(records.data(), std::int64_t(records.size()));
    if (n > std::int64_t(records.size())) {
      records.resize(std::size_t(n) * 2);
      n = world->Contacts(records.data(), std::int64_t(records.size()));
    }
    for (std::int64_t i = 0; i < n; ++i) {
      const ContactRecord& c = records[std::size_t(i)];
      const bool wall = c.bodyB < 0;
      (wall ? wallContacts : pairContacts)++;
      if (c.staticFriction != (wall ? muWall : muGrain)) ++wrongMu;
      const double limit = c.staticFriction * c.normalForce;
      if (c.tangentialForce > limit * (1.0 + 1e-9)) ++violations;
      if (limit > 0.0) {
        worst = std::max(worst, c.tangentialForce / limit);
        if (c.tangentialForce >= limit * (1.0 - 1e-9)) ++atLimit;
        if (c.tangentialForce > 0.0 && c.tangentialForce < 0.9 * limit) ++sticking;
      }
      ++checked;
    }
  }
  std::printf(
      "MEASURED: coulomb limit: %lld contact-steps checked (%lld sphere-sphere, %lld wall), "
      "%lld at the limit, %lld sticking, max |F_t|/(mu_s |F_n+F_nd|) = %.17g, violations %lld\n",
      (long long)checked, (long long)pairContacts, (long long)wallContacts, (long long)atLimit,
      (long long)sticking, worst, (long long)violations);
  std::fflush(stdout);

  CHECK(violations == 0);
  CHECK(wrongMu == 0);
  CHECK(worst <= 1.0 + 1e-9);
  // The scene must really test the limit: many contacts slide, many stick, both kinds occur.
  CHECK(atLimit > 1000);
  CHECK(sticking > 1000);
  CHECK(pairContacts > 10000);
  CHECK(wallContacts > 1000);
}

TEST_CASE("Sliding friction opposes the slip at every step of a damped oblique impact",
          "[regression][contact][friction][wall]") {
  // Coulomb friction does negative work: while the contact point slides in +x, the tangential
  // force on the sphere must point in -x at every step, so v_x never grows. (The previous test
  // checks the net impulse at e = 0.9 only; this one checks the sign step by step for strong
  // damping too, where the damping part of F_t can exceed the Coulomb limit.)
  const double e = GENERATE(0.1, 0.5, 0.9);
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038, vn = 0.5, vt = 2.0, mu = 0.3;
  REQUIRE(ObliqueImpactSlidesThroughout(vt, vn, mu, e));
  const double m = SphereMass(p.density, r);
  const HertzImpact elastic{m, r, EffectiveYoungsModulus(p, p), vn};
  const double dt = ContactDuration(elastic) / 200.0;
  SceneDesc scene = SphereAbovePlane(grain, grain, r, r + 10.0 * dt * vn, {vt, -vn, 0.0}, {},
                                     ContactLaw{e, mu, 0.0}, {0.0, 0.0, 0.0}, dt);
  OwnedWorld world(scene);

  double prevVx = vt;
  int contactSteps = 0, forwardSteps = 0, backwardSlip = 0;
  double forwardImpulse = 0.0;  // m x the sum of the v_x increases
  bool touched = false;
  for (int i = 0; i < 4000; ++i) {
    REQUIRE(world->Step(1).Ok());
    const BodyState b = world->Body(0);
    const double overlap = r - b.position.y;
    const double slip = b.velocity.x + b.angularVelocity.z * ContactLeverArm(r, overlap);
    if (overlap > 0.0) {
      touched = true;
      ++contactSteps;
      if (slip <= 0.0) ++backwardSlip;
    }
    if (b.velocity.x > prevVx) {
      ++forwardSteps;
      forwardImpulse += m * (b.velocity.x - prevVx);
    }
    prevVx = b.velocity.x;
    if (touched && overlap < -0.1 * r) break;
  }
  REQUIRE(touched);
  const double netImpulse = m * (vt - prevVx);
  std::printf(
      "MEASURED: friction sign e=%.1f: %d of %d contact steps pushed the sphere along its slip "
      "(forward impulse %.3e = %.1f%% of the net tangential impulse %.3e); v_t' %.6f m/s\n",
      e, forwardSteps, contactSteps, forwardImpulse, 100.0 * forwardImpulse / netImpulse,
      netImpulse, prevVx);
  std::fflush(stdout);

  INFO("e = " << e);
  CHECK(backwardSlip == 0);  // it really slid the whole time
  CHECK(forwardSteps == 0);
}
