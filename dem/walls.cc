#include "walls.h"

#include <algorithm>
#include <cmath>

namespace fe2dem::dem
{
  std::string Wall::name() const
  {
    return std::string(1, "xyz"[axis]) + (side > 0 ? "-" : "+");
  }

  std::vector<ContactParameters> Wall::laws(std::size_t materials) const
  {
    std::vector<ContactParameters> l;
    for (std::size_t m = 0; m < std::max<std::size_t>(materials, 1); ++m)
      l.push_back(law(m));
    return l;
  }

  Vec3 Box::extents(const std::vector<Wall> &walls) const
  {
    Vec3 lo = lower, hi = upper;
    for (const Wall &w : walls)
      (w.side > 0 ? lo : hi)[w.axis] = w.position;
    return hi - lo;
  }

  double Box::volume(const std::vector<Wall> &walls) const
  {
    return extents(walls).prod();
  }

  double Box::wall_area(const std::vector<Wall> &walls, const Wall &w) const
  {
    const Vec3 e = extents(walls);
    return e[(w.axis + 1) % 3] * e[(w.axis + 2) % 3];
  }

  std::vector<Wall> box_walls(const ContactParameters &p, const Box &box)
  {
    std::vector<Wall> walls;
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {1, -1})
      {
        Wall w;
        w.axis = axis;
        w.side = side;
        w.contact = p;
        w.position = w.start_position = side > 0 ? box.lower[axis] : box.upper[axis];
        walls.push_back(w);
      }
    return walls;
  }

  namespace
  {
    /// Inward displacement of a cosine programme at time t.
    double cosine_displacement(const WallProgramme &p, double t)
    {
      return 0.5 * p.amplitude * (1.0 - std::cos(2.0 * M_PI * t / p.period));
    }

    /// The servo behaves as a massless dashpot pushed by the stress error. Explicit stability
    /// needs servo_damping > dt * (sum of contact stiffnesses on the wall); the automatic value
    /// assumes one contact per (2 a)^2 of wall area, each on k^_2, with a safety factor of 4.
    double servo_speed(const Wall &w, double area, double dt, double mean_radius,
                       double contact_time)
    {
      const WallProgramme &p = w.programme;
      double k = std::max(w.contact.k2_max, w.contact.kc);
      for (const ContactParameters &m : w.material_contact)
        k = std::max({k, m.k2_max, m.kc});
      const double damping = p.servo_damping > 0
                                 ? p.servo_damping
                                 : 4.0 * k * dt * area / (4.0 * mean_radius * mean_radius);
      const double cap = p.max_speed > 0 ? p.max_speed : 0.01 * mean_radius / contact_time;
      return std::clamp((p.target_stress * area - w.normal_force) / damping, -cap, cap);
    }
  } // namespace

  void move_walls(std::vector<Wall> &walls, const Box &box, double t, double dt, double mean_radius,
                  double contact_time)
  {
    for (Wall &w : walls)
    {
      const WallProgramme &p = w.programme;
      double inward_speed = 0;
      switch (p.control)
      {
      case WallControl::fixed:
        break;
      case WallControl::velocity:
        inward_speed = p.velocity;
        break;
      case WallControl::cosine:
      {
        const double tp = t - w.start_time;
        inward_speed = (cosine_displacement(p, tp + dt) - cosine_displacement(p, tp)) / dt;
        break;
      }
      case WallControl::stress:
        inward_speed = servo_speed(w, box.wall_area(walls, w), dt, mean_radius, contact_time);
        break;
      }
      w.velocity = w.side * inward_speed;
    }
    for (Wall &w : walls)
      w.position += w.velocity * dt;
  }
} // namespace fe2dem::dem
