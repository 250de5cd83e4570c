#include "damage.h"

#include "elastic.h"
#include "registry.h"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <tuple>

namespace fe2dem::fem
{
  namespace
  {
    struct DamageState
    {
      SymmetricTensor<2, 3> strain; // stored in 3D so one layout serves both dimensions
      double kappa = 0.0;
      double residual_damage = 0.0;
      double damage = 0.0;
      double healed = 0.0; // 0 or 1 (a double keeps the state POD)
      // the healed phase (HealingModel::healed_phase): the strain it formed at, its history
      SymmetricTensor<2, 3> healed_strain;
      double phase_kappa = 0.0;
      double kappa_at_healing = 0.0; // the history then (strengthened skeleton, healing decay)
    };

    template <int dim>
    SymmetricTensor<2, 3> to_3d(const SymmetricTensor<2, dim> &t)
    {
      SymmetricTensor<2, 3> r;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          r[i][j] = t[i][j];
      return r;
    }

    template <int dim>
    SymmetricTensor<2, dim> from_3d(const SymmetricTensor<2, 3> &t)
    {
      SymmetricTensor<2, dim> r;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          r[i][j] = t[i][j];
      return r;
    }

    /// eps_eq of @p strain (elastic stress C : strain) and its derivative, d eps_eq / d strain
    /// = factor * direction: C : strain / (E eps_eq) for the energy norm (kept in this form so
    /// that its tangent is the symmetric outer product of the elastic stress), and the positive
    /// part of the strain over eps_eq for Mazars' (the gradient of the spectral function
    /// sum <eps_i>^2 / 2 is that positive part; its tangent is not symmetric).
    template <int dim>
    struct Equivalent
    {
      double value = 0.0, factor = 0.0;
      SymmetricTensor<2, dim> direction;
    };

    template <int dim>
    Equivalent<dim> equivalent_strain(const EquivalentStrain kind,
                                      const SymmetricTensor<2, dim> &strain,
                                      const SymmetricTensor<2, dim> &elastic_stress, const double E)
    {
      Equivalent<dim> eq;
      if (kind == EquivalentStrain::energy)
      {
        eq.value = std::sqrt(std::max(0.0, strain * elastic_stress / E));
        eq.factor = 1.0 / (E * eq.value);
        eq.direction = elastic_stress;
        return eq;
      }
      // (in 2D the plane-strain eps_33 = 0 adds nothing)
      for (const auto &[eigenvalue, vector] : dealii::eigenvectors(strain))
        if (eigenvalue > 0.0)
          eq.direction += eigenvalue * dealii::symmetrize(dealii::outer_product(vector, vector));
      eq.value = std::sqrt(eq.direction * eq.direction);
      eq.factor = 1.0 / eq.value;
      return eq;
    }

    template <int dim>
    class DamagePoint : public MaterialPoint<dim>
    {
    public:
      DamagePoint(const DamageParameters &parameters, const SymmetricTensor<4, dim> &stiffness,
                  const double softening_scale, const bool may_heal)
          : parameters(parameters)
          , stiffness(stiffness)
          , softening_scale(softening_scale)
          , may_heal(may_heal)
      {
        committed.kappa = parameters.virgin.threshold_strain;
        trial = committed;
      }

      bool evaluate(const EvaluationContext &, const SymmetricTensor<2, dim> &strain_increment,
                    MaterialResponse<dim> &response, std::string &) override
      {
        const SymmetricTensor<2, dim> strain = from_3d<dim>(committed.strain) + strain_increment;
        if (committed.healed != 0.0 && parameters.healing_model == HealingModel::healed_phase)
        {
          evaluate_phase(strain, response);
          return true;
        }
        const SymmetricTensor<2, dim> elastic_stress = stiffness * strain;
        const double E = parameters.youngs_modulus;
        const auto eq = equivalent_strain(parameters.equivalent_strain, strain, elastic_stress, E);
        const bool loading = eq.value > committed.kappa;

        trial = committed;
        trial.strain = to_3d(strain);
        trial.kappa = loading ? eq.value : committed.kappa;

        const auto [w, dw] = DamageMaterial<dim>::softening(current_law(), parameters.max_damage,
                                                            trial.kappa, softening_scale);
        trial.damage = 1.0 - (1.0 - committed.residual_damage) * (1.0 - w);

        response.stress = (1.0 - trial.damage) * elastic_stress;
        switch (parameters.tangent)
        {
        case TangentKind::consistent:
          response.tangent = (1.0 - trial.damage) * stiffness;
          if (loading && dw > 0.0)
            response.tangent -= (1.0 - committed.residual_damage) * dw * eq.factor *
                                dealii::outer_product(elastic_stress, eq.direction);
          break;
        case TangentKind::secant:
          response.tangent = (1.0 - trial.damage) * stiffness;
          break;
        case TangentKind::elastic:
          response.tangent = stiffness;
          break;
        }
        return true;
      }

