#pragma once
// Builds the table of all compiled kernel variants, indexed by their effect bits.
#include "contact_law.h"

#include <array>
#include <utility>

namespace fe2dem::dem
{
  template <class Fn, template <unsigned> class Kernel, std::size_t... Bits>
  constexpr std::array<Fn, sizeof...(Bits)> make_kernel_table(std::index_sequence<Bits...>)
  {
    return {&Kernel<unsigned(Bits)>::run...};
  }

  template <class Fn, template <unsigned> class Kernel>
  Fn select_kernel(const Effects &effects, bool measure)
  {
    static constexpr auto table =
        make_kernel_table<Fn, Kernel>(std::make_index_sequence<kAllEffectBits>{});
    return table[effect_bits(effects, measure)];
  }
} // namespace fe2dem::dem
