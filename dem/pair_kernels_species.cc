#include "kernel_table.h"
#include "pair_forces.h"

namespace fe2dem::dem
{
  PairKernel select_species_pair_kernel(unsigned bits)
  {
    return select_kernel<PairKernel, detail::PairForces, kSpecies, kSpecies>(bits);
  }
} // namespace fe2dem::dem
