#pragma once
// Builds the table of all compiled kernel variants, indexed by their effect bits.
#include "contact_law.h"

#include <array>
#include <utility>

namespace fe2dem::dem
{
  template <class Fn, template <unsigned> class Kernel, unsigned Offset, std::size_t... Bits>
  constexpr std::array<Fn, sizeof...(Bits)> make_kernel_table(std::index_sequence<Bits...>)
  {
    return {&Kernel<Offset + unsigned(Bits)>::run...};
  }

  /// The kernel compiled for Offset + `bits`, one of `Variants` (all bit combinations below
  /// Variants). The offset lets a second translation unit compile a bit's half of the variants
  /// (each unit's size decides what GCC inlines).
  template <class Fn, template <unsigned> class Kernel, std::size_t Variants, unsigned Offset = 0>
  Fn select_kernel(unsigned bits)
  {
    static constexpr auto table =
        make_kernel_table<Fn, Kernel, Offset>(std::make_index_sequence<Variants>{});
    return table.at(bits);
  }
} // namespace fe2dem::dem
