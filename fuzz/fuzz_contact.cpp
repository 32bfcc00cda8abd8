// fuzz_contact: random pair configurations and material pairs through the sphere-sphere pass.
//
// The bytes decode (fuzz_support.h's ByteReader) into 1-3 materials with E, nu, density and every
// pair's e, mu_s, mu_r, then 2-16 spheres and 1-20 pairs over them, all from bounded physical
// ranges: sphere k > 0 sits at a chosen direction and fraction of the contact distance from an
// earlier sphere, so overlaps run from none through rounding-size to deep, and spheres are shared
// by several pairs (the scatter order matters). Velocities, spins, tangential history and dt are
// bounded too; nothing is NaN or infinite. A last byte reaches the stability map's corners
// (impacts to 50 m/s, steps of 0.05-1.5 Rayleigh steps); with E 1e5-2e11 Pa, e 0.01-1, radius
// ratios to 100 and both precisions, every corner of the map's sphere-sphere cells is reachable.
//
// Checked, per input:
//  - ComputePairForcesWide (or, for a float case, ComputePairForcesFloatWide), ComputePairForces
//    (the dispatching entry), ComputePairForcesInRows (the world's entry: the sums in 64-byte rows)
//    and the scalar reference ComputePairForcesScalar give the same bits
//    (DEM_DETERMINISTIC builds), over two passes, with either rolling lever (feature bit 8: the
//    body lever, over offsets from a centre of mass that the sphere's index picks) and with the
//    alike-sphere passes (feature bit 16: every sphere given sphere 0's radius and material) and
//    with the end-of-step damper (feature bit 32, double cases: model.damping_step);
//  - every output is finite;
//  - the store's forces sum to zero (Newton's third law) and so does the angular momentum balance
//    sum of x_i x F_i + tau_i (each pair's force acts at one contact point);
//  - per contact, through the contact model's Force<double> itself: |F_t| <= mu_s |F_n + F_nd|; the damping
//    forces, the law's result minus the same call with dampFactor 0, take energy out of the pair:
//    normal part . v_n >= 0 and tangential part . v_t >= 0 on body i (vRel = v_j - v_i) whenever
//    neither call slides; after sliding, the stored spring points along the friction force.
// Coincident centres (dist = 0 while in range) are undefined and give NaN in both passes: such
// inputs only get the bit comparison with "both NaN" accepted.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "contact/contact_pass.h"
#include "contact/contact_model.h"
#include "contact/material_table.h"
#include "contact/pair_list.h"
#include "contact/pair_pass_float.h"
#include "contact/pair_pass_wide.h"
#include "fuzz_support.h"
#include "memory/arena.h"
#include "store/particle_store.h"
#include "store/kinematic_rows.h"

using namespace dem;

