#include "ordered_system.h"

#include <deal.II/grid/cell_id.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>

namespace fe2dem::fem
{
  using namespace dealii;

  namespace
  {
    // UMFPACK's dense kernels run in the BLAS. OpenBLAS divides them among as many threads as
    // it sees cores, and its last bits change with that count (measured: 1 rank against 3 ranks
    // on 2 cores). On one thread the solve is the same everywhere; the macro systems this class
    // is for factor in milliseconds. Other BLAS that Debian offers run one thread by default.
    void use_one_blas_thread()
    {
      using SetThreads = void (*)(int);
      if (const auto set =
              reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
        set(1);
    }
  } // namespace

  // Raw bytes of trivially copyable values: Utilities::MPI::gather/broadcast would pack the
  // cell matrices of every Newton iterate through boost serialization.
  template <int dim>
  template <typename T>
  std::vector<std::vector<T>> OrderedSystem<dim>::gather(const std::vector<T> &local) const
  {
    static_assert(std::is_trivially_copyable_v<T>);
    if (local.size() * sizeof(T) > std::size_t(std::numeric_limits<int>::max()))
      throw std::runtime_error("Linear solver/Type = direct: a rank's share of the macro system "
                               "exceeds 2 GB; use CG or GMRES for a mesh this large");
    const int bytes = int(local.size() * sizeof(T));
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    std::vector<int> counts(root() ? n_ranks : 0), offsets(root() ? n_ranks : 0);
    MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
    std::vector<char> buffer;
    if (root())
    {
      std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
      buffer.resize(std::size_t(offsets.back()) + counts.back());
    }
    MPI_Gatherv(local.data(), bytes, MPI_BYTE, buffer.data(), counts.data(), offsets.data(),
                MPI_BYTE, 0, comm);
    std::vector<std::vector<T>> result(root() ? n_ranks : 0);
    for (unsigned int r = 0; r < result.size(); ++r)
    {
      result[r].resize(counts[r] / sizeof(T));
      std::memcpy(result[r].data(), buffer.data() + offsets[r], counts[r]);
    }
    return result;
  }

  template <int dim>
  template <typename T>
  void OrderedSystem<dim>::broadcast(std::vector<T> &values) const
  {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned long long size = values.size();
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
    values.resize(size);
    MPI_Bcast(values.data(), int(size * sizeof(T)), MPI_BYTE, 0, comm);
  }

  template <int dim>
  OrderedSystem<dim>::OrderedSystem(const DoFHandler<dim> &dof_handler,
                                    const AffineConstraints<double> &constraints, MPI_Comm comm)
      : comm(comm)
      , rank(Utilities::MPI::this_mpi_process(comm))
      , dofs_per_cell(dof_handler.get_fe().n_dofs_per_cell())
      , n_dofs(dof_handler.n_dofs())
      , locally_owned(dof_handler.locally_owned_dofs())
  {
    use_one_blas_thread();
    std::vector<CellId::binary_type> ids;
    std::vector<Index> dofs, local(dofs_per_cell);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        ids.push_back(cell->id().template to_binary<dim>());
        cell->get_dof_indices(local);
        dofs.insert(dofs.end(), local.begin(), local.end());
      }
    const auto all_ids = gather(ids);
    const auto all_dofs = gather(dofs);
    std::vector<Index> owned;
    locally_owned.fill_index_vector(owned);
    owned_by = gather(owned);

    if (root())
    {
      struct Cell
      {
        CellId::binary_type id;
        unsigned int rank, index;
      };
      std::vector<Cell> cells;
      for (unsigned int r = 0; r < all_ids.size(); ++r)
        for (unsigned int k = 0; k < all_ids[r].size(); ++k)
          cells.push_back({all_ids[r][k], r, k});
      std::sort(cells.begin(), cells.end(),
                [](const Cell &a, const Cell &b) { return a.id < b.id; });

      cell_position.resize(all_ids.size());
      for (unsigned int r = 0; r < all_ids.size(); ++r)
        cell_position[r].resize(all_ids[r].size());
      const Index unnumbered = numbers::invalid_dof_index;
      canonical.assign(n_dofs, unnumbered);
      cell_dofs.resize(cells.size());
      for (unsigned int c = 0; c < cells.size(); ++c)
      {
        cell_position[cells[c].rank][cells[c].index] = c;
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
        {
          const Index g = all_dofs[cells[c].rank][cells[c].index * dofs_per_cell + i];
          if (canonical[g] == unnumbered)
          {
            canonical[g] = global.size();
            global.push_back(g);
          }
          cell_dofs[c].push_back(canonical[g]);
        }
      }
      if (global.size() != n_dofs)
        throw std::logic_error("OrderedSystem: the cells do not cover every dof");
    }

    const AffineConstraints<double> all = gather_constraints(constraints);
    if (root())
    {
      DynamicSparsityPattern dsp(n_dofs);
      for (const auto &d : cell_dofs)
        all.add_entries_local_to_global(d, dsp, false);
      sparsity.copy_from(dsp);
      matrix.reinit(sparsity);
      rhs.reinit(n_dofs);
      internal_force.reinit(n_dofs);
    }
  }

