// The opening that path following controls: one displacement component at the mesh node nearest
// a second point minus that at the node nearest a first (e.g. the lips of a notch), a linear
// functional of the solution, c(u) = u_i(node 2) - u_i(node 1).
//
// The nodes are chosen by distance, ties broken by the nodes' coordinates, so that every
// partition of the mesh picks the same two; each is read on the rank that owns it and the two
// values are summed over the ranks, exactly (one non-zero term each).
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <string>

namespace fe2dem::fem
{
  template <int dim>
  class OpeningControl
  {
  public:
    /// Collective. Throws std::runtime_error if both points select the same node.
    OpeningControl(const dealii::Mapping<dim> &mapping, const dealii::DoFHandler<dim> &dofs,
                   const std::array<dealii::Point<dim>, 2> &points, unsigned int component,
                   MPI_Comm comm);

    /// Collective: c(v) for a vector of locally owned entries (a solution or a correction).
    double operator()(const dealii::TrilinosWrappers::MPI::Vector &v) const;
    /// "u_x(0.55, 0.4) - u_x(0.45, 0.4)": the nodes chosen, for the log.
    std::string describe() const;

  private:
    MPI_Comm comm;
    unsigned int component;
    std::array<dealii::Point<dim>, 2> nodes;
    // The dofs of the two nodes where this rank owns them, else invalid.
    std::array<dealii::types::global_dof_index, 2> owned_dofs;
  };
} // namespace fe2dem::fem
