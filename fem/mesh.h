#pragma once
// Coarse meshes from deal.II's generators or a Gmsh file (see the "Mesh" parameters).
#include "parameters.h"

#include <deal.II/grid/tria.h>

namespace fe2dem::fem
{
  /// Fills the empty @p tria with the coarse mesh (no refinement). Throws std::runtime_error on
  /// inconsistent parameters or an unreadable mesh file.
  template <int dim>
  void make_coarse_mesh(const MeshParameters &parameters, dealii::Triangulation<dim> &tria);

  /// Throws std::runtime_error, naming the id and the ids the mesh has, if a condition names a
  /// boundary id that the coarse mesh @p tria lacks (refinement keeps the ids).
  template <int dim>
  void check_boundary_ids(const dealii::Triangulation<dim> &tria,
                          const BoundaryConditions &conditions, const std::string &mesh_type);
} // namespace fe2dem::fem
