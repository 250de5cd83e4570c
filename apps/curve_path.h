#pragma once
// One strain path of `fe2dem curves` (uniaxial stress or strain, isotropic, simple shear;
// monotonic or cyclic; with healing events and tangents) run on a material point, and its result
// as plain arrays that travel between MPI ranks as bytes.
#include "dem/rve/material_point.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fe2dem::apps
{
  enum class PathKind
  {
    uniaxial_stress, ///< axial strain controlled, the other components held at a stress
    uniaxial_strain, ///< axial strain controlled, all other components fixed
    isotropic,       ///< the three normal strains equal, shears fixed
    simple_shear     ///< G_ij controlled, all other components fixed
  };

  struct HealingEvent
  {
    double strain = 0;   ///< control strain at which it happens (first time the path reaches it)
    double adhesion = 0; ///< kc [N/m] of all contacts from then on
  };

  struct PathSpec
  {
    std::string name;
    PathKind kind = PathKind::uniaxial_stress;
    int axis = 2;          ///< uniaxial: loading axis
    int i = 0, j = 2;      ///< simple shear: the controlled component G_ij
    double strain = -0.01; ///< end value of the control strain (tension positive)
    /// Cyclic: the control strain goes 0 -> a_1 -> 0 -> a_2 -> 0 ... -> a_n -> strain.
    std::vector<double> amplitudes;
    double lateral_stress = 0;   ///< uniaxial stress: pressure on the lateral faces [Pa]
    std::size_t increments = 10; ///< over the first leg; the others get the same step size
    dem::rve::LoadSettings load; ///< steps, strain rate, relaxation (controls set per kind)
    double adhesion = -1;        ///< kc [N/m] at the start; < 0: the sample's
    std::vector<HealingEvent> healing;
    bool tangent = false;
    dem::rve::TangentMethod tangent_method = dem::rve::TangentMethod::contact_network;
    std::size_t tangent_interval = 1; ///< rows between tangents (row 0 included)
    dem::rve::TangentSettings tangent_settings;

    /// The kind's name as in the .prm ("uniaxial stress", ...).
    std::string kind_name() const;
    /// Label of the control strain ("eps_zz", "gamma_xz", "eps_v/3").
    std::string control_name() const;
  };

  /// One increment of the control strain; heal >= 0: set that adhesion after it.
  struct Increment
  {
    double from = 0, to = 0;
    double step_fraction = 1; ///< of the path's steps per increment (split increments)
    double heal = -1;
  };

  /// The increments of a path: uniform steps on each leg, split where a healing strain falls
  /// inside one so that the healing happens exactly at its strain. Throws on a path that does
  /// not move or a healing strain the path never reaches.
  std::vector<Increment> plan_increments(const PathSpec &path);

  /// Rows per recorded state: row 0 is the start, then one per increment.
  struct PathResult
  {
    std::string path, sample;
    std::uint64_t particles = 0, seed = 0;
    double sigma0 = 0;
    std::vector<std::string> internal_names;
    std::vector<double> control_strain, control_stress; ///< per row
    std::vector<double> displacement_gradient, stress;  ///< 9 per row, row-major; tension positive
    std::vector<double> internal;                       ///< internal_names.size() per row
    std::vector<std::uint64_t> steps;                   ///< DEM steps of the row's increment
    std::vector<std::uint64_t> tangent_rows;
    std::vector<double> tangents; ///< 36 per tangent row, Voigt (11,22,33,23,13,12), row-major
    std::string status = "completed";

    std::size_t rows() const { return control_strain.size(); }
    std::vector<char> to_bytes() const;
    static PathResult from_bytes(const std::vector<char> &bytes);
  };

  /// Runs `path` on `point` (at its committed state); `progress(steps)` after each increment. A
  /// diverged run ends the path early with status "diverged at increment k: ...".
  PathResult run_path(dem::rve::MaterialPoint &point, const PathSpec &path,
                      const std::function<void(std::uint64_t)> &progress);

  /// Estimate of the DEM steps of a path (for the progress line's ETA), with time step dt.
  std::uint64_t estimated_steps(const PathSpec &path, double dt);
} // namespace fe2dem::apps
