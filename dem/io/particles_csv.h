#pragma once
// Particle tables as CSV: read a scene's explicit particles (x, y, z, radius and optionally
// vx, vy, vz, wx, wy, wz), write the final state (id, x, y, z, vx, vy, vz, wx, wy, wz, radius).
#include "../particles.h"

#include <string>

namespace fe2dem::dem::io
{
  /// Columns are found by their header names; throws naming the file, line and column at fault.
  Particles read_particles_csv(const std::string &path, double density);
  void write_particles_csv(const std::string &path, const Particles &particles);
} // namespace fe2dem::dem::io
