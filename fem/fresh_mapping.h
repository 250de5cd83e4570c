// A MappingQ that computes every cell's geometry afresh.
//
// deal.II's FEValues reuses the previous cell's Jacobians and shape gradients for a cell that is a
// translation of it (to a tolerance of 1e-12), and does so only when one thread runs. A cell's
// values then depend in their last bits on which cell was visited before it: on the partition
// (each rank starts its own chain) and on the thread count. Recomputing costs a Jacobian per
// quadrature point and makes every cell's arithmetic its own, which the rank- and
// thread-independent results need (docs/fem.md, "Parallel runs").
#pragma once

#include <deal.II/fe/mapping_q.h>

#include <memory>

namespace fe2dem::fem
{
  template <int dim>
  class FreshMapping : public dealii::MappingQ<dim>
  {
  public:
    explicit FreshMapping(const unsigned int degree)
        : dealii::MappingQ<dim>(degree)
    {
    }

    std::unique_ptr<dealii::Mapping<dim>> clone() const override
    {
      return std::make_unique<FreshMapping<dim>>(*this);
    }

  protected:
    dealii::CellSimilarity::Similarity fill_fe_values(
        const typename dealii::Triangulation<dim>::cell_iterator &cell,
        const dealii::CellSimilarity::Similarity,
        const dealii::Quadrature<dim> &quadrature,
        const typename dealii::Mapping<dim>::InternalDataBase &internal_data,
        dealii::internal::FEValuesImplementation::MappingRelatedData<dim> &output_data)
        const override
    {
      dealii::MappingQ<dim>::fill_fe_values(cell, dealii::CellSimilarity::none, quadrature,
                                            internal_data, output_data);
      return dealii::CellSimilarity::none;
    }
  };
} // namespace fe2dem::fem
