#pragma once
/// Closed-form oracle for the physics regression tests: Hertz impact of two elastic spheres (or a
/// sphere on a wall), the damping ratio from restitution, and the rigid-body results for sliding,
/// oblique impact and rolling resistance. Everything here is derived from docs/design.md section 1 and
/// textbook mechanics (Johnson, "Contact Mechanics", 1985, ch. 4 and 11); nothing calls the kernel.
///
/// Notation: m* effective mass, R* effective radius, E* effective Young's modulus, v the normal
/// approach speed, a the lever arm from a sphere's centre to its contact point.

#include <cmath>
#include <numbers>

namespace dem::test {

/// Bulk properties of a material, as in MaterialDesc but without a name.
struct MaterialProps {
  double shearModulus = 0.0;  ///< G (unit: Pa)
  double poisson = 0.0;       ///< nu (unit: 1)
  double density = 0.0;       ///< rho (unit: kg/m^3)
};

/// E = 2 G (1 + nu). (unit: Pa)
inline double YoungsModulus(const MaterialProps& m) {
  return 2.0 * m.shearModulus * (1.0 + m.poisson);
}

/// 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b. (unit: Pa)
inline double EffectiveYoungsModulus(const MaterialProps& a, const MaterialProps& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / YoungsModulus(a) +
                (1.0 - b.poisson * b.poisson) / YoungsModulus(b));
}

/// 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b. (unit: Pa)
inline double EffectiveShearModulus(const MaterialProps& a, const MaterialProps& b) {
  return 1.0 / ((2.0 - a.poisson) / a.shearModulus + (2.0 - b.poisson) / b.shearModulus);
}

/// 1/R* = 1/R_a + 1/R_b; a wall (radius infinity) gives R* = R_a. (unit: m)
inline double EffectiveRadius(double ra, double rb) { return ra * rb / (ra + rb); }

/// 1/m* = 1/m_a + 1/m_b. (unit: kg)
inline double EffectiveMass(double ma, double mb) { return ma * mb / (ma + mb); }

