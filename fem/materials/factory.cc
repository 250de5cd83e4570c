#include "factory.h"

#include <stdexcept>

namespace fe2dem::fem
{
  template <int dim>
  std::unique_ptr<Material<dim>> create_material(const MaterialParameters &parameters)
  {
    if (parameters.model == "elastic")
      return std::make_unique<ElasticMaterial<dim>>(parameters.elastic);
    if (parameters.model == "damage")
      return std::make_unique<DamageMaterial<dim>>(parameters.damage);
    throw std::runtime_error("Material/Model: unknown material '" + parameters.model +
                             "'; known models are: elastic, damage");
  }

  template std::unique_ptr<Material<2>> create_material<2>(const MaterialParameters &);
  template std::unique_ptr<Material<3>> create_material<3>(const MaterialParameters &);
} // namespace fe2dem::fem
