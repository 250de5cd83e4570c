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
} // namespace fe2dem::fem
