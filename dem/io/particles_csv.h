#pragma once
// Particle tables as CSV: read a scene's explicit particles (x, y, z, radius and optionally
// vx, vy, vz, wx, wy, wz), write the final state (id, x, y, z, vx, vy, vz, wx, wy, wz, radius).
#include "../particles.h"

#include <string>
#include <vector>

namespace fe2dem::dem::io
{
  /// Columns are found by their header names; an optional `material` column (0, 1, ...) picks
  /// the density of each particle from `densities` (material 0 without it). Throws naming the
  /// file, line and column at fault.
  Particles read_particles_csv(const std::string &path, const std::vector<double> &densities);
  void write_particles_csv(const std::string &path, const Particles &particles);
} // namespace fe2dem::dem::io