      bool commit(const EvaluationContext &context) override
      {
        committed = trial;
        const bool heals = committed.healed == 0.0 && heals_now(context);
        if (heals && parameters.healing_model == HealingModel::healed_phase)
        {
          committed.residual_damage = committed.damage; // the skeleton's, held
          committed.damage *= 1.0 - parameters.fraction_healed(committed.kappa);
          committed.healed_strain = committed.strain;
          committed.phase_kappa = parameters.healed.threshold_strain;
          committed.kappa_at_healing = committed.kappa;
          committed.healed = 1.0;
        }
        else if (heals)
        {
          committed.residual_damage =
              (1.0 - parameters.fraction_healed(committed.kappa)) * committed.damage;
          committed.damage = committed.residual_damage;
          committed.kappa = parameters.healed.threshold_strain;
          committed.healed = 1.0;
        }
        trial = committed;
        return heals;
      }

      void rollback() override { trial = committed; }

      std::vector<double> internal_variables() const override
      {
        return {committed.damage, committed.kappa, committed.residual_damage, committed.healed};
      }

      void save(std::ostream &out) const override
      {
        out.write(reinterpret_cast<const char *>(&committed), sizeof(committed));
      }
      void load(std::istream &in) override
      {
        in.read(reinterpret_cast<char *>(&committed), sizeof(committed));
        if (!in)
          throw std::runtime_error("checkpoint: a damaged record of a damage material point");
        trial = committed;
      }

    private:
      /// HealingModel::healed_phase, once healed: the skeleton (held, or damaging on) plus the
      /// healed phase.
      void evaluate_phase(const SymmetricTensor<2, dim> &strain, MaterialResponse<dim> &response)
      {
        const double E = parameters.youngs_modulus, d_h = committed.residual_damage;
        const double share = // the phase's stiffness share
            parameters.fraction_healed(committed.kappa_at_healing) * d_h;
        const SymmetricTensor<2, dim> phase_strain = strain - from_3d<dim>(committed.healed_strain);
        const SymmetricTensor<2, dim> phase_stress = stiffness * phase_strain;
        const auto eq =
            equivalent_strain(parameters.equivalent_strain, phase_strain, phase_stress, E);
        const bool loading = eq.value > committed.phase_kappa;
        trial = committed;
        trial.strain = to_3d(strain);
        trial.phase_kappa = loading ? eq.value : committed.phase_kappa;
        const auto [w, dw] = DamageMaterial<dim>::softening(
            parameters.healed, parameters.max_damage, trial.phase_kappa, softening_scale);

        // the skeleton: d_h held, or damaging by a law (virgin or healed) on its own history
        const SymmetricTensor<2, dim> elastic_stress = stiffness * strain;
        double d_s = d_h, dws = 0.0;
        Equivalent<dim> skeleton_eq;
        if (parameters.healed_skeleton != HealedSkeleton::held)
        {
          skeleton_eq = equivalent_strain(parameters.equivalent_strain, strain, elastic_stress, E);
          trial.kappa = std::max(committed.kappa, skeleton_eq.value);
          if (parameters.healed_skeleton == HealedSkeleton::strengthened)
          {
            // 1 - d_s = (1 - d_h) (1 - w_healed(kappa)) / (1 - w_healed(kappa at healing))
            const auto [w_s, dw_s] = DamageMaterial<dim>::softening(
                parameters.healed, parameters.max_damage, trial.kappa, softening_scale);
            const double intact_then =
                1.0 - DamageMaterial<dim>::softening(parameters.healed, parameters.max_damage,
                                                     committed.kappa_at_healing, softening_scale)
                          .first;
            d_s = 1.0 - (1.0 - d_h) * (1.0 - w_s) / intact_then;
            dws = (1.0 - d_h) * dw_s / intact_then;
          }
          else
            std::tie(d_s, dws) = DamageMaterial<dim>::softening(
                parameters.virgin, parameters.max_damage, trial.kappa, softening_scale);
          if (!(skeleton_eq.value > committed.kappa))
            dws = 0.0; // unloading or reloading below the history: secant
        }
        trial.damage = d_s - share * (1.0 - w); // the stiffness lost, of the virgin one
        response.stress = (1.0 - d_s) * elastic_stress + share * (1.0 - w) * phase_stress;
        switch (parameters.tangent)
        {
        case TangentKind::consistent:
          response.tangent = (1.0 - d_s + share * (1.0 - w)) * stiffness;
          if (loading && dw > 0.0)
            response.tangent -=
                share * dw * eq.factor * dealii::outer_product(phase_stress, eq.direction);
          if (dws > 0.0)
            response.tangent -= dws * skeleton_eq.factor *
                                dealii::outer_product(elastic_stress, skeleton_eq.direction);
          break;
        case TangentKind::secant:
          response.tangent = (1.0 - d_s + share * (1.0 - w)) * stiffness;
          break;
        case TangentKind::elastic:
          response.tangent = stiffness;
          break;
        }
      }

