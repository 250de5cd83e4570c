#pragma once
// Scalar isotropic damage with a hardening and an exponential softening branch, and healing.
//
//   stress = (1 - d) C : strain,   d = 1 - (1 - d_r) (1 - w(kappa)),
//   kappa  = max over the history of the equivalent strain eps_eq, by default the energy norm
//            sqrt(strain : C : strain / E) (as much damage in compression as in tension), or
//            Mazars' sqrt(sum of <eps_i>^2 over the positive principal strains) (damage from
//            extension only: in uniaxial compression it starts at k0 / (sqrt(2) nu), so the
//            compressive strength is some 1 / (sqrt(2) nu) times the tensile one),
//   1 - w  = 1                                           for k <= k0,
//            exp(-(k - k0) / kp)                         for k0 < k <= kp,
//            (kp / k) exp(-(kp - k0) / kp - (k - kp) / ks)  for k > kp     (w capped at w_max).
// In uniaxial tension both equal the axial strain, so the uniaxial curve sigma = E eps (1 - w)
// is linear up to k0, hardens to its peak at eps = kp (sigma_p = E kp exp(k0/kp - 1)), then
// decays as sigma_p exp(-(eps - kp) / ks). k0 (end of linearity), kp (peak strain) and ks
// (softening strain: larger is more ductile) are the numbers to fit to a homogenised DEM curve.
//
// Crack band (optional, crack band length l > 0): past the peak the damage localises in one row
// of cells of size h; using ks * l / h there makes the energy dissipated per unit crack area
// (about sigma_p ks l) independent of the mesh, as if the band were l wide.
//
// Healing (e.g. re-sintering) is applied on commit, by one of two models, healing the fraction
// eta of the damage, or eta exp(-kappa_0 / k_eta) for a point healed at the history kappa_0
// (Healing decay strain k_eta: the RVEs heal less the farther they were strained,
// docs/component.md):
//  * residual damage (default): the current damage becomes a residual damage d_r = (1 - eta) d,
//    the softening history restarts (kappa = k0_healed) and later damage follows w with the healed
//    parameters (k0, kp, ks healed). Meant for (nearly) unloaded states: the healed material is
//    stress-free only at zero strain, so healing a strained point makes its stress jump.
//  * healed phase: new material forms stress-free in the strained state eps_h, restoring the
//    fraction eta of the lost stiffness: with the damage d_h at healing (the old skeleton's, held
//    from then on),
//      stress = (1 - d_h) C : eps + eta d_h (1 - w_healed(kappa_h)) C : (eps - eps_h),
//    kappa_h the history of the equivalent strain of eps - eps_h. No stress jump at healing; the
//    stiffness right after it is 1 - (1 - eta) d_h, as in the other model (the DEM samples heal
//    this way: docs/curves.md). The skeleton is held by default: once the phase has softened
//    the point carries (1 - d_h) C : eps, however far it is strained (it cannot fail again);
//    with a damaging skeleton it damages on with the virgin law and history,
//      stress = (1 - w(kappa)) C : eps + eta d_h (1 - w_healed(kappa_h)) C : (eps - eps_h),
//    so that a point healed early (autonomous healing at a damage level) fails again; with a
//    strengthened skeleton (its contacts strengthened by the healing too, as the DEM's are) it
//    loses stiffness from d_h as the healed law does on its history since healing (kappa_0 then),
//      1 - d_s = (1 - d_h) (1 - w_healed(kappa)) / (1 - w_healed(kappa_0)),
//      stress = (1 - d_s) C : eps + eta d_h (1 - w_healed(kappa_h)) C : (eps - eps_h),
//    so that the healed point peaks and fails again at the healed law's strains, with no jump
//    at healing however early or late it heals.
// Trigger: at a chosen time for every point, or for each point once its damage passes a level;
// optionally only the points in a region (fem/healing_region.h).
#include "../healing_region.h"
#include "../material_point.h"

#include <cmath>

namespace fe2dem::fem
{
  enum class HealingTrigger
  {
    none,        ///< never heals
    time,        ///< every point heals at the first commit with time >= healing time
    damage_level ///< a point heals at the first commit with damage >= healing level
  };

  enum class HealingModel
  {
    residual_damage, ///< the damage drops to (1 - eta) d and restarts with the healed law
    healed_phase     ///< a stress-free healed phase of stiffness eta d_h C forms at the strain then
  };

  enum class EquivalentStrain
  {
    energy, ///< sqrt(strain : C : strain / E): symmetric in tension and compression
    mazars  ///< sqrt(sum <eps_i>_+^2): the positive principal strains only
  };

  /// The old skeleton of a point healed by the healed-phase model.
  enum class HealedSkeleton
  {
    held,        ///< at its damage at healing, elastic from then on: it cannot fail again
    damaging,    ///< damaging on with the virgin law and its history
    strengthened ///< from d_h, losing stiffness as the healed law does on its history since
  };

  struct SofteningParameters
  {
    double threshold_strain = 1e-4; ///< k0: damage starts when eps_eq exceeds it
    double peak_strain = 1e-3;      ///< kp (> k0): strain at the peak of the uniaxial curve
    double softening_strain = 1e-3; ///< ks (> 0): e-folding strain of the post-peak stress
  };

  struct DamageParameters
  {
    double youngs_modulus = 1.0;
    double poisson_ratio = 0.0;
    SofteningParameters virgin;
    double max_damage = 0.99;       ///< cap of w: keeps a residual stiffness
    double crack_band_length = 0.0; ///< l: 0 leaves ks unscaled (no regularisation)
    EquivalentStrain equivalent_strain = EquivalentStrain::energy;
    TangentKind tangent = TangentKind::consistent;

    HealingTrigger healing_trigger = HealingTrigger::none;
    double healing_time = 0.0;
    double healing_level = 0.5;
    double healing_fraction = 1.0; ///< eta: 1 heals completely, 0 not at all
    /// k_eta > 0: a point healed at the history kappa_0 heals the fraction eta exp(-kappa_0 /
    /// k_eta) of its damage (the farther strained, the fewer broken contacts re-form); 0: eta.
    double healing_decay_strain = 0.0;
    double fraction_healed(const double kappa_0) const
    {
      return healing_decay_strain > 0.0
                 ? healing_fraction * std::exp(-kappa_0 / healing_decay_strain)
                 : healing_fraction;
    }
    HealingModel healing_model = HealingModel::residual_damage;
    /// healed phase: what the old skeleton does after healing.
    HealedSkeleton healed_skeleton = HealedSkeleton::held;
    /// Only points in this box heal: two corners "x1, y1[, z1]; x2, y2[, z2]"; "": everywhere.
    std::string healing_region;
    SofteningParameters healed;
  };

  template <int dim>
  class DamageMaterial : public Material<dim>
  {
  public:
    explicit DamageMaterial(const DamageParameters &parameters);

    std::string name() const override { return "damage"; }
    std::unique_ptr<MaterialPoint<dim>> create_point(const PointSite<dim> &site) const override;
    TangentKind tangent_kind() const override { return parameters.tangent; }
    std::vector<std::string> internal_variable_names() const override;

    /// w(kappa) and dw/dkappa of the law with softening strain ks * @p softening_scale.
    static std::pair<double, double> softening(const SofteningParameters &law, double max_damage,
                                               double kappa, double softening_scale = 1.0);

  private:
    DamageParameters parameters;
    SymmetricTensor<4, dim> stiffness;
    HealingRegion<dim> healing_region;
  };
} // namespace fe2dem::fem
