#include "particles.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fe2dem::dem
{
  void Particles::add(const Vec3 &x, double a, double density, const Vec3 &v, const Vec3 &w,
                      std::uint8_t material_id)
  {
    position.push_back(x);
    velocity.push_back(v);
    spin.push_back(w);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(a);
    inv_radius.push_back(1 / a);
    mass.push_back(0);
    inv_mass.push_back(0);
    inv_inertia.push_back(0);
    material.push_back(material_id);
    set_density(size() - 1, density);
  }

  void Particles::derive_inverse_radii()
  {
    inv_radius.resize(radius.size());
    for (std::size_t i = 0; i < radius.size(); ++i)
      inv_radius[i] = 1 / radius[i];
  }

  void Particles::set_density(std::size_t i, double density)
  {
    const double a = radius[i];
    const double m = density * 4.0 / 3.0 * M_PI * a * a * a;
    mass[i] = m;
    inv_mass[i] = 1.0 / m;
    inv_inertia[i] = 1.0 / (0.4 * m * a * a);
  }

  double Particles::min_radius() const
  {
    return *std::min_element(radius.begin(), radius.end());
  }
  double Particles::max_radius() const
  {
    return *std::max_element(radius.begin(), radius.end());
  }
  double Particles::mean_radius() const
  {
    return std::accumulate(radius.begin(), radius.end(), 0.0) / double(size());
  }
  double Particles::min_mass() const
  {
    return *std::min_element(mass.begin(), mass.end());
  }
  double Particles::total_volume() const
  {
    double v = 0;
    for (double a : radius)
      v += 4.0 / 3.0 * M_PI * a * a * a;
    return v;
  }
} // namespace fe2dem::dem