  template <int dim>
  AffineConstraints<double>
  OrderedSystem<dim>::gather_constraints(const AffineConstraints<double> &constraints) const
  {
    // Per constrained owned dof: its index and entry count, then the entries' indices; the
    // inhomogeneity, then the entries' weights.
    std::vector<Index> indices;
    std::vector<double> values;
    for (const auto i : locally_owned)
      if (constraints.is_constrained(i))
      {
        const auto *entries = constraints.get_constraint_entries(i);
        indices.push_back(i);
        indices.push_back(entries ? entries->size() : 0);
        values.push_back(constraints.get_inhomogeneity(i));
        if (entries)
          for (const auto &[j, w] : *entries)
          {
            indices.push_back(j);
            values.push_back(w);
          }
      }
    const auto all_indices = gather(indices);
    const auto all_values = gather(values);

    AffineConstraints<double> all;
    if (!root())
      return all;
    struct Line
    {
      Index dof;
      double inhomogeneity;
      std::vector<std::pair<Index, double>> entries;
    };
    std::vector<Line> lines;
    for (unsigned int r = 0; r < all_indices.size(); ++r)
      for (std::size_t a = 0, v = 0; a < all_indices[r].size();)
      {
        Line line{canonical[all_indices[r][a]], all_values[r][v++], {}};
        const Index n = all_indices[r][a + 1];
        a += 2;
        for (Index e = 0; e < n; ++e)
          line.entries.emplace_back(canonical[all_indices[r][a++]], all_values[r][v++]);
        std::sort(line.entries.begin(), line.entries.end());
        lines.push_back(std::move(line));
      }
    std::sort(lines.begin(), lines.end(),
              [](const Line &a, const Line &b) { return a.dof < b.dof; });
    for (const auto &line : lines)
    {
      all.add_line(line.dof);
      all.add_entries(line.dof, line.entries);
      all.set_inhomogeneity(line.dof, line.inhomogeneity);
    }
    all.close();
    return all;
  }

  template <int dim>
  void OrderedSystem<dim>::begin_assembly()
  {
    cell_data.clear();
  }

  template <int dim>
  void OrderedSystem<dim>::add_cell(const FullMatrix<double> &cell_matrix,
                                    const Vector<double> &cell_rhs,
                                    const Vector<double> &cell_internal)
  {
    cell_data.insert(cell_data.end(), &cell_matrix(0, 0),
                     &cell_matrix(0, 0) + dofs_per_cell * dofs_per_cell);
    cell_data.insert(cell_data.end(), cell_rhs.begin(), cell_rhs.end());
    cell_data.insert(cell_data.end(), cell_internal.begin(), cell_internal.end());
  }

  template <int dim>
  void OrderedSystem<dim>::finish_assembly(const AffineConstraints<double> &constraints,
                                           TrilinosWrappers::MPI::Vector &residual,
                                           TrilinosWrappers::MPI::Vector &internal,
                                           const AffineConstraints<double> *load_constraints)
  {
    const AffineConstraints<double> all = gather_constraints(constraints);
    const AffineConstraints<double> load =
        load_constraints ? gather_constraints(*load_constraints) : AffineConstraints<double>();
    const auto data = gather(cell_data);
    std::vector<double> residual_values, internal_values;
    if (root())
    {
      const unsigned int n = dofs_per_cell, stride = n * n + 2 * n;
      std::vector<const double *> by_cell(cell_dofs.size());
      for (unsigned int r = 0; r < data.size(); ++r)
        for (unsigned int k = 0; k < cell_position[r].size(); ++k)
          by_cell[cell_position[r][k]] = data[r].data() + std::size_t(k) * stride;

      matrix = 0;
      rhs = 0;
      internal_force = 0;
      if (load_constraints)
        load_rhs.reinit(rhs.size());
      FullMatrix<double> m(n, n);
      Vector<double> b(n);
      const Vector<double> no_load(n);
      for (unsigned int c = 0; c < by_cell.size(); ++c)
      {
        const double *p = by_cell[c];
        std::copy(p, p + n * n, &m(0, 0));
        std::copy(p + n * n, p + n * n + n, b.begin());
        all.distribute_local_to_global(m, b, cell_dofs[c], matrix, rhs);
        if (load_constraints)
          load.distribute_local_to_global(no_load, cell_dofs[c], load_rhs, m);
        for (unsigned int i = 0; i < n; ++i)
          internal_force(cell_dofs[c][i]) += p[n * n + n + i];
      }
      residual_values.resize(n_dofs);
      internal_values.resize(n_dofs);
      for (Index j = 0; j < n_dofs; ++j)
      {
        residual_values[global[j]] = rhs(j);
        internal_values[global[j]] = internal_force(j);
      }
    }
    broadcast(residual_values);
    broadcast(internal_values);
    set_owned(residual_values, residual);
    set_owned(internal_values, internal);
  }

