#include "fidelity/fidelity_plan.h"

#include <algorithm>

#include "common/input_error.h"
#include "common/text_format.h"
#include "scene/grain_sizes.h"
#include "scene/scene_file.h"

namespace repose {

namespace {

/// "[[x, y, z, r], ...]": the TOML array of repose.grain.spheres, to 12 digits as the other levels.
std::string SpheresToml(const std::vector<dem::ClumpSphere>& spheres) {
  std::string text = "[";
  for (const dem::ClumpSphere& s : spheres) {
    text += (text.size() > 1 ? ", [" : "[") + FormatG(s.offset.x, 12) + ", " + FormatG(s.offset.y, 12) + ", " +
            FormatG(s.offset.z, 12) + ", " + FormatG(s.radius, 12) + "]";
  }
  return text + "]";
}

FidelityVariant Single(std::string name, std::string knob, std::string set) {
  FidelityVariant v;
  v.name = std::move(name);
  v.knobs.push_back(std::move(knob));
  v.sets.push_back(std::move(set));
  return v;
}

/// The size knob's levels for `size` (none for one size).
void AddSizeVariants(const GrainSizeSpec& size, std::vector<FidelityVariant>& variants) {
  using EKind = GrainSizeSpec::EKind;
  if (size.kind == EKind::Sieve) {
    if (size.massFraction.size() < 2) return;
    // The class in which the cumulative mass passes one half.
    std::size_t k = 0;
    for (double below = 0.0; k + 1 < size.massFraction.size() && below + size.massFraction[k] < 0.5; ++k) {
      below += size.massFraction[k];
    }
    FidelityVariant v = Single("size1", "size", "repose.size.sieve_mm=[" + FormatG(size.sieveMm[k], 12) + ", " +
                                                    FormatG(size.sieveMm[k + 1], 12) + "]");
    v.sets.push_back("repose.size.mass_fraction=[1]");
    variants.push_back(v);
    return;
  }
  if (size.kind == EKind::Single) return;
  if (size.classes > 1) variants.push_back(Single("size1", "size", "repose.size.classes=1"));
  if (size.kind == EKind::Uniform) {
    const double middle = 0.5 * (size.min + size.max), half = 0.25 * (size.max - size.min);
    FidelityVariant v = Single("spread0.5", "size", "repose.size.min=" + FormatG(middle - half, 12));
    v.sets.push_back("repose.size.max=" + FormatG(middle + half, 12));
    variants.push_back(v);
  } else if (size.spread > 0.0) {
    variants.push_back(Single("spread0.5", "size", "repose.size.spread=" + FormatG(0.5 * size.spread, 12)));
  }
}

}  // namespace

std::vector<FidelityVariant> SingleKnobVariants(const SceneFile& reference) {
  std::vector<FidelityVariant> variants;
  FidelityVariant ref;
  ref.name = "reference";
  variants.push_back(ref);

  // An explicit simulation.dt has no Rayleigh fraction to vary.
  if (reference.scene.dt == 0.0) {
    for (const double f : {0.1, 0.4, 0.6, 0.8}) {
      if (f == reference.scene.dtRayleighFraction) continue;
      variants.push_back(Single("dt" + FormatG(f, 3), "dt", "simulation.dt_rayleigh_fraction=" + FormatG(f, 6)));
    }
  }
  if (reference.scene.precision != dem::EPrecision::Float) {
    variants.push_back(Single("float", "precision", "simulation.precision=float"));
  }
  if (reference.repose) {
    for (const double f : {0.4, 0.6, 0.8}) {
      variants.push_back(
          Single("scale" + FormatG(f, 3), "scale", "repose.scale=" + FormatG(f * reference.repose->scale, 12)));
    }
    const dem::MaterialDesc& grain = reference.scene.materials[static_cast<std::size_t>(reference.repose->grainMaterial)];
    const std::pair<double, const char*> moduli[] = {{1.0e7, "G1e7"}, {3.0e6, "G3e6"}, {1.0e6, "G1e6"}};
    for (const auto& [g, name] : moduli) {
      if (g >= grain.shearModulus) continue;  // a stiffer grain is not a cheaper setting
      variants.push_back(Single(name, "G", "materials." + grain.name + ".shear_modulus=" + FormatG(g, 6)));
    }
    // Coarse graining only when the grain's size is given by the radius (a count fixes the number
    // of grains, so the mass would grow as k^3 instead).
    if (reference.repose->count == 0) {
      for (const double k : {1.25, 1.5, 2.0}) {
        const std::vector<dem::ClumpSphere>& own = reference.repose->grainSpheres;
        FidelityVariant v = Single("cg" + FormatG(k, 3), "coarse",
                                   own.empty() ? "repose.sphere_radius=" + FormatG(k * reference.repose->sphereRadius, 12)
                                               : "repose.grain.spheres=" + SpheresToml(Scaled(own, k)));
        v.dScale = k;
        variants.push_back(v);
      }
    }
    AddSizeVariants(reference.repose->size, variants);
  }
  if (!reference.run.restSpeed) {
    // One level: at the paper's 2.5 s the grains' RMS speed is still about 0.02 m/s for two-sphere
    // grains and 0.1 m/s for spheres (strays roll on), so a lower threshold would never end a run.
    variants.push_back(Single("rest0.05", "rest", "simulation.rest_speed=0.05"));
  }
  return variants;
}

std::vector<FidelityVariant> SelectVariants(const std::vector<FidelityVariant>& all, const std::vector<std::string>& names) {
  if (names.empty()) return all;
  std::vector<FidelityVariant> chosen{all.front()};  // the reference, always
  for (const std::string& name : names) {
    if (name == "reference") continue;
    const auto found = std::find_if(all.begin(), all.end(), [&](const FidelityVariant& v) { return v.name == name; });
    if (found == all.end()) {
      std::string known;
      for (std::size_t i = 1; i < all.size(); ++i) known += (i > 1 ? ", " : "") + all[i].name;
      throw InputError("--variants: no variant \"" + name + "\" for this scene; the ladder has " + known);
    }
    if (std::none_of(chosen.begin(), chosen.end(), [&](const FidelityVariant& v) { return v.name == name; })) {
      chosen.push_back(*found);
    }
  }
  return chosen;
}

FidelityVariant Combine(const std::vector<const FidelityVariant*>& parts) {
  FidelityVariant v;
  v.combination = true;
  for (const FidelityVariant* part : parts) {
    v.dScale *= part->dScale;
    v.name += (v.name.empty() ? "" : "+") + part->name;
    v.knobs.insert(v.knobs.end(), part->knobs.begin(), part->knobs.end());
    v.sets.insert(v.sets.end(), part->sets.begin(), part->sets.end());
  }
  return v;
}

std::string SetsText(const std::vector<std::string>& sets) {
  std::string text;
  for (const std::string& s : sets) {
    if (!text.empty()) text += ' ';
    text += "--set ";
    text += s;
  }
  return text;
}

}  // namespace repose
