#include "opening_control.h"

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fe2dem::fem
{
  using namespace dealii;

  namespace
  {
    // (distance, coordinates): ordered so that the least is the node a partition must choose.
    template <int dim>
    std::vector<double> key(const Point<dim> &node, const Point<dim> &target)
    {
      std::vector<double> k{node.distance(target)};
      for (unsigned int d = 0; d < dim; ++d)
        k.push_back(node[d]);
      return k;
    }
  } // namespace

  template <int dim>
  OpeningControl<dim>::OpeningControl(const Mapping<dim> &mapping, const DoFHandler<dim> &dofs,
                                      const std::array<Point<dim>, 2> &points,
                                      const unsigned int component, MPI_Comm comm)
      : comm(comm)
      , component(component)
  {
    std::vector<bool> mask(dim, false);
    mask[component] = true;
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(mapping, dofs, support, ComponentMask(mask));
    const IndexSet &owned = dofs.locally_owned_dofs();
    for (unsigned int p = 0; p < 2; ++p)
    {
      std::vector<double> best(dim + 1, std::numeric_limits<double>::infinity());
      owned_dofs[p] = numbers::invalid_dof_index;
      for (const auto &[dof, node] : support)
        if (owned.is_element(dof) && key(node, points[p]) < best)
        {
          best = key(node, points[p]);
          owned_dofs[p] = dof;
        }
      const auto candidates = Utilities::MPI::all_gather(comm, best);
      const auto winner = *std::min_element(candidates.begin(), candidates.end());
      if (winner != best)
        owned_dofs[p] = numbers::invalid_dof_index;
      for (unsigned int d = 0; d < dim; ++d)
        nodes[p][d] = winner[d + 1];
    }
    if (nodes[0] == nodes[1])
      throw std::runtime_error("Path following/Opening points: both points are nearest to the "
                               "same mesh node " +
                               describe() +
                               "; choose points on either side "
                               "of the crack, at least a cell apart");
  }

  template <int dim>
  double OpeningControl<dim>::operator()(const TrilinosWrappers::MPI::Vector &v) const
  {
    double local = 0;
    if (owned_dofs[1] != numbers::invalid_dof_index)
      local += v(owned_dofs[1]);
    if (owned_dofs[0] != numbers::invalid_dof_index)
      local -= v(owned_dofs[0]);
    return Utilities::MPI::sum(local, comm);
  }

  template <int dim>
  std::string OpeningControl<dim>::describe() const
  {
    std::ostringstream out;
    const char axis = "xyz"[component];
    out << "u_" << axis << "(" << nodes[1] << ") - u_" << axis << "(" << nodes[0] << ")";
    return out.str();
  }

  template class OpeningControl<2>;
  template class OpeningControl<3>;
} // namespace fe2dem::fem
