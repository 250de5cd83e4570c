#include "periodic_cell.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fe2dem::dem
{
  CellControl CellControl::strain_rate(const Mat3 &L)
  {
    CellControl c;
    c.velocity_gradient = L;
    return c;
  }

  void CellControl::check() const
  {
    if (!velocity_gradient.allFinite() || !target_stress.allFinite())
      throw std::invalid_argument("cell control: the velocity gradient and the target stress "
                                  "must be finite");
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (stress_controlled(i, j) != stress_controlled(j, i))
          throw std::invalid_argument(
              "cell control: stress control of an off-diagonal component must be symmetric "
              "(control both (" +
              std::to_string(i) + "," + std::to_string(j) + ") and (" + std::to_string(j) + "," +
              std::to_string(i) + "))");
    if (servo_gain < 0 || max_strain_rate < 0)
      throw std::invalid_argument("cell control: servo gain and maximal strain rate must be >= 0 "
                                  "(0 = automatic)");
  }

  PeriodicCell PeriodicCell::box(const Vec3 &edges)
  {
    PeriodicCell c;
    c.H = edges.asDiagonal();
    return c;
  }

  Vec3 PeriodicCell::widths() const
  {
    const double V = volume();
    Vec3 w;
    for (int d = 0; d < 3; ++d)
      w[d] = V / H.col((d + 1) % 3).cross(H.col((d + 2) % 3)).norm();
    return w;
  }

  void PeriodicCell::check(double cutoff) const
  {
    if (!H.allFinite() || !(volume() > 0))
      throw std::invalid_argument("periodic cell: the edge vectors must be finite and "
                                  "right-handed with a positive volume");
    const Vec3 w = widths();
    for (int d = 0; d < 3; ++d)
      if (w[d] < cutoff)
      {
        std::ostringstream s;
        s << "periodic cell: its width across direction " << d << " (" << w[d]
          << " m) is below the neighbour cutoff (" << cutoff
          << " m = largest diameter + skin): a particle would touch its own image. Use more "
             "particles (a larger cell) or a smaller skin";
        throw std::invalid_argument(s.str());
      }
  }

  void PeriodicCell::update_velocity_gradient(const Mat3 &stress, double dt, double mean_radius,
                                              double stiffness, double contact_time)
  {
    L = control.velocity_gradient;
    if (!control.any_stress_control())
      return;
    const Vec3 w = widths();
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
      {
        if (!control.stress_controlled(i, j))
          continue;
        const double width = std::sqrt(w[i] * w[j]);
        const double gain = control.servo_gain > 0
                                ? control.servo_gain
                                : mean_radius * mean_radius / (stiffness * dt * width);
        const double cap = control.max_strain_rate > 0
                               ? control.max_strain_rate
                               : 0.01 * mean_radius / (contact_time * width);
        // Too much compression (stress above target): the cell stretches.
        const double symmetric_stress = 0.5 * (stress(i, j) + stress(j, i));
        const double rate =
            std::clamp(gain * (symmetric_stress - control.target_stress(i, j)), -cap, cap);
        L(i, j) = rate;
        L(j, i) = rate;
      }
  }
} // namespace fe2dem::dem
