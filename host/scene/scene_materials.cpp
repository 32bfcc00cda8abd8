// Materials, interactions and the check that every pair of materials that can touch has an
// interaction (the kernel would otherwise have no restitution or friction for the pair).

#include <algorithm>
#include <optional>

#include "scene/scene_sections.h"
#include "scene/toml_reader.h"

namespace repose::detail {

namespace {

// Built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string temporaries.
std::string Quoted(std::string_view name) {
  std::string quoted(1, '"');
  quoted += EscapeControl(name);
  quoted += '"';
  return quoted;
}

std::string KnownMaterials(const dem::SceneDesc& scene) {
  if (scene.materials.empty()) return "the scene has no [materials]";
  std::string list = "the scene has ";
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    list += (i > 0 ? ", " : "") + scene.materials[i].name;
  }
  return list;
}

bool HasInteraction(const dem::SceneDesc& scene, int a, int b) {
  return std::any_of(scene.interactions.begin(), scene.interactions.end(), [&](const dem::InteractionDesc& i) {
    return (i.materialA == a && i.materialB == b) || (i.materialA == b && i.materialB == a);
  });
}

/// Something that can touch: the material and the key that names it, for the error message.
struct Toucher {
  int material;
  std::string what;
};

}  // namespace

int MaterialIndex(const dem::SceneDesc& scene, std::string_view name, const std::string& path) {
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (scene.materials[i].name == name) return static_cast<int>(i);
  }
  Fail(path, "unknown material " + Quoted(name) + " (" + KnownMaterials(scene) + ")");
}

void ReadMaterials(const toml::table* materials, dem::SceneDesc& outScene) {
  if (materials == nullptr) return;
  for (const auto& [key, node] : *materials) {  // toml++ keeps keys sorted: stable indices
    const std::string path = JoinPath("materials", key.str());
    const toml::table* table = node.as_table();
    if (table == nullptr) Fail(path, "must be a table of shear_modulus, poisson, density, got " + DescribeValue(node));
    TableReader reader(*table, path);
    dem::MaterialDesc material;
    material.name = std::string(key.str());
    material.shearModulus = reader.RequiredNumber("shear_modulus");
    CheckPositive(reader.KeyPath("shear_modulus"), material.shearModulus);
    material.poisson = reader.RequiredNumber("poisson");
    // nu = 0.5 makes (1 - nu^2)/E and E = 2G(1 + nu) degenerate for contact stiffness; below 0 is not a solid.
    CheckRange(reader.KeyPath("poisson"), material.poisson, 0.0, 0.5, "[)");
    material.density = reader.RequiredNumber("density");
    CheckPositive(reader.KeyPath("density"), material.density);
    reader.RejectUnknown();
    outScene.materials.push_back(std::move(material));
  }
}

void ReadInteractions(const toml::array* interactions, dem::SceneDesc& outScene) {
  if (interactions == nullptr) return;
  for (std::size_t i = 0; i < interactions->size(); ++i) {
    const std::string path = IndexPath("interactions", i);
    const toml::table* table = interactions->get(i)->as_table();
    if (table == nullptr) Fail(path, "must be a table ([[interactions]]), got " + DescribeValue(*interactions->get(i)));
    TableReader reader(*table, path);

    const toml::node* names = reader.Node("materials");
    if (names == nullptr) reader.Missing("materials");
    const toml::array* pair = names->as_array();
    const std::string namesPath = reader.KeyPath("materials");
    if (pair == nullptr || pair->size() != 2 || !pair->get(0)->is_string() || !pair->get(1)->is_string()) {
      Fail(namesPath, "must be two material names, e.g. [\"grain\", \"steel\"], got " + DescribeValue(*names));
    }
    dem::InteractionDesc interaction;
    interaction.materialA = MaterialIndex(outScene, pair->get(0)->as_string()->get(), namesPath);
    interaction.materialB = MaterialIndex(outScene, pair->get(1)->as_string()->get(), namesPath);
    for (std::size_t j = 0; j < i; ++j) {
      const dem::InteractionDesc& other = outScene.interactions[j];
      if ((other.materialA == interaction.materialA && other.materialB == interaction.materialB) ||
          (other.materialA == interaction.materialB && other.materialB == interaction.materialA)) {
        Fail(namesPath, "pair " + DescribeValue(*names) + " is already given in " + IndexPath("interactions", j));
      }
    }

    interaction.restitution = reader.RequiredNumber("restitution");
    // e = 0 would make the damping ratio ln(e)/sqrt(ln^2 e + pi^2) undefined (docs/design.md section 1).
    CheckRange(reader.KeyPath("restitution"), interaction.restitution, 0.0, 1.0, "(]");
    interaction.staticFriction = reader.RequiredNumber("static_friction");
    CheckNonNegative(reader.KeyPath("static_friction"), interaction.staticFriction);
    interaction.rollingFriction = reader.Number("rolling_friction").value_or(interaction.rollingFriction);
    CheckNonNegative(reader.KeyPath("rolling_friction"), interaction.rollingFriction);
    reader.RejectUnknown();
    outScene.interactions.push_back(interaction);
  }
}

void CheckInteractionCoverage(const SceneFile& file) {
  const dem::SceneDesc& scene = file.scene;
  // Bodies meet each other and every wall. A body material needs its pair with itself even with a
  // single body of it (the kernel's rule too): adding a second body must not need a new entry.
  std::vector<Toucher> movers;
  std::vector<Toucher> walls;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const int material = scene.bodies[b].material;
    const bool seen = std::any_of(movers.begin(), movers.end(), [&](const Toucher& t) { return t.material == material; });
    if (!seen) movers.push_back({material, IndexPath("bodies", b)});
  }
  for (std::size_t w = 0; w < scene.walls.size(); ++w) walls.push_back({scene.walls[w].material, IndexPath("walls", w)});
  if (file.repose) {
    // The protocol's grains meet each other, the floor and the tube.
    movers.push_back({file.repose->grainMaterial, "repose.grain_material"});
    walls.push_back({file.repose->floorMaterial, "repose.floor_material"});
    walls.push_back({file.repose->cylinderMaterial, "repose.cylinder_material"});
  }

  const auto require = [&](const Toucher& a, const Toucher& b) {
    if (HasInteraction(scene, a.material, b.material)) return;
    std::string pair(1, '[');
    pair += Quoted(scene.materials[a.material].name);
    pair += ", ";
    pair += Quoted(scene.materials[b.material].name);
    pair += ']';
    const std::string who = &a == &b ? a.what + " with itself" : a.what + " and " + b.what;
    Fail("interactions", "no entry for materials " + pair + ", which can touch (" + who + ")");
  };
  for (std::size_t i = 0; i < movers.size(); ++i) {
    for (std::size_t j = i; j < movers.size(); ++j) require(movers[i], movers[j]);
    for (const Toucher& wall : walls) require(movers[i], wall);
  }
}

}  // namespace repose::detail
