// ParseSceneText: TOML text -> overrides -> SceneFile. The order of the sections matters only in
// that materials come first, so every later section can turn material names into indices.

#include "scene/scene_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/input_error.h"
#include "scene/scene_overrides.h"
#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose {

namespace {

using detail::CheckPositive;
using detail::CheckRange;
using detail::CheckNonNegative;
using detail::Fail;
using detail::FormatNumber;
using detail::TableReader;

/// Top-level sections, in the order the converters read them.
constexpr std::string_view cSections[] = {"materials", "interactions", "simulation", "model", "bodies",
                                          "walls",     "repose",       "output"};

/// Largest thread count accepted; more is a typo, not a machine.
constexpr std::int64_t cMaxThreads = 4096;

/// A rolling_lever value ([model], or [simulation], which also takes it).
dem::ERollingLever RollingLeverOf(const TableReader& reader, const std::string& lever) {
  if (lever == "body") return dem::ERollingLever::Body;
  if (lever != "sphere")
    Fail(reader.KeyPath("rolling_lever"), "must be \"sphere\" or \"body\", got \"" + detail::EscapeControl(lever) + "\"");
  return dem::ERollingLever::Sphere;
}

/// [simulation]. A key left out keeps the kernel's default (dem::SceneDesc), the one place it is written.
void ReadSimulation(const toml::table& table, SceneFile& file) {
  TableReader reader(table, "simulation");
  dem::SceneDesc& scene = file.scene;
  file.run.duration = reader.RequiredNumber("duration");
  CheckPositive(reader.KeyPath("duration"), file.run.duration);

  const std::optional<double> dt = reader.Number("dt");
  const std::optional<double> fraction = reader.Number("dt_rayleigh_fraction");
  if (dt && fraction) Fail(reader.KeyPath("dt"), "give dt or dt_rayleigh_fraction, not both");
  if (dt) {
    CheckPositive(reader.KeyPath("dt"), *dt);
    scene.dt = *dt;
  } else {
    scene.dt = 0.0;  // the kernel then uses the fraction of the Rayleigh step
    if (fraction) scene.dtRayleighFraction = *fraction;
    CheckRange(reader.KeyPath("dt_rayleigh_fraction"), scene.dtRayleighFraction, 0.0, 1.0, "(]");
  }

  scene.gravity = reader.Vector("gravity").value_or(scene.gravity);

  const std::int64_t seed = reader.Integer("seed").value_or(1);
  if (seed < 0) Fail(reader.KeyPath("seed"), "must be >= 0, got " + std::to_string(seed));
  file.run.seed = static_cast<std::uint64_t>(seed);

  const std::int64_t allCores = std::max<std::int64_t>(1, std::thread::hardware_concurrency());
  const std::int64_t threads = reader.Integer("threads").value_or(allCores);
  if (threads < 1 || threads > cMaxThreads) {
    Fail(reader.KeyPath("threads"), "must be in [1, " + std::to_string(cMaxThreads) + "], got " + std::to_string(threads));
  }
  file.run.threads = static_cast<int>(threads);
  scene.threads = file.run.threads;

  scene.skin = reader.Number("skin").value_or(scene.skin);
  CheckNonNegative(reader.KeyPath("skin"), scene.skin);

  if (const std::optional<std::string> precision = reader.String("precision")) {
    if (*precision == "float") scene.precision = dem::EPrecision::Float;
    else if (*precision == "double") scene.precision = dem::EPrecision::Double;
    else Fail(reader.KeyPath("precision"), "must be \"double\" or \"float\", got \"" + detail::EscapeControl(*precision) + "\"");
  }

  file.run.restSpeed = reader.Number("rest_speed");
  if (file.run.restSpeed) CheckPositive(reader.KeyPath("rest_speed"), *file.run.restSpeed);
  if (const std::optional<double> window = reader.Number("rest_window")) {
    if (!file.run.restSpeed) Fail(reader.KeyPath("rest_window"), "needs simulation.rest_speed (the speed the grains rest below)");
    CheckPositive(reader.KeyPath("rest_window"), *window);
    file.run.restWindow = *window;
  }

  if (const toml::node* allow = reader.Node("allow_initial_overlap")) {
    if (!allow->is_boolean())
      Fail(reader.KeyPath("allow_initial_overlap"), "must be true or false, got " + detail::DescribeValue(*allow));
    file.run.allowInitialOverlap = allow->as_boolean()->get();
  }

  if (const std::optional<std::string> lever = reader.String("rolling_lever")) scene.rollingLever = RollingLeverOf(reader, *lever);
  reader.RejectUnknown();
}

/// [model]: the choices in which DEM codes differ (defaults: docs/design.md). rolling_lever is also
/// read from [simulation] (one of the two, not both).
void ReadModel(const toml::table& table, const toml::table& simulation, dem::SceneDesc& scene) {
  TableReader reader(table, "model");
  if (const std::optional<std::string> rolling = reader.String("rolling")) {
    if (*rolling == "liggghts_cdt") scene.rollingModel = dem::ERollingModel::RelativeSpin;
    else if (*rolling == "edem_cdt") scene.rollingModel = dem::ERollingModel::OwnSpin;
    else Fail(reader.KeyPath("rolling"), "must be \"edem_cdt\" or \"liggghts_cdt\", got \"" + detail::EscapeControl(*rolling) + "\"");
  }
  const auto normalForce = [&](const char* key, dem::ENormalForce fallback) {
    const std::optional<std::string> value = reader.String(key);
    if (!value) return fallback;
    if (*value == "elastic") return dem::ENormalForce::Elastic;
    if (*value == "total") return dem::ENormalForce::Total;
    Fail(reader.KeyPath(key), "must be \"elastic\" (the Hertz part) or \"total\" (with the damping), got \"" +
                                  detail::EscapeControl(*value) + "\"");
  };
  scene.rollingNormalForce = normalForce("rolling_normal_force", scene.rollingNormalForce);
  scene.coulombNormalForce = normalForce("coulomb_normal_force", scene.coulombNormalForce);
  if (const std::optional<std::string> damping = reader.String("damping_step")) {
    if (*damping == "end_of_step") scene.dampingStep = dem::EDampingStep::EndOfStep;
    else if (*damping == "half_step") scene.dampingStep = dem::EDampingStep::HalfStep;
    else Fail(reader.KeyPath("damping_step"),
              "must be \"half_step\" or \"end_of_step\", got \"" + detail::EscapeControl(*damping) + "\"");
  }
  if (const std::optional<std::string> lever = reader.String("rolling_lever")) {
    if (simulation.contains("rolling_lever"))
      Fail(reader.KeyPath("rolling_lever"), "given twice: also as simulation.rolling_lever, its old key; keep one");
    scene.rollingLever = RollingLeverOf(reader, *lever);
  }
  reader.RejectUnknown();
}

void ReadOutput(const toml::table& table, OutputSettings& outOutput) {
  TableReader reader(table, "output");
  outOutput.traceInterval = reader.Number("trace_interval");
  if (outOutput.traceInterval) CheckPositive(reader.KeyPath("trace_interval"), *outOutput.traceInterval);
  outOutput.vtkInterval = reader.Number("vtk_interval");
  if (outOutput.vtkInterval) CheckPositive(reader.KeyPath("vtk_interval"), *outOutput.vtkInterval);
  outOutput.checkpointInterval = reader.Number("checkpoint_interval");
  if (outOutput.checkpointInterval) CheckPositive(reader.KeyPath("checkpoint_interval"), *outOutput.checkpointInterval);
  outOutput.checkpointWallInterval = reader.Number("checkpoint_wall_interval");
  if (outOutput.checkpointWallInterval) {
    CheckPositive(reader.KeyPath("checkpoint_wall_interval"), *outOutput.checkpointWallInterval);
  }
  if (const toml::node* times = reader.Node("vtk_times")) {
    const toml::array* array = times->as_array();
    const std::string path = reader.KeyPath("vtk_times");
    if (array == nullptr) Fail(path, "must be an array of times in s, e.g. [0.6, 2.5]");
    outOutput.vtkTimes = detail::NumberArray(*times, path, array->size());
    for (std::size_t k = 0; k < outOutput.vtkTimes.size(); ++k) {
      const double t = outOutput.vtkTimes[k];
      if (t < 0.0 || (k > 0 && t <= outOutput.vtkTimes[k - 1]))
        Fail(path, "must be ascending times >= 0, got " + FormatNumber(t) + " at [" + std::to_string(k) + "]");
    }
  }
  reader.RejectUnknown();
}

/// Checks that span sections: what the scene runs, and the repose timing against the duration.
void CheckWholeScene(const SceneFile& file) {
  if (file.repose) {
    if (!file.scene.bodies.empty()) {
      Fail("bodies", "a scene with [repose] makes its own grains; remove [[bodies]] or [repose]");
    }
    if (!(file.repose->settleTime < file.run.duration)) {
      Fail("repose.settle_time", "must be < simulation.duration (" + FormatNumber(file.run.duration) + "), got " +
                                     FormatNumber(file.repose->settleTime));
    }
  } else if (file.scene.bodies.empty()) {
    Fail("bodies", "the scene has no [[bodies]] and no [repose] section: nothing to run");
  }
  detail::CheckInteractionCoverage(file);
  detail::CheckScenePhysics(file);
}

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

SceneFile ParseSceneText(std::string_view text, std::string_view sourceName, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, sourceName);
  } catch (const toml::parse_error& error) {
    const toml::source_position where = error.source().begin;
    throw InputError(std::string(sourceName) + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                     ": TOML syntax error: " + OneLine(std::string(error.description())));
  }
  detail::ApplyOverrides(root, overrides);

  // Unknown sections first, so that a misspelt [simulaton] is reported as such and not as a
  // missing simulation.duration.
  TableReader top(root, "");
  for (const std::string_view section : cSections) top.Node(section);
  top.RejectUnknown();

  SceneFile file;
  static const toml::table cEmpty;
  detail::ReadMaterials(top.Table("materials"), file.scene);
  detail::ReadInteractions(top.Array("interactions"), file.scene);
  const toml::table* simulation = top.Table("simulation");
  ReadSimulation(simulation != nullptr ? *simulation : cEmpty, file);
  const toml::table* model = top.Table("model");
  ReadModel(model != nullptr ? *model : cEmpty, simulation != nullptr ? *simulation : cEmpty, file.scene);
  detail::ReadBodies(top.Array("bodies"), file.scene);
  detail::ReadWalls(top.Array("walls"), file.scene);
  if (const toml::table* repose = top.Table("repose")) file.repose = detail::ReadRepose(*repose, file.scene);
  const toml::table* output = top.Table("output");
  ReadOutput(output != nullptr ? *output : cEmpty, file.output);
  CheckWholeScene(file);

  std::ostringstream effective;
  effective << toml::toml_formatter(root) << "\n";
  file.effectiveToml = effective.str();
  // The scene a checkpoint belongs to: the same but for the thread count, which changes no bit.
  if (toml::table* sim = root["simulation"].as_table()) sim->erase("threads");
  std::ostringstream bits;
  bits << toml::toml_formatter(root) << "\n";
  file.checkpointToml = bits.str();
  return file;
}

SceneFile LoadSceneFile(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path + ": cannot read the scene file (" +
                     (std::filesystem::exists(path, error) ? "not a regular file" : "no such file") + ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(path + ": cannot read the scene file (" + std::strerror(errno) + ")");
  return ParseSceneText(text.str(), path, overrides);
}

}  // namespace repose
