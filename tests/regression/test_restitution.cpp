/// Damped normal impact: with the unclamped Hertz + nonlinear-damping normal force of docs/design.md
/// section 1, the rebound-to-impact speed ratio of a binary impact equals the restitution e at every
/// impact speed. Checked for e = 0.1, 0.5, 0.9 at impact speeds spanning 30x (0.1, 1, 3 m/s),
/// sphere-sphere and sphere-plane, within 1%.
///
/// The measured quantity is the relative normal velocity two steps after the overlap has become
/// negative (no gravity, so it is constant from then on), divided by the approach speed.
///
/// At the paper's step (0.25 T_R, 12 to 20 steps per contact here) the damper's choice matters
/// ([model] damping_step): the half-step velocity loses more than e says, the end-of-step velocity
/// rebounds at e. One impact there also depends on where in a step the contact begins, so those
/// cases average over 24 starting phases. A resting contact shows what the end-of-step form costs.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

namespace {

enum class EGeometry { SphereSphere, SpherePlane };

constexpr double cStepsPerContact = 200.0;  // dt = elastic t_c / 200
constexpr double cPaperStepFraction = 0.25;  // the paper's step: dt = 0.25 T_R (docs/design.md)
constexpr int cPhases = 24;                  // starting phases averaged at the paper's step

/// The rebound ratio of one impact of two equal spheres (or a sphere on a plane) at `speed` whose
/// surfaces start `gapSteps` steps of travel apart, at the paper's step.
double PaperStepRebound(bool pair, double e, double speed, double gapSteps, EDampingStep damping) {
  const MaterialDesc grain = SoftGrain();
  const double r = 0.0038;
  const ContactLaw law{e, 0.0, 0.0};
  SceneDesc scene = pair ? TwoSpheresHeadOn(grain, r, r, speed, 0.0, law, 0.0)
                         : SphereAbovePlane(grain, grain, r, r, {0.0, -speed, 0.0}, {}, law, {0.0, 0.0, 0.0}, 0.0);
  const double dt = cPaperStepFraction * RayleighTimeStep(scene);
  const double gap = gapSteps * dt * speed;
  scene = pair ? TwoSpheresHeadOn(grain, r, r, speed, gap, law, dt)
               : SphereAbovePlane(grain, grain, r, r + gap, {0.0, -speed, 0.0}, {}, law, {0.0, 0.0, 0.0}, dt);
  scene.dampingStep = damping;
  OwnedWorld world(scene);
  const ImpactMeasurement meas = MeasureImpact(*world, pair ? SphereSphereOverlap(r, r) : SpherePlaneOverlap(r), 4000);
  REQUIRE(meas.ok);
  REQUIRE(meas.ended);
  return (pair ? meas.body1.velocity.x - meas.body0.velocity.x : meas.body0.velocity.y) / speed;
}

}  // namespace

TEST_CASE("Damped binary impact rebounds at e times the impact speed",
          "[regression][contact][restitution]") {
  const EGeometry geometry = GENERATE(EGeometry::SphereSphere, EGeometry::SpherePlane);
  const double e = GENERATE(0.1, 0.5, 0.9);
  const double speed = GENERATE(0.1, 1.0, 3.0);

  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038;
  const double m = SphereMass(p.density, r);
  const bool pair = geometry == EGeometry::SphereSphere;
  const HertzImpact elastic{pair ? 0.5 * m : m, pair ? 0.5 * r : r, EffectiveYoungsModulus(p, p),
                            speed};
  const double dt = ContactDuration(elastic) / cStepsPerContact;
  const double gap = 10.0 * dt * speed;
  const ContactLaw law{e, 0.0, 0.0};

  SceneDesc scene = pair ? TwoSpheresHeadOn(grain, r, r, speed, gap, law, dt)
                         : SphereAbovePlane(grain, grain, r, r + gap, {0.0, -speed, 0.0}, {},
                                            law, {0.0, 0.0, 0.0}, dt);
  OwnedWorld world(scene);
  const ImpactMeasurement meas =
      MeasureImpact(*world, pair ? SphereSphereOverlap(r, r) : SpherePlaneOverlap(r),
                    std::int64_t(20 * cStepsPerContact));
  REQUIRE(meas.ok);
  REQUIRE(meas.started);
  REQUIRE(meas.ended);

  // Separation speed along the line of centres (x for the pair, y for the plane).
  const double rebound = pair ? meas.body1.velocity.x - meas.body0.velocity.x
                              : meas.body0.velocity.y;
  const double ratio = rebound / speed;
  const double err = RelError(ratio, e);
  std::printf("MEASURED: restitution %s e=%.1f v=%.1f m/s: rebound ratio %.6f (err %.3e)\n",
              pair ? "sphere-sphere" : "sphere-plane", e, speed, ratio, err);
  std::fflush(stdout);

  INFO((pair ? "sphere-sphere" : "sphere-plane") << " e = " << e << " v = " << speed
                                                 << " ratio = " << ratio);
  CHECK(err < 0.01);
  // A head-on impact has no tangential part: nothing may spin or move sideways.
  CHECK(std::fabs(meas.body0.angularVelocity.z) < 1e-9);
  CHECK(std::fabs(meas.body0.velocity.z) < 1e-12);
  if (pair) {
    // Equal masses and zero total momentum before: zero after (Newton's third law).
    CHECK(std::fabs(meas.body0.velocity.x + meas.body1.velocity.x) < 1e-9 * speed);
  }
}

