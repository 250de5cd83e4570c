#pragma once
// Linear isotropic elasticity (plane strain in 2D): stress = C : strain, exact tangent C.
#include "../material_point.h"

namespace fe2dem::fem
{
  /// Isotropic stiffness C = lambda I(x)I + 2 mu I_sym from Young's modulus and Poisson's ratio.
  template <int dim>
  SymmetricTensor<4, dim> isotropic_stiffness(double youngs_modulus, double poisson_ratio);

  struct ElasticParameters
  {
    double youngs_modulus = 1.0;
    double poisson_ratio = 0.0;
  };

  template <int dim>
  class ElasticMaterial : public Material<dim>
  {
  public:
    explicit ElasticMaterial(const ElasticParameters &parameters);

    std::string name() const override { return "elastic"; }
    std::unique_ptr<MaterialPoint<dim>> create_point(const PointSite<dim> &site) const override;
    TangentKind tangent_kind() const override { return TangentKind::consistent; }
    std::vector<std::string> internal_variable_names() const override { return {}; }

  private:
    SymmetricTensor<4, dim> stiffness;
  };
} // namespace fe2dem::fem
