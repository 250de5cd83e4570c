#pragma once
// The raw arrays one pass over a pair list reads and writes. Both pair loops (pair_forces.h, one
// pair at a time; pair_lanes.h, four at a time) take them from here, once per pass.

#include "neighbour_list.h"
#include "particles.h"

#include <cstdint>

namespace fe2dem::dem::detail
{
  /// Held by value in the loop, so that its force stores cannot alias the pointers (through
  /// the vectors' members the compiler would reload them after every store).
  template <class Law>
  struct PairArrays
  {
    typename Law::HistoryArrays h;
    const std::uint32_t *list_i, *list_j;
    const Image *image;
    const Vec3 *x, *v, *w;
    const double *a, *inv_a;
    Vec3 *f, *t;
  };

  template <class Law>
  PairArrays<Law> pair_arrays(PairList &list, Particles &P)
  {
    return {Law::history_arrays(list.history),
            list.i.data(),
            list.j.data(),
            list.image.data(),
            P.position.data(),
            P.velocity.data(),
            P.spin.data(),
            P.radius.data(),
            P.inv_radius.data(),
            P.force.data(),
            P.torque.data()};
  }
} // namespace fe2dem::dem::detail