namespace {

constexpr const char* cTarget = "fuzz_contact";
/// DEM_FUZZ_VERBOSE=1 prints each decoded case (for triage: `fuzz_contact FILE`).
const bool cVerbose = std::getenv("DEM_FUZZ_VERBOSE") != nullptr;

struct SphereSpec {
  double x, y, z, radius;
  double vx, vy, vz, wx, wy, wz;
  int material;
};

struct PairSpec {
  std::int32_t a, b;
  double hx, hy, hz;
};

/// One decoded input.
struct Case {
  SceneDesc scene;  // materials and interactions only
  std::vector<SphereSpec> spheres;
  std::vector<PairSpec> pairs;
  double dt = 0.0;
  ContactFeatures features;
};

Case Decode(fuzz::ByteReader& in) {
  Case c;
  const int materials = 1 + in.Below(3);
  for (int m = 0; m < materials; ++m) {
    MaterialDesc desc;
    desc.name = "m" + std::to_string(m);
    const double young = in.Log16(1.0e5, 2.0e11);  // Pa: rubber to steel
    desc.poisson = 0.49 * in.Unit8();
    desc.shearModulus = young / (2.0 * (1.0 + desc.poisson));
    desc.density = in.Log8(300.0, 20000.0);
    c.scene.materials.push_back(desc);
  }
  for (int a = 0; a < materials; ++a)
    for (int b = a; b < materials; ++b) {
      InteractionDesc it;
      it.materialA = a, it.materialB = b;
      const std::uint8_t e = in.U8();
      it.restitution = e == 255 ? 1.0 : 0.01 + 0.99 * e / 255.0;  // (0, 1], 1 = no damping
      const std::uint8_t mu = in.U8();
      it.staticFriction = mu == 0 ? 0.0 : 1.5 * mu / 255.0;
      const std::uint8_t muR = in.U8();
      it.rollingFriction = muR < 64 ? 0.0 : 0.2 * (muR - 64) / 191.0;
      c.scene.interactions.push_back(it);
    }

  const int spheres = 2 + in.Below(15);
  const double base[3] = {10.0 * in.Signed8(), 10.0 * in.Signed8(), 10.0 * in.Signed8()};  // m
  const double speed = in.Log8(1.0e-2, 10.0);  // m/s
  const double spin = in.Log8(1.0e-1, 1.0e3);  // rad/s
  for (int k = 0; k < spheres; ++k) {
    SphereSpec s{};
    s.radius = in.Log8(1.0e-4, 1.0e-2);
    s.material = in.Below(materials);
    if (k == 0) {
      s.x = base[0], s.y = base[1], s.z = base[2];
    } else {
      // Next to an earlier sphere, at a fraction f of the contact distance (f < 1 overlaps).
      const SphereSpec& parent = c.spheres[static_cast<std::size_t>(in.Below(k))];
      double ux = in.Signed8(), uy = in.Signed8(), uz = in.Signed8();
      const double length = std::sqrt(ux * ux + uy * uy + uz * uz);
      if (length == 0.0) ux = 1.0, uy = uz = 0.0;
      else ux /= length, uy /= length, uz /= length;
      const std::uint8_t kind = in.U8();
      double f;
      if (kind == 0) f = 1.0;                                           // touching
      else if (kind < 160) f = 1.0 - 0.05 * std::pow(kind / 160.0, 3);   // small overlaps
      else if (kind < 224) f = 1.0 + 0.1 * (kind - 160) / 64.0;          // apart
      else f = 1.0 - 0.4 * (kind - 223) / 32.0;                          // deep
      const double dist = f * (parent.radius + s.radius);
      s.x = parent.x + dist * ux, s.y = parent.y + dist * uy, s.z = parent.z + dist * uz;
    }
    s.vx = speed * in.Signed8(), s.vy = speed * in.Signed8(), s.vz = speed * in.Signed8();
    s.wx = spin * in.Signed8(), s.wy = spin * in.Signed8(), s.wz = spin * in.Signed8();
    c.spheres.push_back(s);
  }

  const int pairs = 1 + in.Below(20);
  for (int p = 0; p < pairs; ++p) {
    PairSpec spec{};
    spec.a = in.Below(spheres);
    spec.b = in.Below(spheres);
    if (spec.a == spec.b) spec.b = (spec.a + 1) % spheres;
    const std::uint8_t kind = in.U8();
    if (kind >= 32) {
      // History of up to a few % of the radius; tangent or not (the law rotates it in).
      const double length = c.spheres[static_cast<std::size_t>(spec.a)].radius * std::pow(10.0, -7.0 + 5.5 * in.Unit8());
      spec.hx = length * in.Signed8(), spec.hy = length * in.Signed8(), spec.hz = length * in.Signed8();
    }
    c.pairs.push_back(spec);
  }
  c.dt = in.Log8(1.0e-7, 1.0e-4);
  const std::uint8_t features = in.U8();
  const bool rolling = (features & 1u) != 0;
  c.features.recordContacts = (features & 2u) != 0;
  c.features.floatPairs = (features & 4u) != 0;
  // The body lever exists for double rolling scenes only (the scene check refuses the rest).
  const bool bodyLever = (features & 8u) != 0 && rolling && !c.features.floatPairs;
  c.features.model.rolling = !rolling ? RollingLever::kNone : bodyLever ? RollingLever::kBody : RollingLever::kSphere;
  // Alike spheres: sphere 0's radius and material for all (their overlaps change with it).
  c.features.alikeSpheres = (features & 16u) != 0;
  if (c.features.alikeSpheres)
    for (SphereSpec& s : c.spheres) s.radius = c.spheres[0].radius, s.material = c.spheres[0].material;
  // The end-of-step damper exists for the double law only (the scene check refuses the rest).
  if ((features & 32u) != 0 && !c.features.floatPairs) c.features.model.damping = EDampingStep::EndOfStep;
  // The stability map's corners (docs/stability.md), from one more byte, 0 (the cases above) when
  // an input ends before it: bit 1 takes every speed and spin to 5 x (impacts up to 50 m/s); bit 2
  // replaces dt by 0.05-1.5 Rayleigh steps of the smallest sphere of the stiffest material.
  const std::uint8_t corners = in.U8();
  if ((corners & 1u) != 0)
    for (SphereSpec& s : c.spheres) {
      s.vx *= 5.0, s.vy *= 5.0, s.vz *= 5.0;
      s.wx *= 5.0, s.wy *= 5.0, s.wz *= 5.0;
    }
  if ((corners & 2u) != 0) {
    double rayleigh = INFINITY;
    for (const SphereSpec& s : c.spheres) {
      const MaterialDesc& m = c.scene.materials[static_cast<std::size_t>(s.material)];
      rayleigh = std::min(rayleigh, std::numbers::pi * s.radius * std::sqrt(m.density / m.shearModulus) / (0.1631 * m.poisson + 0.8766));
    }
    c.dt = in.Log8(0.05, 1.5) * rayleigh;
  }
  return c;
}

/// A store, pair list and material table for one Case, in one arena block.
struct Fixture {
  explicit Fixture(const Case& c) : block(Bytes(c)) {
    Arena arena(block.Data(), block.Size());
    Layout(arena, c);
    for (std::size_t k = 0; k < c.spheres.size(); ++k) {
      const SphereSpec& s = c.spheres[k];
      store.posX[k] = s.x, store.posY[k] = s.y, store.posZ[k] = s.z;
      store.velX[k] = s.vx, store.velY[k] = s.vy, store.velZ[k] = s.vz;
      store.angX[k] = s.wx, store.angY[k] = s.wy, store.angZ[k] = s.wz;
      store.radius[k] = s.radius;
      store.material[k] = s.material;
      const double density = c.scene.materials[static_cast<std::size_t>(s.material)].density;
      store.mass[k] = density * 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius;
      store.invMass[k] = 1.0 / store.mass[k];
      store.invInertia[k] = 1.0 / (0.4 * store.mass[k] * s.radius * s.radius);
      store.id[k] = store.slotOf[k] = static_cast<std::int32_t>(k);
      // Offsets from a body's centre of mass, for the body lever, without reading more input:
      // every third sphere a lone one (zero), the others 0.75 R along an axis picked by k.
      const double reach = k % 3 == 0 ? 0.0 : (k % 2 == 0 ? 0.75 : -0.75) * s.radius;
      store.comOffX[k] = k % 3 == 1 ? reach : 0.0;
      store.comOffY[k] = k % 3 == 2 ? reach : 0.0;
      store.comOffZ[k] = k % 5 == 4 ? 0.5 * reach : 0.0;
    }
    pairs.count = static_cast<std::int64_t>(c.pairs.size());
    for (std::size_t p = 0; p < c.pairs.size(); ++p) {
      pairs.a[p] = c.pairs[p].a, pairs.b[p] = c.pairs[p].b;
      pairs.histX[p] = c.pairs[p].hx, pairs.histY[p] = c.pairs[p].hy, pairs.histZ[p] = c.pairs[p].hz;
    }
    PackKinematicRows(store, 0, store.count);  // the wide passes read the kinematics from the rows
  }