      const SofteningParameters &current_law() const
      {
        return committed.healed != 0.0 ? parameters.healed : parameters.virgin;
      }

      bool heals_now(const EvaluationContext &context) const
      {
        if (!may_heal)
          return false;
        switch (parameters.healing_trigger)
        {
        case HealingTrigger::none:
          return false;
        case HealingTrigger::time:
          return context.time >= parameters.healing_time;
        case HealingTrigger::damage_level:
          return committed.damage >= parameters.healing_level;
        }
        return false;
      }

      const DamageParameters &parameters;
      const SymmetricTensor<4, dim> &stiffness;
      const double softening_scale; // crack band: l / h, or 1
      const bool may_heal;          // inside the healing region
      DamageState committed, trial;
    };

    void check(const SofteningParameters &law, const char *which)
    {
      if (!(law.threshold_strain > 0.0 && law.peak_strain > law.threshold_strain &&
            law.softening_strain > 0.0))
        throw std::runtime_error(std::string("Material/Damage: the ") + which +
                                 " law needs 0 < threshold strain < peak strain and a positive "
                                 "softening strain");
    }
  } // namespace

  template <int dim>
  std::pair<double, double>
  DamageMaterial<dim>::softening(const SofteningParameters &law, const double max_damage,
                                 const double kappa, const double softening_scale)
  {
    const double k0 = law.threshold_strain, kp = law.peak_strain;
    const double ks = law.softening_strain * softening_scale;
    if (kappa <= k0)
      return {0.0, 0.0};
    // intact = 1 - w and its derivative; the stress E kappa intact is continuous at kp.
    double intact, d_intact;
    if (kappa <= kp)
    {
      intact = std::exp(-(kappa - k0) / kp);
      d_intact = -intact / kp;
    }
    else
    {
      intact = kp / kappa * std::exp(-(kp - k0) / kp - (kappa - kp) / ks);
      d_intact = -intact * (1.0 / kappa + 1.0 / ks);
    }
    if (1.0 - intact >= max_damage)
      return {max_damage, 0.0};
    return {1.0 - intact, -d_intact};
  }

  template <int dim>
  DamageMaterial<dim>::DamageMaterial(const DamageParameters &parameters)
      : parameters(parameters)
      , stiffness(isotropic_stiffness<dim>(parameters.youngs_modulus, parameters.poisson_ratio))
      , healing_region(parameters.healing_region, "Material/Damage/Healing region")
  {
    check(parameters.virgin, "virgin");
    if (parameters.healing_trigger != HealingTrigger::none)
      check(parameters.healed, "healed");
  }

