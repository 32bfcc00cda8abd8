#pragma once
/// The fidelity map's variants: the scene as given (the reference) and cheaper settings of it, one
/// knob at a time (the ladder), then combinations of the knobs that kept the angle. Each variant is
/// a list of `--set KEY=VALUE` overrides, so a pick is a setting a user can pass to `repose run`.

#include <cstdint>
#include <string>
#include <vector>

namespace repose {

struct SceneFile;

/// One setting of the scene.
struct FidelityVariant {
  std::string name;               ///< "reference", "dt0.4", "G1e6+dt0.4"
  std::vector<std::string> knobs; ///< the knobs it turns: "dt", "precision", "scale", "G", "rest"
  std::vector<std::string> sets;  ///< its --set KEY=VALUE overrides, after the user's
  bool combination = false;       ///< planned from the single-knob results
  /// Factor on the case's d (coarse graining scales the grain, both its radius and its d): the
  /// case at d of the map runs with repose.d = dScale x d, and the map reports it at d. For a scene
  /// of its own grain, the factor its spheres are scaled by (it has no d to set).
  double dScale = 1.0;
};

/// The single-knob ladder for `reference` (the scene as given, with the user's overrides):
///   dt         simulation.dt_rayleigh_fraction 0.1, 0.4, 0.6, 0.8 (the paper's is 0.25)
///   precision  simulation.precision = "float"
///   scale      repose.scale x 0.4, 0.6, 0.8 (the grain stays; the tube and the mass shrink)
///   G          the grain's shear modulus 1e7, 3e6, 1e6 Pa (the Rayleigh step grows as 1/sqrt(G))
///   rest       simulation.rest_speed 0.05 m/s (end when the grains rest, not at the duration)
///   coarse     grains scaled up by k = 1.25, 1.5, 2 in the same rig ("cg1.25"): repose.sphere_radius
///              x k and (dScale) repose.d x k, the shape kept; the total mass stays, so the count
///              falls as k^-3, and the Rayleigh step and the default skin (0.2 x the smallest
///              radius) grow as k: a run costs about k^-4 of the reference's. A scene of its own grain
///              scales repose.grain.spheres instead, every offset and radius x k (the same shape).
///   size       only for a scene with [repose.size]: "size1", one size class (uniform and lognormal:
///              classes = 1, the median by number; sieve: the class holding the mass median alone),
///              and "spread0.5", half the spread (uniform: min and max halfway to their middle;
///              lognormal: spread / 2). The smallest sphere sets the step and the largest the cells,
///              so a narrower spread is cheaper; the map says what the angle loses by it.
/// Levels equal to the reference's own are left out. The reference comes first.
std::vector<FidelityVariant> SingleKnobVariants(const SceneFile& reference);

/// Keeps the reference and the variants named in `names` (all when empty); throws InputError
/// naming an unknown one and listing the known.
std::vector<FidelityVariant> SelectVariants(const std::vector<FidelityVariant>& all, const std::vector<std::string>& names);

/// A variant with the knobs of all `parts` (their names joined by '+').
FidelityVariant Combine(const std::vector<const FidelityVariant*>& parts);

/// "--set a=1 --set b=2".
std::string SetsText(const std::vector<std::string>& sets);

}  // namespace repose
