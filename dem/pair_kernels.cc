#include "kernel_table.h"
#include "pair_forces.h"

namespace fe2dem::dem
{
  /// The species half of the variants (pair_kernels_species.cc).
  PairKernel select_species_pair_kernel(unsigned bits);

  PairKernel select_pair_kernel(const Effects &effects, bool measure, bool periodic, bool species)
  {
    const unsigned bits = effect_bits(effects, measure) | (periodic ? kPeriodic : 0);
    return species ? select_species_pair_kernel(bits)
                   : select_kernel<PairKernel, detail::PairForces, kSpecies>(bits);
  }
} // namespace fe2dem::dem