  template <int dim>
  bool OrderedSystem<dim>::solve(const AffineConstraints<double> &constraints,
                                 TrilinosWrappers::MPI::Vector &du, std::string &reason,
                                 const AffineConstraints<double> *load_constraints,
                                 TrilinosWrappers::MPI::Vector *du_load)
  {
    const AffineConstraints<double> all = gather_constraints(constraints);
    const AffineConstraints<double> load =
        load_constraints ? gather_constraints(*load_constraints) : AffineConstraints<double>();
    std::vector<double> values, load_values;
    int solved = 1;
    if (root())
    {
      try
      {
        SparseDirectUMFPACK direct;
        direct.initialize(matrix);
        auto solve_for = [&](const Vector<double> &b, const AffineConstraints<double> &c,
                             std::vector<double> &by_global_index)
        {
          Vector<double> x(b);
          direct.solve(x);
          c.distribute(x);
          by_global_index.resize(n_dofs);
          for (Index j = 0; j < n_dofs; ++j)
            by_global_index[global[j]] = x(j);
        };
        solve_for(rhs, all, values);
        if (load_constraints)
          solve_for(load_rhs, load, load_values);
      }
      catch (const std::exception &e)
      {
        solved = 0;
        reason = std::string("the direct solver (UMFPACK) failed: ") + e.what();
      }
    }
    MPI_Bcast(&solved, 1, MPI_INT, 0, comm);
    if (!solved)
    {
      if (!root())
        reason = "the direct solver (UMFPACK) failed on rank 0";
      return false;
    }
    broadcast(values);
    du.reinit(locally_owned, comm);
    set_owned(values, du);
    if (load_constraints)
    {
      broadcast(load_values);
      du_load->reinit(locally_owned, comm);
      set_owned(load_values, *du_load);
    }
    return true;
  }

  template <int dim>
  std::vector<double> OrderedSystem<dim>::owned_values(const TrilinosWrappers::MPI::Vector &v) const
  {
    std::vector<double> values;
    values.reserve(locally_owned.n_elements());
    for (const auto i : locally_owned)
      values.push_back(v(i));
    return values;
  }

  template <int dim>
  void OrderedSystem<dim>::set_owned(const std::vector<double> &by_global_index,
                                     TrilinosWrappers::MPI::Vector &v) const
  {
    for (const auto i : locally_owned)
      v(i) = by_global_index[i];
    v.compress(VectorOperation::insert);
  }

  template <int dim>
  double OrderedSystem<dim>::l2_norm(const TrilinosWrappers::MPI::Vector &v) const
  {
    const auto values = gather(owned_values(v));
    double norm = 0;
    if (root())
    {
      std::vector<double> ordered(n_dofs);
      for (unsigned int r = 0; r < values.size(); ++r)
        for (std::size_t k = 0; k < values[r].size(); ++k)
          ordered[canonical[owned_by[r][k]]] = values[r][k];
      for (const double x : ordered)
        norm += x * x;
      norm = std::sqrt(norm);
    }
    MPI_Bcast(&norm, 1, MPI_DOUBLE, 0, comm);
    return norm;
  }

  template <int dim>
  double OrderedSystem<dim>::sum(const TrilinosWrappers::MPI::Vector &v, const IndexSet &dofs) const
  {
    std::vector<Index> indices;
    std::vector<double> values;
    for (const auto i : dofs)
      if (locally_owned.is_element(i))
      {
        indices.push_back(i);
        values.push_back(v(i));
      }
    const auto all_indices = gather(indices);
    const auto all_values = gather(values);
    double total = 0;
    if (root())
    {
      std::vector<std::pair<Index, double>> ordered;
      for (unsigned int r = 0; r < all_indices.size(); ++r)
        for (std::size_t k = 0; k < all_indices[r].size(); ++k)
          ordered.emplace_back(canonical[all_indices[r][k]], all_values[r][k]);
      std::sort(ordered.begin(), ordered.end());
      for (const auto &entry : ordered)
        total += entry.second;
    }
    MPI_Bcast(&total, 1, MPI_DOUBLE, 0, comm);
    return total;
  }

  template <int dim>
  std::vector<double> OrderedSystem<dim>::sum_over_cells(const std::vector<double> &values,
                                                         const unsigned int k) const
  {
    const auto all = gather(values);
    std::vector<double> totals(k, 0.0);
    if (root())
    {
      std::vector<const double *> by_cell(cell_dofs.size());
      for (unsigned int r = 0; r < all.size(); ++r)
        for (unsigned int c = 0; c < cell_position[r].size(); ++c)
          by_cell[cell_position[r][c]] = all[r].data() + std::size_t(c) * k;
      for (const double *p : by_cell)
        for (unsigned int i = 0; i < k; ++i)
          totals[i] += p[i];
    }
    broadcast(totals);
    return totals;
  }

  template class OrderedSystem<2>;
  template class OrderedSystem<3>;
} // namespace fe2dem::fem
