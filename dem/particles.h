#pragma once
// Structure-of-arrays store of the spheres: one array per quantity, indexed by particle id.
#include "vec3.h"

#include <cstddef>
#include <vector>

namespace fe2dem::dem
{
  struct Particles
  {
    std::vector<Vec3> position, velocity, spin, force, torque;
    std::vector<double> radius, mass, inv_mass, inv_inertia;

    std::size_t size() const { return position.size(); }

    /// Appends a solid sphere of the given density (moment of inertia 2/5 m a^2).
    void add(const Vec3 &x, double a, double density, const Vec3 &v = Vec3::Zero(),
             const Vec3 &w = Vec3::Zero());

    double min_radius() const;
    double max_radius() const;
    double mean_radius() const;
    double min_mass() const;
    double total_volume() const;
  };
} // namespace fe2dem::dem