  void Layout(Arena& arena, const Case& c) {
    LayoutParticleStore(arena, static_cast<std::int64_t>(c.spheres.size()), 0, true, false, false, store, true);
    LayoutPairList(arena, static_cast<std::int64_t>(c.pairs.size()), true, pairs);
    LayoutMaterialTable(arena, c.scene, materials);
    LayoutSphereSums(arena, static_cast<std::int64_t>(c.spheres.size()), sums);
  }
  std::size_t Bytes(const Case& c) {
    Arena measure;
    Layout(measure, c);
    return measure.Used();
  }

  fuzz::AlignedBlock block;
  ParticleStore store;
  PairList pairs;
  MaterialTable materials;
  SphereSums sums;
};

bool SameBits(double x, double y, bool nanIsNan) {
  if (std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y)) return true;
  return nanIsNan && std::isnan(x) && std::isnan(y);
}

void RequireSame(const char* what, const char* name, const double* ref, const double* other, std::int64_t n,
                 bool nanIsNan) {
  for (std::int64_t k = 0; k < n; ++k) {
    FUZZ_CHECK(cTarget, SameBits(ref[k], other[k], nanIsNan), "%s: %s[%lld]: scalar %a, other %a", what, name,
               static_cast<long long>(k), ref[k], other[k]);
  }
}

