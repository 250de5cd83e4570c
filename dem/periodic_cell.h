#pragma once
// A periodic, deformable cell: the matrix H whose columns are the cell's edge vectors, deformed
// by a macroscopic velocity gradient L (dH/dt = L H). Particles carry their fluctuation velocity;
// the affine part L x is imposed on their positions, and a pair that touches across the boundary
// is listed with the integer image of its second particle (d = x_i - x_j + H s). Components of
// L are prescribed (strain control) or set by a servo that holds the matching component of the
// homogenised stress at a target (stress control, mixed with strain control per component).
#include "vec3.h"

#include <array>
#include <cstdint>
#include <string>

namespace fe2dem::dem
{
  /// Integer image offset of a pair's second particle, in edge vectors.
  using Image = std::array<std::int8_t, 3>;

  struct CellControl
  {
    Mat3 velocity_gradient = Mat3::Zero(); ///< prescribed components of L [1/s]
    /// Components held at target_stress; must be symmetric (an off-diagonal pair is driven by a
    /// symmetric stretching, L_ij = L_ji).
    Eigen::Matrix<bool, 3, 3> stress_controlled = Eigen::Matrix<bool, 3, 3>::Constant(false);
    Mat3 target_stress = Mat3::Zero(); ///< [Pa], compression positive
    /// Strain rate per stress error [1/(Pa s)]; 0 = automatic (see PeriodicCell::servo_rate).
    double servo_gain = 0;
    double max_strain_rate = 0; ///< cap of a servo-driven component [1/s]; 0 = automatic

    bool any_stress_control() const { return stress_controlled.any(); }
    /// Only strain control, of all nine components, with this velocity gradient.
    static CellControl strain_rate(const Mat3 &L);
    /// Throws std::invalid_argument naming what is wrong.
    void check() const;
  };

  struct PeriodicCell
  {
    Mat3 H = Mat3::Identity(); ///< edge vectors as columns [m]; particles live in H [0,1)^3
    Mat3 L = Mat3::Zero();     ///< velocity gradient applied over the current step [1/s]
    CellControl control;

    /// A cuboid cell with these edge lengths.
    static PeriodicCell box(const Vec3 &edges);

    double volume() const { return H.determinant(); }
    /// Distances between opposite faces (what bounds the neighbour search).
    Vec3 widths() const;
    Vec3 shift(const Image &s) const
    {
      return H.col(0) * double(s[0]) + H.col(1) * double(s[1]) + H.col(2) * double(s[2]);
    }
    /// Scaled coordinates H^-1 x.
    Vec3 scaled(const Vec3 &x) const { return H.inverse() * x; }

    /// Throws std::invalid_argument if the cell is degenerate or narrower than `cutoff` (the
    /// longest listed pair distance) across any pair of faces.
    void check(double cutoff) const;

    /// Sets L for the next step from the control: prescribed components, and for stress-controlled
    /// ones a servo on the stress error of the last measured step. Stability of the explicit
    /// servo needs gain * (modulus) * dt < 1; the automatic gain is a^2 / (k dt w) (the wall
    /// servo's choice divided by the cell width w: a strain rate), with k the stiffest contact
    /// spring and a the mean radius, which keeps gain * modulus * dt near a / w.
    void update_velocity_gradient(const Mat3 &stress, double dt, double mean_radius,
                                  double stiffness, double contact_time);
  };
} // namespace fe2dem::dem
