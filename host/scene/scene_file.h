#pragma once
/// A scene file (TOML, docs/design.md section 6) turned into the kernel's SceneDesc plus the host's own
/// settings. Parsing is strict: unknown keys, out-of-range values and missing material pairs are
/// InputErrors naming the dotted key, so that a typo never silently changes a run.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/scene_desc.h"

namespace repose {

/// [simulation] settings that belong to the run loop rather than the kernel.
struct RunSettings {
  double duration = 0.0;    ///< simulated time to run (unit: s)
  std::uint64_t seed = 1;   ///< seed of every random choice the host makes (the fill)
  int threads = 1;          ///< worker threads (also in SceneDesc::threads); default: all cores
  /// simulation.rest_speed: end the run early once the grains' RMS speed sqrt(2 E_kin / M) has
  /// stayed below this for rest_window (in a repose test: only after the tube has cleared every
  /// grain). Empty: always run the whole duration (unit: m/s).
  std::optional<double> restSpeed;
  double restWindow = 0.1;  ///< simulation.rest_window (unit: s)
  /// simulation.allow_initial_overlap: accept [[bodies]] that start overlapping by more than
  /// detail::cMaxInitialOverlapRatio of the smaller radius (on purpose; the watchdog still runs).
  bool allowInitialOverlap = false;
};

/// [repose.size]: how the grains' sizes spread (docs/repose-test.md, "The grain and its sizes"). Each
/// kind becomes a few size classes, each one scale factor of the grain: one template each.
struct GrainSizeSpec {
  enum class EKind { Single, Sieve, Uniform, Lognormal };
  EKind kind = EKind::Single;        ///< Single: every grain as given
  std::vector<double> sieveMm;       ///< sieve apertures, ascending (unit: mm)
  std::vector<double> massFraction;  ///< mass retained between consecutive sieves (sums to 1)
  double min = 0.0;                  ///< smallest scale factor (uniform; lognormal: truncation, 0 = none)
  double max = 0.0;                  ///< largest scale factor (uniform; lognormal: truncation, 0 = none)
  double median = 1.0;               ///< lognormal: median scale factor
  double spread = 0.0;               ///< lognormal: standard deviation of the log of the scale factor
  int classes = 8;                   ///< uniform and lognormal: classes of equal number
};

/// [repose]: the paper's test (docs/design.md section 4). Defaults are the paper's values.
struct ReposeSettings {
  double d = 0.0;                  ///< centre distance of a grain's two spheres (unit: m); 0 = one sphere
  double sphereRadius = 0.0038;    ///< R of each sphere of a grain (unit: m)
  /// [repose.grain].spheres: the grain in its own frame; empty: the two spheres of d and sphereRadius.
  std::vector<dem::ClumpSphere> grainSpheres;
  GrainSizeSpec size;              ///< [repose.size]
  double cylinderDiameter = 0.2;   ///< inner diameter of the tube (unit: m)
  double cylinderHeight = 0.75;    ///< (unit: m)
  double totalMass = 5.56;         ///< mass of all grains (unit: kg); used when count == 0
  std::int64_t count = 0;          ///< number of grains; 0 = derive it from totalMass
  double settleTime = 0.6;         ///< the tube starts lifting at this time (unit: s)
  double liftSpeed = 0.11;         ///< (unit: m/s)
  double pileGapRatio = 0.1;       ///< surface gap that links grains into the pile, in sphere radii (unit: 1)
  /// Scales the tube's diameter and height and the fill (mass x scale^3) together, keeping the grain:
  /// the test is nearly invariant to rig size at fixed particle size, so small runs are quick checks.
  double scale = 1.0;
  int grainMaterial = -1;          ///< index into SceneDesc::materials ("grain" by default)
  int cylinderMaterial = -1;       ///< index into SceneDesc::materials ("steel" by default)
  int floorMaterial = -1;          ///< index into SceneDesc::materials ("concrete" by default)
};

/// [output].
struct OutputSettings {
  std::optional<double> traceInterval;  ///< write trace.csv at this interval (unit: s)
  std::vector<double> vtkTimes;         ///< write a ParaView snapshot at these times, ascending (unit: s)
  std::optional<double> vtkInterval;    ///< and one every this often from t = 0 (unit: s)
  /// DIR/checkpoint.bin every this much simulated time (unit: s), and/or wall time (unit: s); a run
  /// stopped by SIGINT or SIGTERM writes one in any case.
  std::optional<double> checkpointInterval;
  std::optional<double> checkpointWallInterval;
};

/// Everything a scene file says. A scene with `repose` set runs the repose protocol (which makes its
/// own grains, floor and tube; [[walls]] in such a file are extra walls); otherwise it runs the
/// explicit bodies and walls of `scene` for run.duration.
struct SceneFile {
  dem::SceneDesc scene;
  RunSettings run;
  std::optional<ReposeSettings> repose;
  OutputSettings output;
  std::string effectiveToml;  ///< the scene as parsed, with overrides applied (for DIR/scene.toml)
  std::string checkpointToml; ///< effectiveToml without simulation.threads: what a checkpoint's scene hash covers
};

/// Parses scene text. `sourceName` prefixes syntax errors ("scene.toml:12:5: TOML syntax error: ...").
/// Each override is "KEY=VALUE" with KEY a dotted path (`materials.grain.density`, `bodies[0].radius`)
/// applied to the TOML before it is converted. Throws InputError.
SceneFile ParseSceneText(std::string_view text, std::string_view sourceName,
                         const std::vector<std::string>& overrides = {});

/// Reads and parses a scene file. Throws InputError (also when the file cannot be read).
SceneFile LoadSceneFile(const std::string& path, const std::vector<std::string>& overrides = {});

/// The paper's scene (host/scenes/paper_repose.toml, embedded in the program).
std::string_view DefaultSceneText();

}  // namespace repose
