#pragma once
// Loose random packings: poly-disperse spheres placed one by one at random without overlap
// (random sequential addition) inside a box, optionally resized to a target solid fraction, or
// inside a periodic cube.
#include "particles.h"
#include "periodic_cell.h"
#include "walls.h"

#include <cstdint>

namespace fe2dem::dem
{
  /// Gaussian radii, redrawn outside mean +- truncation * std.
  struct RadiusDistribution
  {
    double mean = 0, std = 0, truncation = 2;
  };

  struct PackingSpec
  {
    std::size_t count = 0;
    RadiusDistribution radii;
    double density = 0;
    std::uint64_t seed = 1;
    double solid_fraction = 0; ///< > 0: the box is scaled about its centre to reach it
    double initial_speed = 0;  ///< velocity components uniform in [-s, s]
  };

  /// Fills the box (resized first when a solid fraction is asked); throws when the spheres do not
  /// fit after many attempts, naming the fraction reached.
  Particles generate_random_packing(const PackingSpec &spec, Box &box);

  /// Fills a periodic cube sized for spec.solid_fraction (required); overlaps are tested with
  /// minimum images. Sets `cell` (no control: the caller chooses one).
  Particles generate_periodic_packing(const PackingSpec &spec, PeriodicCell &cell);

  /// Gives each particle a material drawn at random with the given fractions (relative weights,
  /// one per density) and that material's density.
  void assign_materials(Particles &particles, const std::vector<double> &densities,
                        const std::vector<double> &fractions, std::uint64_t seed);

  /// A small portable generator (xoshiro-style quality is not needed; reproducibility across
  /// platforms is: std::normal_distribution differs between standard libraries).
  class Random
  {
  public:
    explicit Random(std::uint64_t seed)
        : state_(seed ? seed : 0x9e3779b97f4a7c15ull)
    {
    }
    std::uint64_t next();
    double uniform() { return double(next() >> 11) * 0x1.0p-53; } ///< [0, 1)
    double normal();

  private:
    std::uint64_t state_;
  };
} // namespace fe2dem::dem
