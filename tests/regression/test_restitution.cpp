/// Damped normal impact: with the unclamped Hertz + nonlinear-damping normal force of design.md
/// section 1, the rebound-to-impact speed ratio of a binary impact equals the restitution e at every
/// impact speed. Checked for e = 0.1, 0.5, 0.9 at impact speeds spanning 30x (0.1, 1, 3 m/s),
/// sphere-sphere and sphere-plane, within 1%.
///
/// The measured quantity is the relative normal velocity two steps after the overlap has become
/// negative (no gravity, so it is constant from then on), divided by the approach speed.

#include <catch2/catch.hpp>

#include <cstdio>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

namespace {

enum class EGeometry { SphereSphere, SpherePlane };

constexpr double cStepsPerContact = 200.0;  // dt = elastic t_c / 200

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
