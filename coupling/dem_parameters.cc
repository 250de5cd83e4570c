#include "dem_parameters.h"

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <stdexcept>

namespace fe2dem::coupling
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  namespace
  {
    void declare_slider(ParameterHandler &prm, const std::string &mode, const char *what)
    {
      prm.declare_entry(mode + " stiffness", "0", Double(0),
                        std::string("Spring stiffness of the ") + what + " slider [N/m].");
      prm.declare_entry(mode + " viscosity", "0", Double(0),
                        std::string("Viscosity of the ") + what +
                            " slider [kg/s], below its critical damping.");
      prm.declare_entry(mode + " friction", "0", Double(0),
                        std::string("Coulomb coefficient of the ") + what +
                            " slider, >= 0 (needs a stiffness > 0); 0 switches the mode off "
                            "entirely (not evaluated).");
    }

    dem::SliderParameters parse_slider(ParameterHandler &prm, const std::string &mode)
    {
      return {prm.get_double(mode + " stiffness"), prm.get_double(mode + " viscosity"),
              prm.get_double(mode + " friction")};
    }
  } // namespace

  std::vector<std::string> list_entries(const std::string &list)
  {
    std::vector<std::string> names = dealii::Utilities::split_string_list(list);
    names.erase(std::remove(names.begin(), names.end(), std::string()), names.end());
    return names;
  }

  std::vector<double> list_numbers(const std::string &list)
  {
    return dealii::Utilities::string_to_double(list_entries(list));
  }

  void declare_increment_parameters(ParameterHandler &prm, const std::string &what)
  {
    prm.declare_entry("Steps per increment", "1000", Integer(0),
                      "DEM steps over which each " + what +
                          " is applied (when Strain rate = 0). The RVE's error depends on the "
                          "rate, steps per unit strain (docs/accuracy-cost.md).");
    prm.declare_entry("Strain rate", "0", Double(0),
                      "> 0: steps per increment = max(Minimum steps, |dG|_max / (rate dt)) "
                      "instead [1/s]: a fixed loading rate whatever the increment.");
    prm.declare_entry("Minimum steps", "10", Integer(1),
                      "Fewest steps per increment with a Strain rate.");
    prm.declare_entry("Relaxation steps", "0", Integer(0),
                      "Steps with the cell held after each increment (lets the packing settle).");
  }

  void parse_increment_parameters(ParameterHandler &prm, dem::rve::LoadSettings &load,
                                  const std::string &section)
  {
    load.steps = prm.get_integer("Steps per increment");
    load.strain_rate = prm.get_double("Strain rate");
    load.min_steps = prm.get_integer("Minimum steps");
    load.relax_steps = prm.get_integer("Relaxation steps");
    if (load.steps == 0 && !(load.strain_rate > 0))
      throw std::invalid_argument(section + "Steps per increment = 0: an increment needs at "
                                            "least one DEM step (or set a Strain rate)");
  }

  void declare_contact_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("k1", "2.5e6", Double(0),
                      "Plastic (virgin) loading stiffness [N/m], 0 < k1 <= k2. k1 = k2 gives a "
                      "linear spring.");
    prm.declare_entry("k2", "5e6", Double(0),
                      "Maximal elastic un/reloading stiffness k^_2 [N/m], > 0.");
    prm.declare_entry("kc", "0", Double(0),
                      "Adhesion stiffness [N/m], >= 0: the tensile branch -kc delta (needs the "
                      "plastic law: k1 < k2 and phi_f > 0).");
    prm.declare_entry("phi_f", "0.05", Double(0, 1),
                      "Plasticity depth, 0 <= phi_f < 1: delta_max* = k2/(k2-k1) phi_f 2 R. 0: "
                      "linear spring k2.");
    prm.declare_entry("gamma", "0", Double(0),
                      "Normal viscosity [kg/s], below critical damping 2 sqrt(k2 m_red) of the "
                      "lightest contact; 0: not evaluated.");
    declare_slider(prm, "Sliding", "sliding (tangential)");
    declare_slider(prm, "Rolling", "rolling");
    declare_slider(prm, "Torsion", "torsion");
  }

  dem::ContactParameters parse_contact_parameters(ParameterHandler &prm)
  {
    dem::ContactParameters p;
    p.k1 = prm.get_double("k1");
    p.k2_max = prm.get_double("k2");
    p.kc = prm.get_double("kc");
    p.phi_f = prm.get_double("phi_f");
    p.gamma = prm.get_double("gamma");
    p.sliding = parse_slider(prm, "Sliding");
    p.rolling = parse_slider(prm, "Rolling");
    p.torsion = parse_slider(prm, "Torsion");
    return p;
  }

  void declare_radius_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Mean radius", "5e-6", Double(0), "Mean of the Gaussian radii [m].");
    prm.declare_entry("Radius standard deviation", "0.1", Double(0),
                      "Standard deviation of the radii, relative to the mean.");
    prm.declare_entry("Radius truncation", "2", Double(0),
                      "Radii beyond mean +- this many standard deviations are redrawn.");
  }

  dem::RadiusDistribution parse_radius_parameters(ParameterHandler &prm)
  {
    dem::RadiusDistribution r;
    r.mean = prm.get_double("Mean radius");
    r.std = prm.get_double("Radius standard deviation") * r.mean;
    r.truncation = prm.get_double("Radius truncation");
    return r;
  }

  void declare_step_parameters(ParameterHandler &prm)
  {
    prm.declare_entry("Time step", "0", Double(0),
                      "Time step [s]. 0: Time step fraction times the shortest contact time tc. "
                      "Above tc/10 the run is refused, above tc/50 it warns.");
    prm.declare_entry("Time step fraction", "0.02", Double(0, 0.1),
                      "Time step as a fraction of tc, used when Time step = 0.");
    prm.declare_entry("Neighbour skin", "0.2", Double(0.001),
                      "Verlet-list skin in units of the smallest radius (speed knob, no effect "
                      "on results).");
    prm.declare_entry("Track energy", "true", Bool(),
                      "Keep the energy ledger (dissipation per mechanism, balance residual); "
                      "costs a measured force evaluation every step.");
    prm.declare_entry("Background damping", "0", Double(0),
                      "gamma_b [kg/s]: force -gamma_b v on every particle.");
    prm.declare_entry("Background rotational damping", "0", Double(0),
                      "gamma_br [kg/s]: torque -gamma_br a^2 w on every particle.");
    prm.declare_entry("Progress", "true", Bool(),
                      "Print a progress line (steps/s, ETA) on stderr for long runs.");
  }

  bool parse_step_parameters(ParameterHandler &prm, dem::SimulationSettings &settings,
                             double &time_step_fraction, double &skin_in_radii)
  {
    settings.time_step = prm.get_double("Time step");
    time_step_fraction = prm.get_double("Time step fraction");
    skin_in_radii = prm.get_double("Neighbour skin");
    settings.track_energy = prm.get_bool("Track energy");
    settings.background_damping = prm.get_double("Background damping");
    settings.background_spin_damping = prm.get_double("Background rotational damping");
    if (settings.time_step == 0 && time_step_fraction == 0)
      throw std::invalid_argument(
          "Simulation/Time step and Simulation/Time step fraction are both 0: set one of them");
    return prm.get_bool("Progress");
  }

  void declare_static_criterion(ParameterHandler &prm)
  {
    prm.declare_entry("Energy ratio", "1e-5", Double(0),
                      "Static when (kinetic + rotational) < this times the stored elastic "
                      "energy (normal + springs) ...");
    prm.declare_entry("Stress tolerance", "0.02", Double(0),
                      "... and every wall (or stress-controlled component of a periodic cell) "
                      "carries its target stress within this relative tolerance.");
    prm.declare_entry("Check interval", "200", Integer(1), "Steps between checks.");
    prm.declare_entry("Maximum steps", "2000000", Integer(1),
                      "The stage stops (not converged, reported) after this many steps.");
  }

  dem::protocols::StaticCriterion parse_static_criterion(ParameterHandler &prm)
  {
    return {prm.get_double("Energy ratio"), prm.get_double("Stress tolerance"),
            std::uint64_t(prm.get_integer("Check interval")),
            std::uint64_t(prm.get_integer("Maximum steps"))};
  }

} // namespace fe2dem::coupling