TEST_CASE("At the paper's step the end-of-step damper rebounds at e, the half-step one below it",
          "[regression][contact][restitution]") {
  const EGeometry geometry = GENERATE(EGeometry::SphereSphere, EGeometry::SpherePlane);
  const double e = GENERATE(0.1, 0.5, 0.9);
  const double speed = GENERATE(0.1, 1.0, 3.0);
  const bool pair = geometry == EGeometry::SphereSphere;

  double halfStep = 0.0, endOfStep = 0.0;
  for (int k = 0; k < cPhases; ++k) {
    const double gapSteps = 2.0 + (k + 0.5) / cPhases;
    halfStep += PaperStepRebound(pair, e, speed, gapSteps, EDampingStep::HalfStep) / cPhases;
    endOfStep += PaperStepRebound(pair, e, speed, gapSteps, EDampingStep::EndOfStep) / cPhases;
  }
  const MaterialProps p = Props(SoftGrain());
  const double r = 0.0038, m = SphereMass(p.density, r);
  const HertzImpact elastic{pair ? 0.5 * m : m, pair ? 0.5 * r : r, EffectiveYoungsModulus(p, p), speed};
  SceneDesc probe = TwoSpheresHeadOn(SoftGrain(), r, r, speed, 0.0, ContactLaw{e, 0.0, 0.0}, 0.0);
  const double stepsPerContact = ContactDuration(elastic) / (cPaperStepFraction * RayleighTimeStep(probe));
  std::printf("MEASURED: paper's step (%.1f steps per elastic contact), %s e=%.1f v=%.1f m/s: rebound / e "
              "half_step %.4f, end_of_step %.4f\n",
              stepsPerContact, pair ? "sphere-sphere" : "sphere-plane", e, speed, halfStep / e, endOfStep / e);
  std::fflush(stdout);
  INFO((pair ? "sphere-sphere" : "sphere-plane") << " e = " << e << " v = " << speed);
  // What is left is second order in dt: 1.3% at the fewest steps per contact (3 m/s, two spheres).
  CHECK(RelError(endOfStep, e) < 0.015);
  // The shortfall the end-of-step form removes (docs/physics-verification.md): first order in dt,
  // largest for the most damped contacts.
  if (e == 0.1) CHECK(halfStep < 0.93 * e);
}

TEST_CASE("A resting contact under the end-of-step damper carries F_n / (1 + c dt / 2m)",
          "[regression][contact][restitution]") {
  // A sphere settles on a plane under gravity. At rest the half-step damper sees no velocity, so
  // the Hertz force carries the weight; the end-of-step damper, which sees only its own contact's
  // push, expects the sphere to lift off by dt F_n / 2m and damps that: the weight is carried by
  // F_n (1 - a / (1 + a)) = F_n / (1 + a), a = c dt / 2m, c = 2 sqrt(5/6) |beta| sqrt(S_n m).
  const EDampingStep damping = GENERATE(EDampingStep::HalfStep, EDampingStep::EndOfStep);
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038, e = 0.1, g = 9.81;
  const double m = SphereMass(p.density, r);
  SceneDesc scene = SphereAbovePlane(grain, grain, r, r, {}, {}, ContactLaw{e, 0.0, 0.0}, {0.0, -g, 0.0}, 0.0);
  const double dt = cPaperStepFraction * RayleighTimeStep(scene);
  scene.dt = dt;
  scene.dampingStep = damping;
  OwnedWorld world(scene);
  REQUIRE(world->Step(20000).Ok());
  REQUIRE(std::fabs(world->Body(0).velocity.y) < 1e-12);

  const double overlap = r - world->Body(0).position.y;
  const double eStar = EffectiveYoungsModulus(p, p);
  const double hertz = HertzConstant(eStar, r) * std::pow(overlap, 1.5);
  const double damper = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(DampingRatio(e)) *
                        std::sqrt(2.0 * eStar * std::sqrt(r * overlap) * m);
  const double a = damper * dt / (2.0 * m);
  const double expected = damping == EDampingStep::EndOfStep ? (1.0 + a) * m * g : m * g;
  std::printf("MEASURED: resting sphere, %s: F_n / mg = %.6f (1 + c dt/2m = %.6f)\n",
              damping == EDampingStep::EndOfStep ? "end_of_step" : "half_step", hertz / (m * g), 1.0 + a);
  std::fflush(stdout);
  CHECK(RelError(hertz, expected) < 1e-6);
}
