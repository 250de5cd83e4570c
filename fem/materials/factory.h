#pragma once
// Material models by name (the "Material/Model" parameter). A new model is one more entry here.
#include "../material_point.h"
#include "../parameters.h"

#include <memory>

namespace fe2dem::fem
{
  /// Throws std::runtime_error listing the known names when @p parameters.model is unknown.
  template <int dim>
  std::unique_ptr<Material<dim>> create_material(const MaterialParameters &parameters);
} // namespace fe2dem::fem
