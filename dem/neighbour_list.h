#pragma once
// Verlet lists with a skin, built with linked cells: a half list of particle pairs (i < j,
// sorted) and one candidate list per wall, or, in a periodic cell, pairs with the image of their
// second particle (binned in scaled coordinates, so any cell shape is searched exactly). Contact
// history lives beside each list and is carried across rebuilds. A rebuild is due once particles
// (walls, the cell's deformation) may have moved far enough for a pair outside the lists to touch.
#include "contact_history.h"
#include "particles.h"
#include "periodic_cell.h"
#include "walls.h"

#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  struct PairList
  {
    std::vector<std::uint32_t> i, j;
    std::vector<Image> image; ///< periodic cells only: d = x_i - x_j + H image
    ContactHistory history;
    std::size_t size() const { return i.size(); }
  };

  struct WallList
  {
    std::vector<std::uint32_t> particle;
    ContactHistory history;
    std::size_t size() const { return particle.size(); }
  };

  class NeighbourList
  {
  public:
    /// skin: extra distance [m] beyond touching within which candidates are listed.
    void init(double skin, const Effects &pair_effects, const std::vector<Effects> &wall_effects);

    /// Rebuilds all lists for the current positions, keeping the history of pairs listed before.
    void build(const Particles &particles, const std::vector<Wall> &walls);
    /// Same in a periodic cell (no walls). Positions are never wrapped: a pair keeps its image
    /// while it is listed, and its history with it.
    void build(const Particles &particles, const PeriodicCell &cell);

    /// Largest displacement of a particle since the last build; NaN if any position is not finite.
    double max_displacement(const Particles &particles) const;
    double max_wall_displacement(const std::vector<Wall> &walls) const;
    /// Largest non-affine displacement x - F x_ref (F = H H_ref^-1) since the last build; NaN if
    /// any position is not finite.
    double max_displacement(const Particles &particles, const PeriodicCell &cell) const;
    /// Bound on how much the cell's deformation since the last build changed the distance of a
    /// listed pair: |F - I| (spectral norm bound) times the longest listed distance (for
    /// particles of largest radius max_radius).
    double max_cell_stretch(const PeriodicCell &cell, double max_radius) const;

    /// True when the lists may miss a contact after displacements since the last build.
    bool rebuild_due(double max_particle_displacement, double max_wall_displacement,
                     double cell_stretch = 0) const
    {
      return 2 * max_particle_displacement + cell_stretch > skin_ ||
             max_particle_displacement + max_wall_displacement > skin_;
    }

    double skin() const { return skin_; }
    /// A new skin takes effect with the next build (callers rebuild at once).
    void set_skin(double skin) { skin_ = skin; }

    PairList pairs;
    /// Species with local adhesion: the kc a pair of materials a, b enters the list with,
    /// new_pair_kc[a * materials + b] (empty: pairs.history.new_kc for every pair).
    std::vector<double> new_pair_kc;
    std::size_t materials = 1;
    std::vector<WallList> walls;
    std::vector<Vec3> reference_position;        ///< particle positions at the last build
    std::vector<double> reference_wall_position; ///< wall positions at the last build
    Mat3 reference_cell = Mat3::Identity();      ///< periodic cell at the last build
    std::uint64_t builds = 0;

  private:
    double skin_ = 0;
  };
} // namespace fe2dem::dem
