#pragma once
// Particle snapshots for ParaView: one binary VTU (points with radius, material, velocity, spin,
// force and contact count) per snapshot and a PVD collection that lists them with their times.
#include "../particles.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::dem::io
{
  void write_particles_vtu(const std::string &path, const Particles &particles,
                           const std::vector<std::uint32_t> &contacts_per_particle);

  /// Keeps the .pvd file listing all snapshots written so far (rewritten after each one).
  class PvdCollection
  {
  public:
    explicit PvdCollection(std::string pvd_path)
        : path_(std::move(pvd_path))
    {
    }
    /// `file` relative to the .pvd's directory.
    void add(double time, const std::string &file);

  private:
    std::string path_;
    std::vector<std::pair<double, std::string>> entries_;
  };
} // namespace fe2dem::dem::io
