#include "registry.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace fe2dem::fem
{
  namespace
  {
    /// Function-local, so that registrations from any translation unit's static initialisation
    /// find it constructed.
    std::map<std::string, MaterialModel> &registry()
    {
      static std::map<std::string, MaterialModel> models;
      return models;
    }
  } // namespace

  bool register_material_model(MaterialModel model)
  {
    const std::string name = model.name;
    registry()[name] = std::move(model);
    return true;
  }

  std::vector<MaterialModel> material_models()
  {
    std::vector<MaterialModel> models;
    for (const auto &[name, model] : registry())
      models.push_back(model);
    return models;
  }

  MaterialModel material_model(const std::string &name)
  {
    const auto found = registry().find(name);
    if (found != registry().end())
      return found->second;
    std::string known;
    for (const auto &[n, model] : registry())
      known += (known.empty() ? "" : ", ") + n;
    throw std::runtime_error("Material/Model: unknown material '" + name +
                             "'; known models are: " + known);
  }
} // namespace fe2dem::fem