void RequireSameResults(const char* what, const Fixture& ref, const Fixture& other, const ContactFeatures& f,
                        bool nanIsNan) {
  const ParticleStore &a = ref.store, &b = other.store;
  const std::int64_t n = a.count, m = ref.pairs.count;
  RequireSame(what, "forceX", a.forceX, b.forceX, n, nanIsNan);
  RequireSame(what, "forceY", a.forceY, b.forceY, n, nanIsNan);
  RequireSame(what, "forceZ", a.forceZ, b.forceZ, n, nanIsNan);
  RequireSame(what, "torqueX", a.torqueX, b.torqueX, n, nanIsNan);
  RequireSame(what, "torqueY", a.torqueY, b.torqueY, n, nanIsNan);
  RequireSame(what, "torqueZ", a.torqueZ, b.torqueZ, n, nanIsNan);
  RequireSame(what, "rollSum", a.rollSum, b.rollSum, n, nanIsNan);
  RequireSame(what, "histX", ref.pairs.histX, other.pairs.histX, m, nanIsNan);
  RequireSame(what, "histY", ref.pairs.histY, other.pairs.histY, m, nanIsNan);
  RequireSame(what, "histZ", ref.pairs.histZ, other.pairs.histZ, m, nanIsNan);
  if (f.recordContacts) {
    RequireSame(what, "overlap", ref.pairs.overlap, other.pairs.overlap, m, nanIsNan);
    RequireSame(what, "normalForce", ref.pairs.normalForce, other.pairs.normalForce, m, nanIsNan);
    RequireSame(what, "tangentialForce", ref.pairs.tangentialForce, other.pairs.tangentialForce, m, nanIsNan);
  }
}

void RequireFinite(const char* name, const double* x, std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) {
    FUZZ_CHECK(cTarget, std::isfinite(x[k]), "%s[%lld] = %a", name, static_cast<long long>(k), x[k]);
  }
}

double Norm(const V3<double>& v) { return std::sqrt(Dot(v, v)); }

/// The contact frame of a pair as contact_pass.cpp defines it (normal from a to b, overlap,
/// lever arms, contact-point relative velocity, R*, m*).
struct Frame {
  bool inRange = false;
  V3<double> n{}, vRel{};
  double dn = 0.0, dist = 0.0, rStar = 0.0, mStar = 0.0;
};

Frame FrameOf(const ParticleStore& s, std::int32_t i, std::int32_t j) {
  Frame f;
  const V3<double> d{s.posX[j] - s.posX[i], s.posY[j] - s.posY[i], s.posZ[j] - s.posZ[i]};
  const double sumR = s.radius[i] + s.radius[j];
  const double dist2 = Dot(d, d);
  f.inRange = dist2 < sumR * sumR;
  if (!f.inRange) return f;
  f.dist = std::sqrt(dist2);
  f.n = (1.0 / f.dist) * d;
  f.dn = sumR - f.dist;
  const double armI = s.radius[i] - 0.5 * f.dn, armJ = s.radius[j] - 0.5 * f.dn;
  const V3<double> vi{s.velX[i], s.velY[i], s.velZ[i]}, vj{s.velX[j], s.velY[j], s.velZ[j]};
  const V3<double> wi{s.angX[i], s.angY[i], s.angZ[i]}, wj{s.angX[j], s.angY[j], s.angZ[j]};
  f.vRel = (vj - armJ * Cross(wj, f.n)) - (vi + armI * Cross(wi, f.n));
  f.rStar = s.radius[i] * s.radius[j] / sumR;
  f.mStar = 1.0 / (s.invMass[i] + s.invMass[j]);
  return f;
}

