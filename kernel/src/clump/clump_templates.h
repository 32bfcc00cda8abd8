#pragma once
/// The distinct clump shapes of a scene, registered once as templates (as DEM-Engine's clump
/// types): each (shape, material) gets its mass properties computed once, and every body of that
/// shape and material refers to its template by index, wherever it stands in the scene (a fill of
/// ten thousand identical grains costs one evaluation, a mix of a few shapes a few). Setup only:
/// it allocates; the world copies the templates into its table (ClumpTemplateTable), which its
/// bodies and their spheres index at run time.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "clump/mass_properties.h"
#include "dem/scene_desc.h"

namespace dem {

class ClumpTemplates {
 public:
  struct Template {
    std::vector<ClumpSphere> shape;
    int material = -1;
    MassProperties props;
  };

  /// The index of the template of `shape` in `material` (of `density`), registered on first sight
  /// with its mass properties. Two shapes are one when their spheres compare equal, radius and
  /// offset, in order.
  std::size_t Register(const std::vector<ClumpSphere>& shape, int material, double density);
  /// The same without the mass properties (props stays empty): what counting a scene's templates
  /// and their spheres needs (the layout), without the integrals.
  std::size_t RegisterShape(const std::vector<ClumpSphere>& shape, int material);

  const Template& operator[](std::size_t index) const { return mTemplates[index]; }
  std::size_t Count() const { return mTemplates.size(); }
  /// The component spheres of all the templates.
  std::size_t SphereCount() const { return mSphereCount; }

 private:
  std::size_t Find(const std::vector<ClumpSphere>& shape, int material, std::uint64_t key) const;
  std::size_t Add(const std::vector<ClumpSphere>& shape, int material, std::uint64_t key, const MassProperties& props);

  std::vector<Template> mTemplates;
  std::size_t mSphereCount = 0;
  std::unordered_multimap<std::uint64_t, std::size_t> mByKey;  ///< key: a hash of shape and material
};

}  // namespace dem
