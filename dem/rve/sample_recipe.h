#pragma once
// Everything that makes a prepared periodic sample -- the loose gas, the contact law, the run
// settings and the preparation -- and the two things done with it: a key that changes with any
// input (the name of a cached sample file) and the preparation itself, saved as a material point.
// `fe2dem curves` and the FE^2 material both prepare their samples through it.
#include "../generate.h"
#include "material_point.h"
#include "preparation.h"

#include <cstdint>
#include <iosfwd>
#include <string>

namespace fe2dem::dem::rve
{
  struct SampleRecipe
  {
    PackingSpec packing; ///< count and seed are set per sample
    PreparationSettings preparation;
    RveScene scene;                ///< time_step 0: time_step_fraction of tc
    double time_step_fraction = 0; ///< of the shortest contact time, on the stiffest adhesion
    double skin_in_radii = 0;      ///< neighbour skin in smallest radii
  };

  /// 8 hex digits of an FNV-1a hash of every input of the preparation and of its version.
  std::string recipe_key(const SampleRecipe &recipe, std::size_t count, std::uint64_t seed);

  /// Generates, sinters and relaxes one sample of @p count spheres with @p seed, saves it as a
  /// material point at @p file (atomically) and reports the preparation on @p log.
  void prepare_sample(const SampleRecipe &recipe, std::size_t count, std::uint64_t seed,
                      const std::string &file, std::ostream &log);
} // namespace fe2dem::dem::rve