/// Per-contact properties of the law, evaluated on the state before the pass.
void CheckLaw(const Fixture& before, double dt) {
  const ParticleStore& s = before.store;
  for (std::int64_t p = 0; p < before.pairs.count; ++p) {
    const std::int32_t i = before.pairs.a[p], j = before.pairs.b[p];
    const Frame f = FrameOf(s, i, j);
    if (!f.inRange) continue;
    const PairParams& pp = before.materials.Pair(s.material[i], s.material[j]);
    const ContactLaw<double> law{pp.eStar, pp.gStar, pp.dampFactor, pp.shearRatio, pp.muS};
    const ContactLaw<double> undamped{pp.eStar, pp.gStar, 0.0, pp.shearRatio, pp.muS};
    const V3<double> history{before.pairs.histX[p], before.pairs.histY[p], before.pairs.histZ[p]};
    const ContactForce<double> c = HertzMindlinModel<>{}.Force(f.n, f.dn, f.vRel, f.rStar, f.mStar, law, history, dt);
    const ContactForce<double> c0 = HertzMindlinModel<>{}.Force(f.n, f.dn, f.vRel, f.rStar, f.mStar, undamped, history, dt);

    for (const ContactForce<double>* r : {&c, &c0}) {
      const double values[] = {r->force.x,   r->force.y,   r->force.z,      r->tangential.x, r->tangential.y,
                               r->tangential.z, r->history.x, r->history.y, r->history.z,  r->normalElastic,
                               r->normalTotal};
      for (double v : values) FUZZ_CHECK(cTarget, std::isfinite(v), "pair %lld: law output %a", static_cast<long long>(p), v);
    }

    // Coulomb: |F_t| <= mu_s |F_n + F_nd|.
    const double ft = Norm(c.tangential), ft0 = Norm(c0.tangential);
    const double limit = pp.muS * c.normalTotal, limit0 = pp.muS * c0.normalTotal;
    FUZZ_CHECK(cTarget, ft <= limit * (1.0 + 1e-12), "pair %lld: |F_t| = %a > mu_s |F_n| = %a (mu_s %g)",
               static_cast<long long>(p), ft, limit, pp.muS);
    FUZZ_CHECK(cTarget, ft0 <= limit0 * (1.0 + 1e-12), "pair %lld (undamped): |F_t| = %a > mu_s |F_n| = %a",
               static_cast<long long>(p), ft0, limit0);
    if (!(f.dn > 0.0)) continue;  // no contact: the law returns zeros

    // Normal damping: the normal force on i (force minus its tangential part, along n) minus the
    // undamped one is c_n v_n; its power on the pair, -F_d . vRel, must not be positive.
    // Tolerance: rounding of the two normal forces.
    const double vn = Dot(f.vRel, f.n);
    const double fn = Dot(c.force - c.tangential, f.n), fn0 = Dot(c0.force - c0.tangential, f.n);
    const double normalTol = 1e-12 * (std::fabs(fn) + std::fabs(fn0) + ft + ft0) * std::fabs(vn);
    FUZZ_CHECK(cTarget, (fn - fn0) * vn >= -normalTol,
               "pair %lld: normal damping adds energy: (F_n - F_n0) v_n = %a (F_n %a, F_n0 %a, v_n %a)",
               static_cast<long long>(p), (fn - fn0) * vn, fn, fn0, vn);

    // Tangential damping, when neither call slides (strictly inside the cone): the difference is
    // c_t v_t, which must point along v_t.
    const V3<double> vt = f.vRel - vn * f.n;
    const bool sticks = ft * ft < limit * limit * (1.0 - 1e-9);
    const bool sticks0 = ft0 * ft0 < limit0 * limit0 * (1.0 - 1e-9);
    if (sticks && sticks0) {
      const double work = Dot(c.tangential - c0.tangential, vt);
      const double tangentTol = 1e-12 * (ft + ft0) * Norm(vt);
      FUZZ_CHECK(cTarget, work >= -tangentTol, "pair %lld: tangential damping adds energy: (F_t - F_t0) . v_t = %a",
                 static_cast<long long>(p), work);
    }
    // The tangential force lies in the tangent plane (the law drops a history that has turned onto
    // the normal instead of rescaling its rounding noise: fuzz/crashes/README.md).
    const double h2 = Dot(history, history);
    // Tolerance: rounding of the uncapped parts, spring S_t (|history| + dt |vRel|) and damper
    // c_t |vRel| (v_t = vRel - v_n n carries rounding of the whole vRel).
    const double sqrtRd = std::sqrt(f.rStar * f.dn);
    const double springScale = 8.0 * pp.gStar * sqrtRd * (std::sqrt(h2) + dt * Norm(f.vRel));
    const double damperScale =
        pp.dampFactor * std::sqrt(2.0 * pp.eStar * sqrtRd * f.mStar) * pp.shearRatio * Norm(f.vRel);
    {
      FUZZ_CHECK(cTarget, std::fabs(Dot(c.tangential, f.n)) <= 1e-9 * (ft + springScale + damperScale),
                 "pair %lld: F_t . n = %a with |F_t| = %a (old history . n / |history| = %g)",
                 static_cast<long long>(p), Dot(c.tangential, f.n), ft, h2 > 0.0 ? Dot(history, f.n) / std::sqrt(h2) : 0.0);
    }
    // After sliding the spring is reset to F_t / S_t: it points along the friction force, so the
    // next step's spring never pushes the grain along its slip.
    if (!sticks && ft > 0.0) {
      const double h = Norm(c.history);
      const V3<double> cross = Cross(c.history, c.tangential);
      FUZZ_CHECK(cTarget, Dot(c.history, c.tangential) >= 0.0 && Norm(cross) <= 1e-9 * h * ft,
                 "pair %lld: sliding spring not along the friction force: history . F_t = %a, |history x F_t| = %a",
                 static_cast<long long>(p), Dot(c.history, c.tangential), Norm(cross));
    }
  }
}

