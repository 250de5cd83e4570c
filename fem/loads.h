#pragma once
// Boundary conditions as load programmes over pseudo-time.
//
// A programme is a piecewise-linear table "t0 v0, t1 v1, ..." (a single number is a constant);
// it holds its first value before t0 and its last value after the last time. The .prm syntax of
// each kind of condition is documented with its parameter (see parameters.cc) and in docs/fem.md.
#include <deal.II/base/types.h>

#include <string>
#include <vector>

namespace fe2dem::fem
{
  class LoadProgramme
  {
  public:
    LoadProgramme() = default;
    explicit LoadProgramme(double constant);
    /// Parses "t0 v0, t1 v1, ..." or a single number; throws std::runtime_error naming @p what.
    static LoadProgramme parse(const std::string &text, const std::string &what);

    double value(double time) const;
    /// Times where the programme has a kink; the solver ends load steps on them.
    const std::vector<double> &times() const { return table_times; }

    /// True for a constant or a table whose points lie on one line (no kink), the programmes
    /// that path following scales by its load factor.
    bool is_affine() const;
    /// The line of an affine programme: its slope, and its value at any @p time, also before
    /// the first and after the last point (where value() holds the end values).
    double slope() const;
    double value_on_line(double time) const;

  private:
    std::vector<double> table_times{0.0};
    std::vector<double> table_values{0.0};
  };

  /// Prescribed displacement of the selected components of a boundary.
  struct DisplacementCondition
  {
    dealii::types::boundary_id boundary_id;
    std::vector<bool> components; // size 3; entries beyond dim are ignored
    LoadProgramme programme;
  };

  /// Traction = direction * programme(t) (force per area, reference configuration).
  struct TractionCondition
  {
    dealii::types::boundary_id boundary_id;
    std::vector<double> direction; // dim entries
    LoadProgramme programme;
  };

  /// Pressure p(t) on a boundary: traction = -p n (positive pushes into the body).
  struct PressureCondition
  {
    dealii::types::boundary_id boundary_id;
    LoadProgramme programme;
  };

  struct BoundaryConditions
  {
    std::vector<DisplacementCondition> displacement; // symmetry planes are stored here too
    std::vector<TractionCondition> traction;
    std::vector<PressureCondition> pressure;

    /// Every boundary id any condition names.
    std::vector<dealii::types::boundary_id> boundary_ids() const;
    /// Kinks of all programmes.
    std::vector<double> breakpoints() const;
  };

  /// Parsers for the entries of the "Boundary conditions" section; @p dim checks vector sizes.
  std::vector<DisplacementCondition> parse_displacement_conditions(const std::string &text,
                                                                   const std::string &what);
  std::vector<DisplacementCondition> parse_symmetry_conditions(const std::string &text,
                                                               const std::string &what);
  std::vector<TractionCondition>
  parse_traction_conditions(const std::string &text, unsigned int dim, const std::string &what);
  std::vector<PressureCondition> parse_pressure_conditions(const std::string &text,
                                                           const std::string &what);
} // namespace fe2dem::fem
