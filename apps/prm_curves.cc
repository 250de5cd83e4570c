#include "prm_curves.h"

#include "prm_dem.h"
#include "prm_protocol.h"

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace fe2dem::apps
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    const char *const kKinds = "uniaxial stress|uniaxial strain|isotropic|simple shear";

    /// ParameterHandler names entries by their path with each character other than a letter or
    /// digit written as _ and two hex digits ("Path_20a.Kind"): the readable "Path a.Kind".
    std::string demangled(const std::string &path)
    {
      std::string out;
      for (std::size_t k = 0; k < path.size(); ++k)
        if (path[k] == '_' && k + 2 < path.size() &&
            std::isxdigit(static_cast<unsigned char>(path[k + 1])) &&
            std::isxdigit(static_cast<unsigned char>(path[k + 2])))
        {
          out += char(std::stoi(path.substr(k + 1, 2), nullptr, 16));
          k += 2;
        }
        else
          out += path[k];
      return out;
    }

    void declare_path(ParameterHandler &prm)
    {
      prm.declare_entry("Kind", "uniaxial stress", Selection(kKinds),
                        "uniaxial stress: the axial strain is prescribed, the other components "
                        "are held by the cell servo (lateral normal stresses at -Lateral "
                        "stress, shear stresses at 0); uniaxial strain: the axial strain is "
                        "prescribed, all other components are fixed; isotropic: the three "
                        "normal strains are prescribed equal; simple shear: the displacement "
                        "gradient component G_ij of Shear component is prescribed, all others "
                        "fixed. Must be set: a path the file does not describe is an error.",
                        true);
      prm.declare_entry("Axis", "z", Selection("x|y|z"), "Loading axis of the uniaxial kinds.");
      prm.declare_entry("Shear component", "xz", Selection("xy|xz|yz|yx|zx|zy"),
                        "Simple shear: ij of the prescribed G_ij (xz: x-displacement growing "
                        "with z).");
      prm.declare_entry("Strain", "0.01", Double(),
                        "End value of the control strain, TENSION POSITIVE (compression < 0): "
                        "the engineering strain (L - L0)/L0 of the loading axis (isotropic: of "
                        "each axis), or G_ij for simple shear. Must stay above -1.");
      prm.declare_entry("Amplitudes", "", List(Double(), 0, 1000),
                        "Cyclic loading: the control strain goes 0 -> a1 -> 0 -> a2 -> 0 ... "
                        "-> an -> Strain (set Strain = 0 to end unloaded). Empty: monotonic "
                        "0 -> Strain.");
      prm.declare_entry("Lateral stress", "0", Double(0),
                        "Uniaxial stress: compressive stress [Pa] held on the lateral faces "
                        "(e.g. the relaxed pressure p_r of the preparation).");
      prm.declare_entry("Increments", "10", Integer(1),
                        "Increments (material-point apply + commit, one curve row each) over "
                        "the first leg (0 -> Strain, or 0 -> a1); later legs use the same "
                        "strain per increment.");
      coupling::declare_increment_parameters(prm, "increment");
      prm.declare_entry("Adhesion", "-1", Double(-1),
                        "Particle kc [N/m] at the start of the path; -1: the sample's "
                        "(Sample/Preparation/Adhesion of a prepared one).");
      prm.declare_entry("Healing strains", "", List(Double(), 0, 1000),
                        "Control strains (tension positive) at which all contacts, existing "
                        "and new, get the adhesion of Healing adhesion: the first time the path "
                        "reaches each one (an increment is split there).");
      prm.declare_entry("Healing adhesion", "", List(Double(0), 0, 1000),
                        "kc [N/m] after each healing event: one value for all, or one per "
                        "Healing strains entry.");
      prm.declare_entry("Tangent", "none", Selection("none|contact network|perturbation"),
                        "Consistent tangent to record: contact network (method a: affine "
                        "stiffness of the contacts, cheap) or perturbation (method b: six short "
                        "strain-controlled runs from the committed state).");
      prm.declare_entry("Tangent interval", "1", Integer(1),
                        "Rows between tangents; row 0 (the start) always has one.");
      prm.declare_entry("Perturbation strain", "1e-5", Double(0), "Perturbation size of method b.");
      prm.declare_entry("Perturbation steps", "200", Integer(1),
                        "Steps of each perturbation run of method b.");
      prm.declare_entry("Central differences", "false", Bool(),
                        "Method b with +/- perturbations (12 runs) instead of forward ones (6).");
    }

    PathSpec parse_path(ParameterHandler &prm, const std::string &name)
    {
      PathSpec p;
      p.name = name;
      const std::string kind = prm.get("Kind");
      p.kind = kind == "uniaxial stress"   ? PathKind::uniaxial_stress
               : kind == "uniaxial strain" ? PathKind::uniaxial_strain
               : kind == "isotropic"       ? PathKind::isotropic
                                           : PathKind::simple_shear;
      p.axis = prm.get("Axis")[0] - 'x';
      const std::string ij = prm.get("Shear component");
      p.i = ij[0] - 'x';
      p.j = ij[1] - 'x';
      p.strain = prm.get_double("Strain");
      p.amplitudes = coupling::list_numbers(prm.get("Amplitudes"));
      p.lateral_stress = prm.get_double("Lateral stress");
      p.increments = prm.get_integer("Increments");
      coupling::parse_increment_parameters(prm, p.load, "Path " + name + "/");
      p.adhesion = prm.get_double("Adhesion");
      const std::vector<double> at = coupling::list_numbers(prm.get("Healing strains"));
      const std::vector<double> kc = coupling::list_numbers(prm.get("Healing adhesion"));
      if (kc.size() != at.size() && !(kc.size() == 1 && !at.empty()))
        throw std::invalid_argument(
            "Path " + name + "/Healing adhesion has " + std::to_string(kc.size()) + " values for " +
            std::to_string(at.size()) + " Healing strains: give one for all or one per strain");
      for (std::size_t h = 0; h < at.size(); ++h)
        p.healing.push_back({at[h], kc[kc.size() == 1 ? 0 : h]});
      const std::string tangent = prm.get("Tangent");
      p.tangent = tangent != "none";
      p.tangent_method = tangent == "perturbation" ? dem::rve::TangentMethod::perturbation
                                                   : dem::rve::TangentMethod::contact_network;
      p.tangent_interval = prm.get_integer("Tangent interval");
      p.tangent_settings.strain = prm.get_double("Perturbation strain");
      p.tangent_settings.steps = prm.get_integer("Perturbation steps");
      p.tangent_settings.central = prm.get_bool("Central differences");
      plan_increments(p); // refuses a path that does not move or never reaches a healing strain
      return p;
    }
  } // namespace

  void declare_curves_parameters(ParameterHandler &prm, const std::vector<std::string> &path_names)
  {
    coupling::declare_sample_parameters(prm);

    prm.enter_subsection("Paths");
    prm.declare_entry("Names", kDefaultPathNames, List(Anything(), 1, 1000),
                      "Paths to run on every sample, each described by its own \"subsection "
                      "Path <name>\" (names: letters, digits, _ and -). "
                      "--print-parameters with a .prm file lists the sections of its names.");
    prm.declare_entry("Stress unit", "0", Double(0),
                      "sigma0 [Pa] of the normalised stress columns; 0: k2 / mean radius.");
    prm.leave_subsection();

    for (const std::string &name : path_names)
    {
      prm.enter_subsection("Path " + name);
      declare_path(prm);
      prm.leave_subsection();
    }
  }

  std::vector<std::string> read_path_names(const std::string &file,
                                           const std::vector<std::string> &overrides)
  {
    ParameterHandler prm;
    declare_curves_parameters(prm, {});
    read_parameters(prm, file, overrides, true);
    prm.enter_subsection("Paths");
    std::vector<std::string> names = coupling::list_entries(prm.get("Names"));
    prm.leave_subsection();
    for (const std::string &n : names)
      if (n.empty() ||
          !std::all_of(n.begin(), n.end(),
                       [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; }))
        throw std::invalid_argument("Paths/Names: '" + n +
                                    "' is not a valid path name (use letters, digits, _ and -; "
                                    "it names files and HDF5 groups)");
    for (std::size_t a = 0; a < names.size(); ++a)
      for (std::size_t b = a + 1; b < names.size(); ++b)
        if (names[a] == names[b])
          throw std::invalid_argument("Paths/Names lists '" + names[a] + "' twice");
    return names;
  }

  CurvesSetup parse_curves_parameters(ParameterHandler &prm,
                                      const std::vector<std::string> &path_names)
  {
    CurvesSetup s;
    s.samples = coupling::parse_sample_parameters(prm);
    prm.enter_subsection("Paths");
    s.stress_unit = prm.get_double("Stress unit");
    prm.leave_subsection();

    // a name in Paths/Names whose section the file lacks would run the default path silently
    std::set<std::string> unset;
    for (const std::string &entry : prm.get_entries_wrongly_not_set())
      unset.insert(demangled(entry));
    for (const std::string &name : path_names)
      if (unset.count("Path " + name + ".Kind"))
        throw std::invalid_argument("Paths/Names lists '" + name + "', but no \"subsection Path " +
                                    name +
                                    "\" sets its Kind: describe the path there (Kind, "
                                    "Axis, Strain, Increments, ...) or remove it from Paths/Names");
    for (const std::string &name : path_names)
    {
      prm.enter_subsection("Path " + name);
      s.paths.push_back(parse_path(prm, name));
      prm.leave_subsection();
    }
    return s;
  }
} // namespace fe2dem::apps
