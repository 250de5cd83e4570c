#include "elastic.h"

#include "registry.h"

#include <istream>
#include <ostream>

namespace fe2dem::fem
{
  template <int dim>
  SymmetricTensor<4, dim> isotropic_stiffness(const double youngs_modulus,
                                              const double poisson_ratio)
  {
    const double lambda =
        youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
    const double mu = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
    const auto I = dealii::unit_symmetric_tensor<dim>();
    return lambda * dealii::outer_product(I, I) + 2.0 * mu * dealii::identity_tensor<dim>();
  }

  namespace
  {
    /// Elastic points have no history: the stress follows from the total strain alone, so the
    /// committed strain is the only state.
    template <int dim>
    class ElasticPoint : public MaterialPoint<dim>
    {
    public:
      explicit ElasticPoint(const SymmetricTensor<4, dim> &stiffness)
          : stiffness(stiffness)
      {
      }

      bool evaluate(const EvaluationContext &, const SymmetricTensor<2, dim> &strain_increment,
                    MaterialResponse<dim> &response, std::string &) override
      {
        trial_strain = committed_strain + strain_increment;
        response.stress = stiffness * trial_strain;
        response.tangent = stiffness;
        return true;
      }
      bool commit(const EvaluationContext &) override
      {
        committed_strain = trial_strain;
        return false;
      }
      void rollback() override { trial_strain = committed_strain; }
      std::vector<double> internal_variables() const override { return {}; }
      void save(std::ostream &out) const override
      {
        out.write(reinterpret_cast<const char *>(&committed_strain), sizeof(committed_strain));
      }
      void load(std::istream &in) override
      {
        in.read(reinterpret_cast<char *>(&committed_strain), sizeof(committed_strain));
        trial_strain = committed_strain;
      }

    private:
      const SymmetricTensor<4, dim> &stiffness;
      SymmetricTensor<2, dim> committed_strain, trial_strain;
    };
  } // namespace

  template <int dim>
  ElasticMaterial<dim>::ElasticMaterial(const ElasticParameters &parameters)
      : stiffness(isotropic_stiffness<dim>(parameters.youngs_modulus, parameters.poisson_ratio))
  {
  }

  template <int dim>
  std::unique_ptr<MaterialPoint<dim>>
  ElasticMaterial<dim>::create_point(const PointSite<dim> &) const
  {
    return std::make_unique<ElasticPoint<dim>>(stiffness);
  }

  template SymmetricTensor<4, 2> isotropic_stiffness<2>(double, double);
  template SymmetricTensor<4, 3> isotropic_stiffness<3>(double, double);
  template class ElasticMaterial<2>;
  template class ElasticMaterial<3>;
} // namespace fe2dem::fem

namespace fe2dem::fem
{
  namespace
  {
    ElasticParameters parse_elastic(dealii::ParameterHandler &prm)
    {
      return {prm.get_double("Young's modulus"), prm.get_double("Poisson's ratio")};
    }

    [[maybe_unused]] const bool registered = register_material_model(
        {"elastic", "linear isotropic elasticity (Young's modulus, Poisson's ratio)",
         [](dealii::ParameterHandler &) {},
         [](dealii::ParameterHandler &prm) -> std::shared_ptr<const MaterialFactory> {
           return std::make_shared<FactoryOf<ElasticMaterial, ElasticParameters>>(
               parse_elastic(prm));
         }});
  } // namespace
} // namespace fe2dem::fem