/// beta = ln(e) / sqrt(ln^2(e) + pi^2); 0 for e = 1. (unit: 1)
inline double DampingRatio(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

/// m = rho 4/3 pi R^3. (unit: kg)
inline double SphereMass(double density, double radius) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

/// Solid sphere about a diameter: I = 2/5 m R^2. (unit: kg m^2)
inline double SphereInertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

/// Hertz force constant K in F_n = K delta^(3/2): K = 4/3 E* sqrt(R*). (unit: N/m^1.5)
inline double HertzConstant(double effModulus, double effRadius) {
  return 4.0 / 3.0 * effModulus * std::sqrt(effRadius);
}

/// The two bodies of an elastic normal impact, reduced to one degree of freedom.
struct HertzImpact {
  double effMass = 0.0;     ///< m* (unit: kg)
  double effRadius = 0.0;   ///< R* (unit: m)
  double effModulus = 0.0;  ///< E* (unit: Pa)
  double speed = 0.0;       ///< relative normal approach speed v (unit: m/s)
};

/// Maximum overlap. Energy: 1/2 m* v^2 = integral_0^dmax K d^(3/2) dd = 2/5 K dmax^(5/2), so
/// dmax = (5 m* v^2 / (4 K))^(2/5) = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5). (unit: m)
inline double MaxOverlap(const HertzImpact& h) {
  return std::pow(15.0 * h.effMass * h.speed * h.speed /
                      (16.0 * h.effModulus * std::sqrt(h.effRadius)),
                  0.4);
}

/// Maximum force F_max = K dmax^(3/2). (unit: N)
inline double MaxForce(const HertzImpact& h) {
  return HertzConstant(h.effModulus, h.effRadius) * std::pow(MaxOverlap(h), 1.5);
}

/// Duration factor c in t_c = c dmax / v. From energy conservation the approach speed at overlap d is
/// v sqrt(1 - (d/dmax)^(5/2)), so t_c = 2 (dmax/v) int_0^1 dx / sqrt(1 - x^(5/2)). With
/// x^(5/2) = s the integral is (2/5) B(2/5, 1/2) = sqrt(pi) Gamma(7/5) / Gamma(9/10) = 1.47160,
/// so c = 2.94320. (The test file checks this by quadrature, and against the classic 2.868 form.)
inline double HertzDurationFactor() {
  return 2.0 * std::sqrt(std::numbers::pi) * std::tgamma(1.4) / std::tgamma(0.9);
}

/// Contact duration t_c = 2.9432 dmax / v. (unit: s)
inline double ContactDuration(const HertzImpact& h) {
  return HertzDurationFactor() * MaxOverlap(h) / h.speed;
}

/// The classic textbook form t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) (Johnson eq. 11.24 with
/// the constant rounded), kept only to check the derivation above against it. (unit: s)
inline double ContactDurationClassic(const HertzImpact& h) {
  return 2.868 * std::pow(h.effMass * h.effMass /
                              (h.effRadius * h.effModulus * h.effModulus * h.speed),
                          0.2);
}

/// Static overlap of a weight W resting on a Hertz contact: W = K d^(3/2). (unit: m)
inline double StaticOverlap(double weight, double effModulus, double effRadius) {
  return std::pow(weight / HertzConstant(effModulus, effRadius), 2.0 / 3.0);
}

/// Lever arm from a sphere's centre to its contact point (docs/design.md: R - delta_n/2). (unit: m)
inline double ContactLeverArm(double radius, double overlap) { return radius - 0.5 * overlap; }

/// A sphere launched sliding without spin on a plane. Angular momentum about the contact point
/// (a fixed point on the plane, through which friction, the normal force and gravity all pass) is
/// conserved: m v0 a = m v a + I omega. Rolling starts when v = omega a, so
/// v_f / v0 = 1 / (1 + I / (m a^2)); with a = R, I = 2/5 m R^2 that is 5/7. (unit: 1)
inline double SlideToRollSpeedRatio(double mass, double inertia, double leverArm) {
  return 1.0 / (1.0 + inertia / (mass * leverArm * leverArm));
}

/// Time for the slide to turn into rolling: friction decelerates at mu g, so
/// t_s = (v0 - v_f) / (mu g). (unit: s)
inline double SlideDuration(double v0, double speedRatio, double friction, double gravity) {
  return v0 * (1.0 - speedRatio) / (friction * gravity);
}

/// Rigid-body rebound of a sphere hitting a wall obliquely while sliding for the whole contact
/// (v_t / v_n > 7/2 mu (1 + e)): normal impulse J = m (1 + e) v_n, tangential impulse mu J.
struct ObliqueRebound {
  double tangentialSpeed = 0.0;  ///< v_t' = v_t - mu (1 + e) v_n (unit: m/s)
  double spin = 0.0;             ///< |omega'| = mu J R / I = 5/2 mu (1 + e) v_n / R (unit: rad/s)
};

inline ObliqueRebound RigidObliqueRebound(double vt, double vn, double friction,
                                          double restitution, double radius) {
  ObliqueRebound r;
  r.tangentialSpeed = vt - friction * (1.0 + restitution) * vn;
  r.spin = 2.5 * friction * (1.0 + restitution) * vn / radius;
  return r;
}

/// Whether an oblique impact slides for its whole duration (rigid-body criterion): the contact point
/// would otherwise reach rolling, which needs v_t - mu(1+e) v_n <= 5/2 mu (1+e) v_n (a=R).
inline bool ObliqueImpactSlidesThroughout(double vt, double vn, double friction,
                                          double restitution) {
  return vt > 3.5 * friction * (1.0 + restitution) * vn;
}

/// Deceleration of a sphere rolling without slip on a plane under the constant-directional-torque
/// rolling resistance M_r = mu_r |F_n| a, opposing omega. With friction force F (along the motion)
/// at the contact point: m dv/dt = F and I dOmega/dt = -F a - mu_r N a (Omega = v / a the spin
/// magnitude). No slip, dv/dt = a dOmega/dt, eliminates F:
/// dv/dt (m + I / a^2) = -mu_r N, i.e. dv/dt = -mu_r g / (1 + I / (m a^2)) with N = m g.
/// Returned as a positive magnitude. (unit: m/s^2)
inline double RollingDeceleration(double rollingFriction, double gravity, double mass,
                                  double inertia, double leverArm) {
  return rollingFriction * gravity / (1.0 + inertia / (mass * leverArm * leverArm));
}

}  // namespace dem::test
