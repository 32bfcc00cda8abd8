#pragma once
/// The kernel's input: a plain-data description of a scene (docs/design.md sections 1, 2, 5).
/// The host fills it (from TOML or code); the kernel never parses text. Vectors here are used at
/// setup only: World::Create copies what it needs into its own arena.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/vec3.h"

namespace dem {

/// Bulk properties of one material (Table 1 of the paper).
struct MaterialDesc {
  std::string name;
  double shearModulus = 0.0;  ///< G (unit: Pa)
  double poisson = 0.0;       ///< nu (unit: 1)
  double density = 0.0;       ///< rho (unit: kg/m^3)
};

/// Contact properties of one material pair (Table 2 of the paper).
struct InteractionDesc {
  int materialA = -1;            ///< index into SceneDesc::materials
  int materialB = -1;            ///< index into SceneDesc::materials
  double restitution = 1.0;      ///< e (unit: 1), 0 < e <= 1
  double staticFriction = 0.0;   ///< mu_s (unit: 1)
  double rollingFriction = 0.0;  ///< mu_r (unit: 1)
};

/// One component sphere of a rigid clump, in the body frame.
struct ClumpSphere {
  Vec3 offset;          ///< centre relative to the body reference point (unit: m)
  double radius = 0.0;  ///< (unit: m)
};

/// A rigid body: a single sphere (spheres empty, radius set) or a clump of spheres.
struct BodyDesc {
  int material = -1;                 ///< index into SceneDesc::materials
  double radius = 0.0;               ///< single sphere radius (unit: m); unused for a clump
  std::vector<ClumpSphere> spheres;  ///< clump components; empty for a single sphere
  Vec3 position;                     ///< reference point in the world (unit: m)
  Vec3 velocity;                     ///< (unit: m/s)
  Vec3 angularVelocity;              ///< world frame (unit: rad/s)
  Quat orientation;                  ///< body-to-world
};

/// Prescribed translation of a wall: at rest until `start`, then constant `velocity`.
struct WallMotion {
  double start = 0.0;  ///< (unit: s)
  Vec3 velocity;       ///< (unit: m/s)
};

enum class EWallType : std::uint8_t { Plane, Cylinder };

/// A wall: an infinite plane, or a finite open tube (inner and outer surface plus its two rim edges).
struct WallDesc {
  EWallType type = EWallType::Plane;
  int material = -1;      ///< index into SceneDesc::materials
  Vec3 point;             ///< plane: a point on it (unit: m)
  Vec3 normal{0, 1, 0};   ///< plane: the side the grains live on
  Vec3 base;              ///< cylinder: centre of its bottom circle (unit: m)
  Vec3 axis{0, 1, 0};     ///< cylinder: unit axis from base towards the top
  double radius = 0.0;    ///< cylinder: radius of the shell (unit: m)
  double height = 0.0;    ///< cylinder: length along the axis (unit: m)
  bool moving = false;    ///< whether `motion` applies
  WallMotion motion;
};

/// Arithmetic of the sphere-sphere contact law (positions, velocities and sums stay double).
enum class EPrecision { Double, Float };

/// The lever R_i of the rolling-friction torque mu_r |F_n| R_i (docs/design.md section 1).
enum class ERollingLever {
  Sphere,  ///< contact point to the centre of the sphere (docs/design.md)
  Body,    ///< contact point to the body's centre of mass (EDEM's documented R_i); for a lone
           ///< sphere the same, for a sphere of a clump longer
};

/// How the rolling-friction torque is formed (docs/design.md section 1; [model] rolling of a scene file).
enum class ERollingModel {
  OwnSpin,       ///< EDEM's standard model: M_r = -mu_r |F_n| R_i omega_hat_i, capped so that it never
                 ///< reverses a body's spin in one step (the default; the lever: ERollingLever)
  RelativeSpin,  ///< LIGGGHTS 3.8's `rolling_friction cdt`: M_r = -mu_r |F_n| R* w_hat with w the spin
                 ///< of i relative to j, less its part along the normal (the lever R_i - dn/2 at a
                 ///< wall), added to the torques in the contact pass; uncapped, as LIGGGHTS applies it
};

/// Which normal force a term of the contact law takes ([model] rolling_normal_force and
/// coulomb_normal_force of a scene file).
enum class ENormalForce {
  Elastic,  ///< the Hertz part F_n = (4/3) E* sqrt(R*) dn^(3/2) (EDEM's documented F_n)
  Total,    ///< |F_n + F_nd|, with the normal damping
};

/// Which normal velocity the normal damper F_nd = c v_n takes ([model] damping_step of a scene file).
enum class EDampingStep {
  HalfStep,   ///< the velocity the contact pass sees, half a step old under velocity Verlet (docs/design.md);
              ///< the restitution falls short of e by a term first order in dt (12-23% at e = 0.1,
              ///< 0.1-3 m/s and the paper's step)
  EndOfStep,  ///< the pair's normal velocity at the step's end, solved with the pair's own force:
              ///< v_end = (v_n + dt F_n / (2 m*)) / (1 + c dt / (2 m*)); a binary impact rebounds at
              ///< e to a term second order in dt (1.3% at 10 steps per contact), averaged over
              ///< where in a step the contact begins
};

/// A scene the kernel cannot build; what() names the field at fault (e.g. "SceneDesc::bodies[3].radius").
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Everything the kernel needs to build a world.
struct SceneDesc {
  std::vector<MaterialDesc> materials;
  std::vector<InteractionDesc> interactions;
  std::vector<BodyDesc> bodies;
  std::vector<WallDesc> walls;
  Vec3 gravity{0.0, -9.81, 0.0};  ///< (unit: m/s^2)
  double dt = 0.0;                ///< time step (unit: s); 0 = use dtRayleighFraction
  double dtRayleighFraction = 0.25;
  double skin = 0.0;              ///< neighbour-list skin (unit: m); 0 = 0.2 x smallest radius
  int threads = 1;                ///< worker threads for the step
  EPrecision precision = EPrecision::Double;  ///< of the sphere-sphere contact law
  ERollingLever rollingLever = ERollingLever::Sphere;  ///< Body needs precision Double
  ERollingModel rollingModel = ERollingModel::OwnSpin;  ///< RelativeSpin needs precision Double
  /// The normal force of the rolling size mu_r |F| R_i (docs/design.md: Elastic) and of the Coulomb
  /// limit mu_s |F| (docs/design.md: Total); other choices need precision Double.
  ENormalForce rollingNormalForce = ENormalForce::Elastic;
  ENormalForce coulombNormalForce = ENormalForce::Total;
  EDampingStep dampingStep = EDampingStep::HalfStep;  ///< EndOfStep needs precision Double
  /// Re-sort the particle store by cell every this many neighbour-list rebuilds (locality only).
  int resortEvery = 1;
  /// Keep each contact's force magnitudes for World::Contacts (diagnostics and tests only).
  bool recordContacts = false;
};

/// Rayleigh time step T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), minimum over all sphere
/// components of all bodies (docs/design.md section 2). (unit: s)
double RayleighTimeStep(const SceneDesc& scene);

/// The step the scene asks for: dt if set, else dtRayleighFraction x RayleighTimeStep. (unit: s)
double SceneTimeStep(const SceneDesc& scene);

}  // namespace dem
