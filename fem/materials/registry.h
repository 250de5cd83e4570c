#pragma once
// Material models by name (the "Material/Model" parameter), as ASPECT's plugins: each model
// registers itself once, from its own file, with its name, its parameters (declare, parse) and
// how to create it. Nothing lists the models centrally; a model outside fem/ (the FE^2
// coupling's RVE material) registers the same way from its own library.
#include "../material_point.h"

#include <deal.II/base/parameter_handler.h>

#include <mpi.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fe2dem::fem
{
  /// What a material may need from the job when it is created.
  struct MaterialContext
  {
    MPI_Comm comm = MPI_COMM_SELF;
    std::string output_directory; ///< the job's Output/Directory
  };

  /// A model's parsed parameters, able to create the material in either dimension.
  class MaterialFactory
  {
  public:
    virtual ~MaterialFactory() = default;
    virtual std::unique_ptr<Material<2>> create_2d(const MaterialContext &context) const = 0;
    virtual std::unique_ptr<Material<3>> create_3d(const MaterialContext &context) const = 0;
  };

  /// A factory for models whose material is Model<dim>(parameters).
  template <template <int> class Model, class Parameters>
  class FactoryOf : public MaterialFactory
  {
  public:
    explicit FactoryOf(Parameters parameters)
        : parameters(std::move(parameters))
    {
    }
    std::unique_ptr<Material<2>> create_2d(const MaterialContext &) const override
    {
      return std::make_unique<Model<2>>(parameters);
    }
    std::unique_ptr<Material<3>> create_3d(const MaterialContext &) const override
    {
      return std::make_unique<Model<3>>(parameters);
    }

  private:
    Parameters parameters;
  };

  struct MaterialModel
  {
    std::string name;        ///< the value of Material/Model
    std::string description; ///< one line for --print-parameters
    /// Declares the model's entries; called inside subsection "Material" (where Young's
    /// modulus and Poisson's ratio, shared by the continuum models, are declared already).
    std::function<void(dealii::ParameterHandler &)> declare;
    /// Reads them back (inside subsection "Material"); throws std::runtime_error naming the
    /// parameter at fault.
    std::function<std::shared_ptr<const MaterialFactory>(dealii::ParameterHandler &)> parse;
  };

  /// Adds a model (at static initialisation: `[[maybe_unused]] const bool registered =
  /// register_material_model({...});` in the model's file). Returns true.
  bool register_material_model(MaterialModel model);
  /// Every registered model, sorted by name.
  std::vector<MaterialModel> material_models();
  /// The model called @p name; throws std::runtime_error listing the known names.
  MaterialModel material_model(const std::string &name);
} // namespace fe2dem::fem