/// Store-level properties after one pass from zero forces.
/// |F_t| <= mu_s |F_n| holds to a few roundings of the law's precision.
double CoulombSlack(const ContactFeatures& f) { return f.floatPairs ? 1e-5 : 1e-12; }

void CheckPass(const Fixture& before, const Fixture& after, const ContactFeatures& features, double dt) {
  const ParticleStore& s = after.store;
  const std::int64_t n = s.count, m = after.pairs.count;
  RequireFinite("forceX", s.forceX, n);
  RequireFinite("forceY", s.forceY, n);
  RequireFinite("forceZ", s.forceZ, n);
  RequireFinite("torqueX", s.torqueX, n);
  RequireFinite("torqueY", s.torqueY, n);
  RequireFinite("torqueZ", s.torqueZ, n);
  RequireFinite("rollSum", s.rollSum, n);
  RequireFinite("histX", after.pairs.histX, m);
  RequireFinite("histY", after.pairs.histY, m);
  RequireFinite("histZ", after.pairs.histZ, m);
  if (features.recordContacts) {
    RequireFinite("overlap", after.pairs.overlap, m);
    RequireFinite("normalForce", after.pairs.normalForce, m);
    RequireFinite("tangentialForce", after.pairs.tangentialForce, m);
    for (std::int64_t p = 0; p < m; ++p) {
      if (!(after.pairs.overlap[p] > 0.0)) continue;
      const PairParams& pp = after.materials.Pair(s.material[after.pairs.a[p]], s.material[after.pairs.b[p]]);
      FUZZ_CHECK(cTarget, after.pairs.tangentialForce[p] <= pp.muS * after.pairs.normalForce[p] * (1.0 + CoulombSlack(features)),
                 "pair %lld: recorded |F_t| = %a > mu_s |F_n| = %a", static_cast<long long>(p),
                 after.pairs.tangentialForce[p], pp.muS * after.pairs.normalForce[p]);
    }
  }

  // Tolerances scale with what was summed: each pair's force, and its lever about sphere 0.
  const ParticleStore& s0 = before.store;
  auto offset = [&](std::int32_t k) {
    return V3<double>{s0.posX[k] - s0.posX[0], s0.posY[k] - s0.posY[0], s0.posZ[k] - s0.posZ[0]};
  };
  double forceScale = 0.0, momentScale = 0.0;
  for (std::int64_t p = 0; p < m; ++p) {
    const std::int32_t i = before.pairs.a[p], j = before.pairs.b[p];
    const Frame f = FrameOf(s0, i, j);
    if (!f.inRange) continue;
    const PairParams& pp = before.materials.Pair(s0.material[i], s0.material[j]);
    const ContactLaw<double> law{pp.eStar, pp.gStar, pp.dampFactor, pp.shearRatio, pp.muS};
    const V3<double> history{before.pairs.histX[p], before.pairs.histY[p], before.pairs.histZ[p]};
    const double magnitude = Norm(HertzMindlinModel<>{}.Force(f.n, f.dn, f.vRel, f.rStar, f.mStar, law, history, dt).force);
    forceScale += magnitude;
    momentScale += (Norm(offset(i)) + Norm(offset(j)) + s0.radius[i] + s0.radius[j]) * magnitude;
  }

  if (features.floatPairs) {
    // The float law forms the overlap its own way (from gap2), so a pair the double law puts at
    // dn = 0 may push in float: scale by what the pass itself added too.
    for (std::int64_t k = 0; k < n; ++k) {
      const auto slot = static_cast<std::int32_t>(k);
      const double force = Norm(V3<double>{s.forceX[k] - s0.forceX[k], s.forceY[k] - s0.forceY[k], s.forceZ[k] - s0.forceZ[k]});
      forceScale += force;
      momentScale += (Norm(offset(slot)) + 2.0 * s0.radius[k]) * force;
    }
  }

  // Newton's third law: the pass adds +F on i and -F on j, so the forces sum to zero.
  long double sum[3] = {0.0L, 0.0L, 0.0L}, moment[3] = {0.0L, 0.0L, 0.0L};
  for (std::int64_t k = 0; k < n; ++k) {
    const auto slot = static_cast<std::int32_t>(k);
    const V3<double> force{s.forceX[k], s.forceY[k], s.forceZ[k]};
    const V3<double> r = offset(slot);
    sum[0] += force.x, sum[1] += force.y, sum[2] += force.z;
    // Angular momentum balance about sphere 0: the pair force acts at one contact point on the
    // line of centres, so sum (x_k - x_0) x F_k + tau_k = sum over pairs of d x F_n n = 0.
    const V3<double> rxF = Cross(r, force);
    moment[0] += static_cast<long double>(rxF.x) + s.torqueX[k];
    moment[1] += static_cast<long double>(rxF.y) + s.torqueY[k];
    moment[2] += static_cast<long double>(rxF.z) + s.torqueZ[k];
  }
  const double sumNorm = static_cast<double>(std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]));
  const double momentNorm =
      static_cast<double>(std::sqrt(moment[0] * moment[0] + moment[1] * moment[1] + moment[2] * moment[2]));
  FUZZ_CHECK(cTarget, sumNorm <= 1e-12 * forceScale, "forces do not sum to zero: |sum F| = %a, sum |F_pair| = %a",
             sumNorm, forceScale);
  // The float law rounds the lever arms and the normal to float.
  const double momentTolerance = features.floatPairs ? 1e-5 : 1e-9;
  FUZZ_CHECK(cTarget, momentNorm <= momentTolerance * momentScale,
             "angular momentum not balanced: |sum x x F + tau| = %a, scale %a", momentNorm, momentScale);
  if (m == 1) {
    const std::int32_t i = after.pairs.a[0], j = after.pairs.b[0];
    FUZZ_CHECK(cTarget, s.forceX[i] == -s.forceX[j] && s.forceY[i] == -s.forceY[j] && s.forceZ[i] == -s.forceZ[j],
               "one pair: F_i = (%a, %a, %a), F_j = (%a, %a, %a)", s.forceX[i], s.forceY[i], s.forceZ[i], s.forceX[j],
               s.forceY[j], s.forceZ[j]);
  }
}

