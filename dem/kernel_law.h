#pragma once
// One contact law as the force kernels read it: its parameters and the constants derived from
// them that a kernel would otherwise recompute, dividing, at every contact.
#include "contact_parameters.h"
#include "normal_luding.h"

namespace fe2dem::dem
{
  struct KernelLaw
  {
    ContactParameters p;
    /// 1/delta_max* = this * (1/a_i + 1/a_j) (this * 1/a_i at a wall); plastic laws only.
    double inv_delta_max_star_per_curvature = 0;

    KernelLaw() = default;
    explicit KernelLaw(const ContactParameters &law)
        : p(law)
        , inv_delta_max_star_per_curvature(
              law.plastic()
                  ? luding_inverse_delta_max_star_per_curvature(law.k1, law.k2_max, law.phi_f)
                  : 0)
    {
    }
  };
} // namespace fe2dem::dem
