#pragma once
// The velocity Verlet half kicks over all particles, in the force loops' two encodings
// (kernel_isa.h: the same operations, so the same results bit for bit).
#include "particles.h"

namespace fe2dem::dem
{
  /// v += half inv_m f and w += half inv_I t for every particle, then x += dt v where `drift`
  /// (a walled scene: a periodic cell moves its particles itself); returns the largest |v|^2.
  double kick_and_drift(Particles &P, double half, double dt, bool drift, bool avx2);

  /// v += half inv_m f and w += half inv_I t for every particle.
  void kick(Particles &P, double half, bool avx2);
} // namespace fe2dem::dem