  template <int dim>
  std::unique_ptr<MaterialPoint<dim>>
  DamageMaterial<dim>::create_point(const PointSite<dim> &site) const
  {
    const double scale =
        parameters.crack_band_length > 0.0 ? parameters.crack_band_length / site.cell_size : 1.0;
    return std::make_unique<DamagePoint<dim>>(parameters, stiffness, scale,
                                              healing_region.contains(site.location));
  }

  template <int dim>
  std::vector<std::string> DamageMaterial<dim>::internal_variable_names() const
  {
    return {"damage", "kappa", "residual_damage", "healed"};
  }

  template class DamageMaterial<2>;
  template class DamageMaterial<3>;
} // namespace fe2dem::fem

namespace fe2dem::fem
{
  namespace
  {
    using dealii::Patterns::Double;
    using dealii::Patterns::Selection;
    const Double positive(1e-300);
    const Double non_negative(0.0);

    void declare_damage(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Damage");
      prm.declare_entry("Threshold strain", "1e-4", positive,
                        "k0: equivalent strain where damage starts (end of the linear range).");
      prm.declare_entry("Peak strain", "1e-3", positive,
                        "kp > k0: strain at the peak of the uniaxial stress-strain curve.");
      prm.declare_entry("Softening strain", "1e-3", positive,
                        "ks: past the peak the uniaxial stress decays as exp(-(eps - kp)/ks); "
                        "larger is more ductile.");
      prm.declare_entry("Maximum damage", "0.99", Double(0.0, 0.9999),
                        "Cap on damage (keeps a residual stiffness).");
      prm.declare_entry("Crack band length", "0", non_negative,
                        "l > 0: crack-band regularisation, the softening strain becomes ks l / h "
                        "in a cell of size h (mesh-independent dissipation, as if the damage band "
                        "were l wide); 0: none (softening is mesh dependent).");
      prm.declare_entry("Equivalent strain", "energy", Selection("energy|Mazars"),
                        "What drives damage: energy, sqrt(strain : C : strain / E), as much in "
                        "compression as in tension; Mazars, sqrt(sum of the squared positive "
                        "principal strains): extension only, so compression is stronger by about "
                        "1/(sqrt(2) nu) (its consistent tangent is not symmetric: use the direct "
                        "or GMRES solver). Both equal the axial strain in uniaxial tension.");
      prm.declare_entry("Tangent", "consistent", Selection("consistent|secant|elastic"),
                        "Tangent returned to Newton: consistent (quadratic convergence), secant "
                        "(1-d)C or elastic C (both linear convergence; stand-ins for an RVE whose "
                        "tangent is approximate).");
      prm.declare_entry("Healing trigger", "none", Selection("none|time|damage level"),
                        "none; time: every point heals at 'Healing time'; damage level: each point "
                        "heals once its committed damage reaches 'Healing level'.");
      prm.declare_entry("Healing time", "1", non_negative,
                        "Pseudo-time of healing (trigger time).");
      prm.declare_entry("Healing level", "0.5", Double(0.0, 1.0),
                        "Damage that triggers healing (trigger damage level).");
      prm.declare_entry("Healing fraction", "1", Double(0.0, 1.0),
                        "eta: fraction of the damage removed by healing.");
      prm.declare_entry("Healing decay strain", "0", non_negative,
                        "k_eta > 0: a point healed at the strain history kappa_0 heals the "
                        "fraction eta exp(-kappa_0 / k_eta) of its damage (strained farther, "
                        "fewer broken contacts re-form: docs/component.md); 0: eta at every "
                        "strain. scripts/calibrate_damage.py --fit-decay fits it from healing "
                        "paths at several strains.");
      prm.declare_entry("Healing model", "residual damage",
                        Selection("residual damage|healed phase"),
                        "residual damage: the damage drops to (1 - eta) d and restarts with the "
                        "healed law (the stress jumps if the point is strained); healed phase: a "
                        "stress-free phase of stiffness eta d C forms at the strain of healing "
                        "and follows the healed law on the strain since then, the old skeleton "
                        "held at its damage d (no jump; fem/materials/damage.h).");
      prm.declare_entry(
          "Healed skeleton", "held", Selection("held|damaging|strengthened"),
          "Healing model = healed phase: the old skeleton is held at its damage at "
          "healing (a healed point cannot fail again); damaging: it damages on with "
          "the virgin law and its history (it can: for healing early, at a damage "
          "level, and reloading to failure); strengthened: from its damage at healing "
          "it loses stiffness as the healed law does on its history since then (its "
          "contacts strengthened by the healing, as the DEM's: the healed point "
          "peaks and fails again at the healed law's strains; "
          "scripts/calibrate_damage.py --skeleton strengthened fits it).");
      prm.declare_entry("Healing region", "", dealii::Patterns::Anything(),
                        "Only the points in this box heal, two opposite corners 'x1, y1; x2, y2' "
                        "(3D: 'x1, y1, z1; x2, y2, z2'), e.g. around a notch; empty: every "
                        "point may heal.");
      prm.declare_entry("Healed threshold strain", "1e-4", positive, "k0 after healing.");
      prm.declare_entry("Healed peak strain", "1e-3", positive, "kp after healing.");
      prm.declare_entry("Healed softening strain", "1e-3", positive, "ks after healing.");
      prm.leave_subsection();
    }

