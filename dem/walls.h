#pragma once
// Planar, axis-aligned walls bounding a cuboid sample, each with its own contact parameters and
// a motion programme along its normal: fixed, constant velocity, cosine, or stress-controlled
// (a servo holding a target normal stress).
#include "contact_parameters.h"
#include "vec3.h"

#include <array>
#include <string>
#include <vector>

namespace fe2dem::dem
{
  enum class WallControl
  {
    fixed,    ///< does not move
    velocity, ///< constant inward speed
    cosine,   ///< s(t) = amplitude (1 - cos(2 pi t / period)) / 2
    stress    ///< servo: inward speed (sigma_target A - F) / servo_damping, capped at max_speed
  };

  struct WallProgramme
  {
    WallControl control = WallControl::fixed;
    double velocity = 0;      ///< [m/s] inward, for WallControl::velocity
    double amplitude = 0;     ///< [m] inward, for WallControl::cosine
    double period = 0;        ///< [s] for WallControl::cosine
    double target_stress = 0; ///< [Pa] compressive, for WallControl::stress
    double servo_damping = 0; ///< [kg/s]; 0 = automatic (stable for the wall's contact count)
    double max_speed = 0;     ///< [m/s]; 0 = automatic (1 % of the mean radius per contact time)
  };

  /// One wall: the plane x[axis] = position, facing the sample along `side * e_axis`
  /// (side = +1 for the lower wall of the box, -1 for the upper one).
  struct Wall
  {
    int axis = 0;
    int side = 1;
    ContactParameters contact; ///< the law for particles of every material not listed below
    /// Species: the law for particles of material m, where m < size (empty: `contact` for all).
    std::vector<ContactParameters> material_contact;
    WallProgramme programme;

    // dynamic state
    double position = 0;       ///< current plane coordinate
    double start_position = 0; ///< plane coordinate when its programme started
    double start_time = 0;     ///< time at which its programme started
    double velocity = 0;       ///< along +e_axis
    double normal_force = 0;   ///< force the particles exert on it along its inward normal
                               ///< (compression positive), from the last force evaluation

    Vec3 normal() const
    {
      Vec3 n = Vec3::Zero();
      n[axis] = side;
      return n;
    }
    /// The law for a particle of material m.
    const ContactParameters &law(std::size_t m) const
    {
      return m < material_contact.size() ? material_contact[m] : contact;
    }
    /// Its law for each of `materials` materials.
    std::vector<ContactParameters> laws(std::size_t materials) const;
    /// Inward displacement since the programme's start.
    double displacement() const { return side * (position - start_position); }
    std::string name() const;
  };

  /// The cuboid sample bounded by up to six walls; faces without a wall keep their initial
  /// coordinate (used for areas and volumes).
  struct Box
  {
    Vec3 lower = Vec3::Zero(), upper = Vec3::Zero();

    /// Current extents, taking each face from its wall where there is one.
    Vec3 extents(const std::vector<Wall> &walls) const;
    double volume(const std::vector<Wall> &walls) const;
    double wall_area(const std::vector<Wall> &walls, const Wall &w) const;
  };

  /// Six fixed walls on the faces of the box, all with contact law p.
  std::vector<Wall> box_walls(const ContactParameters &p, const Box &box);

  /// Advances every wall over one time step dt starting at time t (before the step), from the
  /// forces of the last evaluation. mean_radius and contact_time set the automatic servo settings.
  void move_walls(std::vector<Wall> &walls, const Box &box, double t, double dt, double mean_radius,
                  double contact_time);
} // namespace fe2dem::dem
