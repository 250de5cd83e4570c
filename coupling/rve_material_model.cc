// `Material/Model = rve`: the FE^2 material's parameters (subsection Material/RVE) and its one
// registration with fem's material registry.
#include "dem_parameters.h"
#include "rve_material.h"

#include <deal.II/base/utilities.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace fe2dem::coupling
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Anything;
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    void declare(ParameterHandler &prm)
    {
      prm.enter_subsection("RVE");
      declare_sample_parameters(prm);
      prm.declare_entry("Adhesion", "-1", Double(-1),
                        "Particle kc [N/m] of every RVE at the start; -1: the samples' own "
                        "(Sample/Preparation/Adhesion of prepared ones).");
      declare_increment_parameters(prm, "macro strain increment (every Newton iterate "
                                        "re-applies the step's whole increment from the "
                                        "committed state)");
      prm.declare_entry("Maximum strain increment", "0", Double(0),
                        "> 0: an RVE refuses a larger |d eps|_max and the macro step is cut (a "
                        "budget on how far one increment may take a sample); 0: no limit.");
      prm.declare_entry("Tangent", "contact network",
                        Selection("contact network|perturbation|consistent|elastic"),
                        "Tangent returned to Newton. Of the committed state: contact network "
                        "(affine stiffness of the contacts, symmetric, cheap, 1.6-5x too stiff: "
                        "Newton converges linearly); perturbation (seven short strain-controlled "
                        "runs, four in 2D; unsymmetric: use Linear solver/Type = GMRES or "
                        "direct). Of each iterate: consistent (forward differences of the "
                        "iterate's own increment, the derivative of the stress Newton solves "
                        "for: quadratic convergence where the packing responds smoothly; 3 more "
                        "runs of the increment per iterate in 2D, 6 in 3D; unsymmetric). "
                        "elastic "
                        "(the contact network of the prepared sample, never updated).");
      prm.declare_entry("Perturbation strain", "1e-5", Double(0), "Tangent = perturbation.");
      prm.declare_entry("Perturbation steps", "200", Integer(1), "Tangent = perturbation.");
      prm.declare_entry("Consistent tangent strain", "1e-8", Double(0),
                        "Tangent = consistent: the strain added to one component of the "
                        "increment (the RVE stress is linear in it from 1e-15 to 1e-5: "
                        "bench/rve_accuracy --only roughness).");
      prm.declare_entry("Consistent tangent after", "0", Integer(0),
                        "> 0: after this many Newton iterations of a step the consistent tangent "
                        "replaces Tangent (and its secant update) for the rest of the step, so "
                        "that the steps that converge quickly keep the cheaper tangent; 0: never.");
      prm.declare_entry("Secant update", "false", Bool(),
                        "Broyden's update of each point's tangent along every Newton iterate's "
                        "strain change (from the committed state for the first): the tangent then "
                        "gives the stress change the RVE measured along it. Fewer iterations where "
                        "the Tangent misjudges the sliding packing; unsymmetric: use Linear "
                        "solver/Type = GMRES or direct.");
      prm.declare_entry("Threads", "0", Integer(0),
                        "Threads that run this rank's RVEs concurrently; 0: the machine's cores "
                        "divided by the ranks on it. Results do not depend on it.");
      prm.enter_subsection("Healing");
      prm.declare_entry("Trigger", "none", Selection("none|time|damage|broken fraction"),
                        "none; time: every point heals at Time; damage: each point heals once "
                        "its own damage (contact-network stiffness loss) reaches Level; broken "
                        "fraction: once its broken contacts / prepared contacts reach Level.");
      prm.declare_entry("Time", "1", Double(0), "Pseudo-time of healing (Trigger = time).");
      prm.declare_entry("Level", "0.5", Double(0), "Indicator level of the point triggers.");
      prm.declare_entry("Adhesion", "5e6", Double(0),
                        "Particle kc [N/m] after healing, of all contacts of the point's RVE.");
      prm.declare_entry("Region", "", dealii::Patterns::Anything(),
                        "Only the points in this box heal, two opposite corners 'x1, y1; x2, y2' "
                        "(3D: 'x1, y1, z1; x2, y2, z2'), e.g. around a notch; empty: every "
                        "point may heal.");
      prm.leave_subsection();
      prm.enter_subsection("Adaptivity");
      prm.declare_entry("Enabled", "false", Bool(),
                        "Frozen points: a point whose strain stays in a range its RVE traversed "
                        "and answered as a linear model predicted, a reversal included, answers "
                        "from that model without running DEM (docs/fe2.md, \"Adaptive FE^2\"); "
                        "false: every point runs DEM at every iterate.");
      prm.declare_entry("Tolerance", "0.01", Double(0),
                        "Relative stress error |sigma - predicted| / |sigma| a DEM state may "
                        "have against the model to join a point's range.");
      prm.declare_entry("Maximum frozen steps", "10", Integer(1),
                        "A frozen point runs DEM (the strain it accumulated applied for real, "
                        "and its prediction checked) at least every this many converged steps.");
      prm.declare_entry("Extrapolate unloading", "false", Bool(),
                        "Frozen points (with Enabled) also answer beyond the strains their RVE "
                        "traversed where it unloads: a range whose last two or more increments "
                        "the model predicted, all unloading (stress : increment < 0), answers on "
                        "in their direction, as far again as it reaches, while the model's "
                        "stress keeps falling; the DEM check of Maximum frozen steps tests it "
                        "(docs/fe2.md, \"Unloading branches followed on\").");
      prm.declare_entry("Sharing", "false", Bool(),
                        "Shared points (with Enabled): the points of one sample share one RVE, "
                        "run at the midrange of their strains, and answer its response "
                        "corrected to first order while their strains stay within a reach that "
                        "a DEM check of the farthest one after every step keeps within "
                        "Tolerance; a point beyond it leaves with a copy of the shared state "
                        "and runs its own RVE (docs/fe2.md, \"Shared points\").");
      prm.leave_subsection();
      prm.enter_subsection("Snapshots");
      prm.declare_entry("Points", "", Anything(),
                        "Positions ';'-separated, coordinates by spaces (e.g. '0.5 0.1; 1 0.2'): "
                        "the RVE of the quadrature point nearest to each writes its particles "
                        "(binary VTU + PVD) to OUTPUT/rve_snapshots/point_<k>/.");
      prm.declare_entry("Interval", "1", Integer(0),
                        "Every this many converged steps (and the initial state); 0: never.");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    std::vector<std::vector<double>> parse_positions(const std::string &text)
    {
      std::vector<std::vector<double>> positions;
      for (const std::string &entry : dealii::Utilities::split_string_list(text, ';'))
      {
        if (entry.empty())
          continue;
        std::istringstream in(entry);
        std::vector<double> x;
        for (double v; in >> v;)
          x.push_back(v);
        if (!in.eof() || x.size() < 2 || x.size() > 3)
          throw std::runtime_error("Material/RVE/Snapshots/Points: '" + entry +
                                   "' is not a position (2 or 3 numbers)");
        positions.push_back(x);
      }
      return positions;
    }

    RveMaterialParameters parse(ParameterHandler &prm)
    {
      RveMaterialParameters p;
      prm.enter_subsection("RVE");
      p.samples = parse_sample_parameters(prm);
      p.adhesion = prm.get_double("Adhesion");
      parse_increment_parameters(prm, p.load, "Material/RVE/");
      p.max_strain_increment = prm.get_double("Maximum strain increment");
      const std::string tangent = prm.get("Tangent");
      p.tangent = tangent == "perturbation" ? RveTangent::perturbation
                  : tangent == "consistent" ? RveTangent::consistent
                  : tangent == "elastic"    ? RveTangent::elastic
                                            : RveTangent::contact_network;
      p.perturbation.strain = prm.get_double("Perturbation strain");
      p.perturbation.steps = prm.get_integer("Perturbation steps");
      p.secant_update = prm.get_bool("Secant update");
      p.consistent_strain = prm.get_double("Consistent tangent strain");
      p.consistent_after = prm.get_integer("Consistent tangent after");
      if (p.tangent == RveTangent::consistent && p.secant_update)
        throw std::runtime_error("Material/RVE: Secant update = true with Tangent = consistent: "
                                 "the consistent tangent is the derivative itself, a secant "
                                 "update would only spoil it (set Secant update = false)");
      if ((p.tangent == RveTangent::consistent || p.consistent_after > 0) &&
          !(p.consistent_strain > 0))
        throw std::runtime_error("Material/RVE/Consistent tangent strain must be > 0 with "
                                 "Tangent = consistent (e.g. 1e-8)");
      p.threads = prm.get_integer("Threads");
      prm.enter_subsection("Healing");
      const std::string trigger = prm.get("Trigger");
      p.healing.trigger = trigger == "time"              ? RveHealingTrigger::time
                          : trigger == "damage"          ? RveHealingTrigger::damage
                          : trigger == "broken fraction" ? RveHealingTrigger::broken_fraction
                                                         : RveHealingTrigger::none;
      p.healing.time = prm.get_double("Time");
      p.healing.level = prm.get_double("Level");
      p.healing.adhesion = prm.get_double("Adhesion");
      p.healing.region = prm.get("Region");
      prm.leave_subsection();
      prm.enter_subsection("Adaptivity");
      p.adaptivity.enabled = prm.get_bool("Enabled");
      p.adaptivity.tolerance = prm.get_double("Tolerance");
      p.adaptivity.max_frozen_steps = prm.get_integer("Maximum frozen steps");
      p.adaptivity.extrapolate_unloading = prm.get_bool("Extrapolate unloading");
      p.adaptivity.sharing = prm.get_bool("Sharing");
      for (const auto &[name, on] :
           {std::pair("Sharing", p.adaptivity.sharing),
            std::pair("Extrapolate unloading", p.adaptivity.extrapolate_unloading)})
        if (on && !p.adaptivity.enabled)
          throw std::runtime_error("Material/RVE/Adaptivity/" + std::string(name) +
                                   " = true needs Material/RVE/Adaptivity/Enabled = true");
      prm.leave_subsection();
      prm.enter_subsection("Snapshots");
      p.snapshots.positions = parse_positions(prm.get("Points"));
      p.snapshots.interval = prm.get_integer("Interval");
      prm.leave_subsection();
      prm.leave_subsection();
      if (p.tangent == RveTangent::perturbation && !(p.perturbation.strain > 0))
        throw std::runtime_error("Material/RVE/Perturbation strain must be > 0");
      return p;
    }

    class RveFactory : public fem::MaterialFactory
    {
    public:
      explicit RveFactory(RveMaterialParameters p)
          : parameters(std::move(p))
      {
      }
      std::unique_ptr<fem::Material<2>> create_2d(const fem::MaterialContext &c) const override
      {
        return std::make_unique<RveMaterial<2>>(parameters, c);
      }
      std::unique_ptr<fem::Material<3>> create_3d(const fem::MaterialContext &c) const override
      {
        return std::make_unique<RveMaterial<3>>(parameters, c);
      }

    private:
      RveMaterialParameters parameters;
    };

    [[maybe_unused]] const bool registered = fem::register_material_model(
        {"rve",
         "FE^2: a periodic DEM sample at every quadrature point (subsection RVE, docs/fe2.md)",
         declare, [](ParameterHandler &prm) -> std::shared_ptr<const fem::MaterialFactory> {
           return std::make_shared<RveFactory>(parse(prm));
         }});
  } // namespace
} // namespace fe2dem::coupling