    DamageParameters parse_damage(dealii::ParameterHandler &prm)
    {
      DamageParameters d;
      d.youngs_modulus = prm.get_double("Young's modulus");
      d.poisson_ratio = prm.get_double("Poisson's ratio");
      prm.enter_subsection("Damage");
      d.virgin.threshold_strain = prm.get_double("Threshold strain");
      d.virgin.peak_strain = prm.get_double("Peak strain");
      d.virgin.softening_strain = prm.get_double("Softening strain");
      d.max_damage = prm.get_double("Maximum damage");
      d.crack_band_length = prm.get_double("Crack band length");
      d.equivalent_strain = prm.get("Equivalent strain") == "Mazars" ? EquivalentStrain::mazars
                                                                     : EquivalentStrain::energy;
      const std::string tangent = prm.get("Tangent");
      d.tangent = tangent == "consistent" ? TangentKind::consistent
                  : tangent == "secant"   ? TangentKind::secant
                                          : TangentKind::elastic;
      const std::string trigger = prm.get("Healing trigger");
      d.healing_trigger = trigger == "none"   ? HealingTrigger::none
                          : trigger == "time" ? HealingTrigger::time
                                              : HealingTrigger::damage_level;
      d.healing_time = prm.get_double("Healing time");
      d.healing_level = prm.get_double("Healing level");
      d.healing_fraction = prm.get_double("Healing fraction");
      d.healing_decay_strain = prm.get_double("Healing decay strain");
      d.healing_model = prm.get("Healing model") == "healed phase" ? HealingModel::healed_phase
                                                                   : HealingModel::residual_damage;
      d.healing_region = prm.get("Healing region");
      const std::string skeleton = prm.get("Healed skeleton");
      d.healed_skeleton = skeleton == "damaging"       ? HealedSkeleton::damaging
                          : skeleton == "strengthened" ? HealedSkeleton::strengthened
                                                       : HealedSkeleton::held;
      d.healed.threshold_strain = prm.get_double("Healed threshold strain");
      d.healed.peak_strain = prm.get_double("Healed peak strain");
      d.healed.softening_strain = prm.get_double("Healed softening strain");
      prm.leave_subsection();
      return d;
    }

    [[maybe_unused]] const bool registered = register_material_model(
        {"damage", "scalar isotropic damage with softening and healing (subsection Damage)",
         declare_damage,
         [](dealii::ParameterHandler &prm) -> std::shared_ptr<const MaterialFactory> {
           return std::make_shared<FactoryOf<DamageMaterial, DamageParameters>>(parse_damage(prm));
         }});
  } // namespace
} // namespace fe2dem::fem
