// The macro system summed and solved in an order that no partition changes, so that a run gives
// the same curve, fields and Newton iterations to the last bit on any number of ranks.
//
// A distributed assembly adds the cells' contributions to a shared dof in an order that depends on
// which rank owns which cells (each rank sums its own, Trilinos then adds the ranks' sums), and an
// MPI reduction adds the ranks' partial norms likewise: the last bits move with the partition.
// Here every rank sends its cells' matrices and vectors to rank 0, which adds them cell by cell in
// the order of the cells' ids (CellId: the same cell has the same id on any partition), with the
// dofs numbered by their first appearance in that order, and solves with UMFPACK. Norms and sums
// over dofs or cells are taken on rank 0 in the same orders. Rank 0 holds the whole system, as a
// direct solver does anyway: meant for macro meshes of up to some 10^5 dofs (FE²'s).
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <string>
#include <vector>

namespace fe2dem::fem
{
  template <int dim>
  class OrderedSystem
  {
  public:
    using Index = dealii::types::global_dof_index;

    // Collective. The locally owned cells are taken in the order of
    // `dof_handler.active_cell_iterators()`, the order add_cell() and sum_over_cells() expect.
    // `constraints` gives the constraint structure (which dofs are constrained to which).
    OrderedSystem(const dealii::DoFHandler<dim> &dof_handler,
                  const dealii::AffineConstraints<double> &constraints, MPI_Comm comm);

    void begin_assembly();
    // One call per locally owned cell, in order: the cell's matrix, its right-hand side
    // (condensed with the constraints) and its internal force (added as is, for reactions).
    void add_cell(const dealii::FullMatrix<double> &matrix, const dealii::Vector<double> &rhs,
                  const dealii::Vector<double> &internal);
    // Collective: sums on rank 0 and writes the residual and internal force back to every rank.
    // With `load_constraints` (path following: the constrained dofs' rates per unit load
    // factor) rank 0 also forms the load vector, -K times those rates.
    void finish_assembly(const dealii::AffineConstraints<double> &constraints,
                         dealii::TrilinosWrappers::MPI::Vector &residual,
                         dealii::TrilinosWrappers::MPI::Vector &internal_force,
                         const dealii::AffineConstraints<double> *load_constraints = nullptr);
    // Collective: solves the assembled system and distributes the constraints into `du`
    // (owned entries on every rank); with `load_constraints` also the load vector's system,
    // with the same factorisation, into `du_load`. False, with the reason, if the matrix is
    // singular.
    bool solve(const dealii::AffineConstraints<double> &constraints,
               dealii::TrilinosWrappers::MPI::Vector &du, std::string &reason,
               const dealii::AffineConstraints<double> *load_constraints = nullptr,
               dealii::TrilinosWrappers::MPI::Vector *du_load = nullptr);

    // Collective, the same on every rank and partition.
    double l2_norm(const dealii::TrilinosWrappers::MPI::Vector &v) const;
    // The sum of v over those of `dofs` this rank owns (dofs owned elsewhere are ignored).
    double sum(const dealii::TrilinosWrappers::MPI::Vector &v, const dealii::IndexSet &dofs) const;
    // `values` holds k numbers per locally owned cell (in cell order); returns the k sums over
    // all cells.
    std::vector<double> sum_over_cells(const std::vector<double> &values, unsigned int k) const;

  private:
    bool root() const { return rank == 0; }
    // Rank 0: the ranks' contributions, ordered by the sending rank, as flat arrays.
    template <typename T>
    std::vector<std::vector<T>> gather(const std::vector<T> &local) const;
    template <typename T>
    void broadcast(std::vector<T> &values) const;
    // Rank 0: the constraints of all dofs in the canonical numbering.
    dealii::AffineConstraints<double>
    gather_constraints(const dealii::AffineConstraints<double> &constraints) const;
    std::vector<double> owned_values(const dealii::TrilinosWrappers::MPI::Vector &v) const;
    void set_owned(const std::vector<double> &by_global_index,
                   dealii::TrilinosWrappers::MPI::Vector &v) const;

    MPI_Comm comm;
    unsigned int rank = 0;
    unsigned int dofs_per_cell = 0;
    Index n_dofs = 0;
    dealii::IndexSet locally_owned;
    std::vector<double> cell_data; // this rank's cells: matrix, rhs, internal, cell by cell

    // Rank 0 only.
    std::vector<std::vector<unsigned int>> cell_position; // [rank][local cell] -> canonical cell
    std::vector<std::vector<Index>> cell_dofs;            // [canonical cell] -> canonical dofs
    std::vector<Index> canonical;                         // [global dof] -> canonical dof
    std::vector<Index> global;                            // [canonical dof] -> global dof
    std::vector<std::vector<Index>> owned_by;             // [rank] -> its owned global dofs
    dealii::SparsityPattern sparsity;
    dealii::SparseMatrix<double> matrix;
    dealii::Vector<double> rhs, internal_force, load_rhs;
  };
} // namespace fe2dem::fem
