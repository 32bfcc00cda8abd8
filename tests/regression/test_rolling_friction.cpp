/// Rolling friction, constant directional torque (docs/design.md section 1): a sphere rolling without
/// slip on a plane decelerates at mu_r g / (1 + I/(m a^2)) (derivation in hertz_theory.h,
/// RollingDeceleration) and comes to rest without chatter: the spin about the rolling axis keeps
/// its sign until the sphere stops, and afterwards the sphere stays at rest.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "support/hertz_theory.h"
#include "support/scene_builders.h"

using namespace dem;
using namespace dem::test;

TEST_CASE("A rolling sphere decelerates as the CDT rolling friction predicts and stops cleanly",
          "[regression][contact][rolling]") {
  const double g = 9.81;
  const MaterialDesc grain = SoftGrain();
  const MaterialProps p = Props(grain);
  const double r = 0.0038;
  const double m = SphereMass(p.density, r);
  const double inertia = SphereInertia(m, r);
  const double mu = 0.5;
  const double muR = 0.05;
  const double v0 = 0.1;
  const double staticOverlap = StaticOverlap(m * g, EffectiveYoungsModulus(p, p), r);
  const double a = ContactLeverArm(r, staticOverlap);
  // Rolling in +x over a floor with normal +y: v = -omega_z a.
  SceneDesc scene = SphereAbovePlane(grain, grain, r, r - staticOverlap, {v0, 0.0, 0.0},
                                     {0.0, 0.0, -v0 / a}, ContactLaw{0.5, mu, muR},
                                     {0.0, -g, 0.0}, 0.0);
  OwnedWorld world(scene);
  const double dt = world->Dt();

  const double decel = RollingDeceleration(muR, g, m, inertia, a);
  const double stopTime = v0 / decel;
  // The no-slip deceleration needs a friction force m decel = 5/7 mu_r m g, far below mu m g.
  REQUIRE(m * decel < mu * m * g);
  const double rest = 0.1;  // watch it for this long after it stops
  const auto steps = std::int64_t((1.2 * stopTime + rest) / dt);

  std::vector<double> time, speed, spin, posX;
  time.reserve(std::size_t(steps));
  speed.reserve(std::size_t(steps));
  spin.reserve(std::size_t(steps));
  posX.reserve(std::size_t(steps));
  for (std::int64_t i = 0; i < steps; ++i) {
    REQUIRE(world->Step(1).Ok());
    const BodyState b = world->Body(0);
    time.push_back(world->Time());
    speed.push_back(b.velocity.x);
    spin.push_back(b.angularVelocity.z);
    posX.push_back(b.position.x);
  }

  // Deceleration: least-squares slope of v(t) over 10% .. 90% of the predicted rolling time.
  double st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < 0.1 * stopTime || time[i] > 0.9 * stopTime) continue;
    st += time[i];
    sv += speed[i];
    stt += time[i] * time[i];
    stv += time[i] * speed[i];
    ++n;
  }
  REQUIRE(n > 100);
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  const double errDecel = RelError(-slope, decel);

  // The stop: the first step at which the spin about z is no longer negative.
  std::size_t stop = time.size();
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (spin[i] >= 0.0) {
      stop = i;
      break;
    }
  }
  REQUIRE(stop < time.size());
  const double errStop = RelError(time[stop], stopTime);

  // After the stop. One step of the full rolling torque changes the spin by
  // dOmega = mu_r m g a dt / I; a chattering sphere flips between about +-dOmega/2 every step.
  // At rest the spin and speed must stay far below that, and the sphere must not creep.
  const double spinStep = muR * m * g * a * dt / inertia;
  double maxSpinLate = 0.0, maxSpeedLate = 0.0;
  int signFlipsLate = 0;
  const double lateFrom = time[stop] + 0.5 * rest;
  for (std::size_t i = stop + 1; i < time.size(); ++i) {
    if (time[i] < lateFrom) continue;
    maxSpinLate = std::max(maxSpinLate, std::fabs(spin[i]));
    maxSpeedLate = std::max(maxSpeedLate, std::fabs(speed[i]));
    if (spin[i] * spin[i - 1] < 0.0) ++signFlipsLate;
  }
  const double creep = std::fabs(posX.back() - posX[stop]);
  std::printf(
      "MEASURED: rolling friction mu_r=%.2f: deceleration %.6f m/s^2 (CDT theory %.6f, err %.3e), "
      "stopped at t = %.5f s (theory %.5f, err %.3e), late max |omega_z| %.3e rad/s "
      "(one-step torque %.3e), late max |v| %.3e m/s, late sign flips %d, creep after stop %.3e m\n",
      muR, -slope, decel, errDecel, time[stop], stopTime, errStop, maxSpinLate, spinStep,
      maxSpeedLate, signFlipsLate, creep);
  std::fflush(stdout);

  CHECK(errDecel < 0.02);
  // It stops when v0 / decel says: the spin did not reverse before that.
  CHECK(errStop < 0.02);
  CHECK(std::fabs(speed[stop]) < 0.01 * v0);
  // It stays at rest: no chatter and no creeping away.
  CHECK(maxSpinLate < 0.01 * spinStep);
  CHECK(maxSpeedLate < 0.01 * spinStep * a);
  CHECK(signFlipsLate == 0);
  CHECK(creep < 1e-3 * r);
}
