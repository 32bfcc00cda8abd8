#include "pile/dump_pile.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/exit_codes.h"
#include "common/input_error.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

/// The column of `name` among the ATOMS header's, or -1.
int ColumnOf(const std::vector<std::string>& columns, const std::string& name) {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return static_cast<int>(k);
  return -1;
}

}  // namespace

std::vector<PileSphere> ReadDumpSpheres(const std::string& path, std::int64_t& outGrains) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the dump file");
  std::vector<PileSphere> spheres;
  std::map<long long, std::int64_t> grainOfMol;
  std::string line;
  long long lineNo = 0;
  int columnCount = 0, cx = -1, cy = -1, cz = -1, cr = -1, cmol = -1;
  bool inAtoms = false;
  const auto fail = [&](const std::string& what) { throw InputError(path + ":" + std::to_string(lineNo) + ": " + what); };
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.rfind("ITEM:", 0) == 0) {
      inAtoms = line.rfind("ITEM: ATOMS", 0) == 0;
      if (!inAtoms) continue;
      // A later snapshot replaces an earlier one: the last is the final state.
      spheres.clear(), grainOfMol.clear();
      std::istringstream header(line.substr(11));
      std::vector<std::string> columns;
      for (std::string c; header >> c;) columns.push_back(c);
      columnCount = static_cast<int>(columns.size());
      cx = ColumnOf(columns, "x"), cy = ColumnOf(columns, "y"), cz = ColumnOf(columns, "z");
      cr = ColumnOf(columns, "radius"), cmol = ColumnOf(columns, "mol");
      if (cx < 0 || cy < 0 || cz < 0 || cr < 0) fail("the ATOMS columns must include x, y, z and radius");
      continue;
    }
    if (!inAtoms || line.empty()) continue;
    std::istringstream row(line);
    std::vector<double> v;
    for (double value; row >> value;) v.push_back(value);
    if (static_cast<int>(v.size()) != columnCount)
      fail("expected " + std::to_string(columnCount) + " numbers, got " + std::to_string(v.size()));
    PileSphere s{v[static_cast<std::size_t>(cx)], v[static_cast<std::size_t>(cy)], v[static_cast<std::size_t>(cz)],
                 v[static_cast<std::size_t>(cr)], static_cast<std::int64_t>(spheres.size())};
    if (cmol >= 0) {
      const auto mol = static_cast<long long>(v[static_cast<std::size_t>(cmol)]);
      s.grain = grainOfMol.emplace(mol, static_cast<std::int64_t>(grainOfMol.size())).first->second;
    }
    spheres.push_back(s);
  }
  if (spheres.empty()) throw InputError(path + ": no ITEM: ATOMS snapshot with any sphere");
  outGrains = cmol >= 0 ? static_cast<std::int64_t>(grainOfMol.size()) : static_cast<std::int64_t>(spheres.size());
  return spheres;
}

int RunPile(const PileOptions& options) {
  const std::string& dumpPath = options.dumpPath;
  const SceneFile file = options.scenePath.empty()
                             ? ParseSceneText(DefaultSceneText(), "paper_repose.toml", options.overrides)
                             : LoadSceneFile(options.scenePath, options.overrides);
  if (!file.repose) throw InputError(options.scenePath + ": has no [repose] table, which holds the pile rule's gap ratio");
  std::int64_t grains = 0;
  const std::vector<PileSphere> spheres = ReadDumpSpheres(dumpPath, grains);
  const PileAngles a = MeasurePileAngles(spheres, grains, file.repose->pileGapRatio);
  nlohmann::ordered_json out;
  out["dump"] = dumpPath;
  out["spheres"] = spheres.size();
  out["grains"] = grains;
  out["pile_gap_ratio"] = file.repose->pileGapRatio;
  out["alpha_deg"] = a.alphaDeg;
  out["alpha_x_deg"] = a.alphaXDeg;
  out["alpha_z_deg"] = a.alphaZDeg;
  out["alpha_fit_deg"] = a.fitRings >= 3 ? nlohmann::ordered_json(a.alphaFitDeg) : nlohmann::ordered_json();
  out["alpha_top_deg"] = a.alphaTopDeg;
  out["pile_height_m"] = a.yMax;
  out["pile_grains"] = a.pileGrains;
  out["excluded_grains"] = a.excludedGrains;
  std::printf("%s\n", out.dump(2).c_str());
  return cExitOk;
}

}  // namespace repose
