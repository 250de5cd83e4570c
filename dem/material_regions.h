#pragma once
// Materials given by place: every particle whose centre lies in a box takes that box's
// material (and its density). The boxes are fractions of the sample's extent (the particles'
// bounding box, radii included), so they can be set before the size of a prepared sample is
// known: a notch cut into a prepared sample as a non-adhesive second material, or a band of
// healing agent.
#include "particles.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::dem
{
  struct MaterialRegion
  {
    std::uint8_t material = 0;
    Vec3 lower = Vec3::Zero(), upper = Vec3::Ones(); ///< fractions of the sample's extent
  };

  /// Gives the particles inside each region (in order: a later region wins) its material and
  /// that material's density (densities[m]); returns how many particles lie in some region.
  /// Throws std::invalid_argument for a material without a density.
  std::size_t assign_material_regions(Particles &particles,
                                      const std::vector<MaterialRegion> &regions,
                                      const std::vector<double> &densities);

  /// Parses "m: x0, y0, z0, x1, y1, z1; m: ..." (lower and upper corners, fractions in [0, 1]);
  /// throws std::invalid_argument naming the malformed region and the expected form.
  std::vector<MaterialRegion> parse_material_regions(const std::string &text);
} // namespace fe2dem::dem
