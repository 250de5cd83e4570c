#pragma once
// Structure-of-arrays store of the spheres: one array per quantity, indexed by particle id.
#include "vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  struct Particles
  {
    std::vector<Vec3> position, velocity, spin, force, torque;
    std::vector<double> radius, mass, inv_mass, inv_inertia;
    std::vector<double> inv_radius;     ///< 1/radius: the force loop's curvatures without dividing
    std::vector<std::uint8_t> material; ///< index into the scene's materials (their densities)

    std::size_t size() const { return position.size(); }

    /// Appends a solid sphere of the given density (moment of inertia 2/5 m a^2).
    void add(const Vec3 &x, double a, double density, const Vec3 &v = Vec3::Zero(),
             const Vec3 &w = Vec3::Zero(), std::uint8_t material_id = 0);

    /// inv_radius from radius (after the radii were set other than by add).
    void derive_inverse_radii();

    /// Gives particle i the mass and inertia of a solid sphere of this density.
    void set_density(std::size_t i, double density);

    double min_radius() const;
    double max_radius() const;
    double mean_radius() const;
    double min_mass() const;
    double total_volume() const;
  };
} // namespace fe2dem::dem