void Print(const Case& c) {
  std::fprintf(stderr, "case: dt %.17g s, rolling %d, record %d, float %d, body lever %d, alike %d, end-of-step damper %d\n",
               c.dt, c.features.Rolling(), c.features.recordContacts, c.features.floatPairs, c.features.BodyLever(),
               c.features.alikeSpheres, c.features.model.damping == EDampingStep::EndOfStep);
  for (std::size_t m = 0; m < c.scene.materials.size(); ++m) {
    const MaterialDesc& d = c.scene.materials[m];
    std::fprintf(stderr, "  material %zu: G %.17g Pa, nu %.17g, rho %.17g kg/m^3\n", m, d.shearModulus, d.poisson, d.density);
  }
  for (const InteractionDesc& it : c.scene.interactions) {
    std::fprintf(stderr, "  pair of materials %d-%d: e %.17g, mu_s %.17g, mu_r %.17g\n", it.materialA, it.materialB,
                 it.restitution, it.staticFriction, it.rollingFriction);
  }
  for (std::size_t k = 0; k < c.spheres.size(); ++k) {
    const SphereSpec& s = c.spheres[k];
    std::fprintf(stderr, "  sphere %zu: material %d, R %.17g m, x (%.17g, %.17g, %.17g) m, v (%.17g, %.17g, %.17g) m/s, "
                 "w (%.17g, %.17g, %.17g) rad/s\n", k, s.material, s.radius, s.x, s.y, s.z, s.vx, s.vy, s.vz, s.wx, s.wy, s.wz);
  }
  for (std::size_t p = 0; p < c.pairs.size(); ++p) {
    const PairSpec& q = c.pairs[p];
    std::fprintf(stderr, "  pair %zu: spheres %d, %d, history (%.17g, %.17g, %.17g) m\n", p, q.a, q.b, q.hx, q.hy, q.hz);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const Case c = Decode(in);
  if (cVerbose) Print(c);

  bool coincident = false;
  for (const PairSpec& p : c.pairs) {
    const SphereSpec &a = c.spheres[static_cast<std::size_t>(p.a)], &b = c.spheres[static_cast<std::size_t>(p.b)];
    coincident = coincident || (a.x == b.x && a.y == b.y && a.z == b.z);
  }

  const Fixture before(c);
  Fixture scalar(c), wide(c), dispatch(c), rows(c);
  for (int pass = 0; pass < 2; ++pass) {
    ComputePairForcesScalar(scalar.store, scalar.pairs, scalar.materials, c.dt, c.features);
    if (c.features.floatPairs) ComputePairForcesFloatWide(wide.store, wide.pairs, wide.materials, c.dt, c.features);
    else ComputePairForcesWide(wide.store, wide.pairs, wide.materials, c.dt, c.features);
    ComputePairForces(dispatch.store, dispatch.pairs, dispatch.materials, c.dt, c.features);
    ComputePairForcesInRows(rows.store, rows.pairs, rows.materials, c.dt, c.features, rows.sums, 0, rows.store.count);
    if (pass == 0 && !coincident) CheckPass(before, scalar, c.features, c.dt);
#if defined(DEM_DETERMINISTIC)
    RequireSameResults(pass == 0 ? "wide, pass 1" : "wide, pass 2", scalar, wide, c.features, coincident);
    RequireSameResults(pass == 0 ? "ComputePairForces, pass 1" : "ComputePairForces, pass 2", scalar, dispatch,
                       c.features, coincident);
    RequireSameResults(pass == 0 ? "ComputePairForcesInRows, pass 1" : "ComputePairForcesInRows, pass 2", scalar,
                       rows, c.features, coincident);
#endif
  }
  if (!coincident) CheckLaw(before, c.dt);
  return 0;
}
