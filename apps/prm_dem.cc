#include "prm_dem.h"

#include "prm_includes.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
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
    const char *const kFaces[] = {"x-", "x+", "y-", "y+", "z-", "z+"};

    dem::Vec3 parse_vector(const std::string &text)
    {
      std::stringstream s(text);
      dem::Vec3 v;
      char comma;
      s >> v[0] >> comma >> v[1] >> comma >> v[2];
      return v;
    }

    std::size_t parse_material(const std::string &untrimmed, std::size_t materials,
                               const std::string &entry)
    {
      const std::string text = dealii::Utilities::trim(untrimmed);
      std::size_t end = 0;
      unsigned long m = 0;
      try
      {
        m = std::stoul(text, &end);
      }
      catch (const std::exception &)
      {
        end = 0;
      }
      if (end == 0 || end != text.size() || m >= materials)
        throw std::invalid_argument(
            entry + ": '" + text + "' is not a material of the scene (0 to " +
            std::to_string(materials - 1) + ", one per Particles/Density entry)");
      return m;
    }

    std::pair<std::size_t, std::size_t> parse_material_pair(const std::string &pair,
                                                            std::size_t materials)
    {
      const std::string entry = "Contact/Own laws for pairs";
      const auto dash = pair.find('-');
      if (dash == std::string::npos)
        throw std::invalid_argument(entry + ": '" + pair +
                                    "' is not a pair of materials a-b (e.g. 0-1)");
      return {parse_material(pair.substr(0, dash), materials, entry),
              parse_material(pair.substr(dash + 1), materials, entry)};
    }
  } // namespace

  SpeciesSections read_species_sections(const std::string &file,
                                        const std::vector<std::string> &overrides)
  {
    ParameterHandler prm;
    declare_rve_parameters(prm);
    read_parameters(prm, file, overrides, true);
    SpeciesSections s;
    prm.enter_subsection("Contact");
    s.pairs = coupling::list_entries(prm.get("Own laws for pairs"));
    prm.leave_subsection();
    prm.enter_subsection("Wall contact");
    s.materials = coupling::list_entries(prm.get("Own laws for materials"));
    prm.leave_subsection();
    const auto twice = [](const std::vector<std::string> &names, const std::string &entry)
    {
      for (std::size_t a = 0; a < names.size(); ++a)
        for (std::size_t b = a + 1; b < names.size(); ++b)
          if (names[a] == names[b])
            throw std::invalid_argument(entry + " lists '" + names[a] + "' twice");
    };
    twice(s.pairs, "Contact/Own laws for pairs");
    twice(s.materials, "Wall contact/Own laws for materials");
    return s;
  }

  void declare_rve_parameters(ParameterHandler &prm, const SpeciesSections &species)
  {
    prm.enter_subsection("Simulation");
    declare_step_parameters(prm);
    prm.declare_entry("Time step contacts", "all", Selection("all|particle pairs"),
                      "The contacts whose shortest contact time tc the Time step fraction "
                      "refers to: all (particle pairs and walls) or particle pairs only (the "
                      "study's choice: its axial walls' kc = 20 k2 would shorten dt by 3.2). The "
                      "stability check always takes all contacts.");
    prm.declare_entry("Number of steps", "1000", Integer(0), "Steps to run (if End time = 0).");
    prm.declare_entry("End time", "0", Double(0),
                      "Simulated time [s] to reach; > 0 overrides Number of steps.");
    prm.declare_entry("Output interval", "100", Integer(0),
                      "Steps between rows of curve.csv (0: first and last only).");
    prm.declare_entry("Snapshot interval", "0", Integer(0),
                      "Steps between VTU particle snapshots for ParaView (0: none).");
    prm.declare_entry("Gravity", "0, 0, 0", List(Double(), 3, 3), "Gravity vector [m/s^2].");
    prm.declare_entry("Threads", "1", Integer(1, 256),
                      "Threads over the particle-pair loop, for one large scene (thousands of "
                      "spheres; below some 5000 listed pairs the sharing costs more than it "
                      "gains). Results do not depend on it: positions, velocities and stresses "
                      "are bit for bit those of one thread, energies equal to round-off "
                      "(docs/design.md, \"Threads over the pair loop\").");
    prm.declare_entry("Allow initial overlaps", "false", Bool(),
                      "Accept particles that overlap at the start (e.g. a dense packing from a "
                      "file); otherwise overlaps are an input error.");
    prm.declare_entry("Restart file", "", Anything(),
                      "HDF5 state (state_final.h5 of an earlier run of this scene) to continue "
                      "from exactly; empty: start from the particles below.");
    prm.leave_subsection();

    prm.enter_subsection("Particles");
    prm.declare_entry("Source", "generate", Selection("generate|file"),
                      "generate: a random loose packing; file: the CSV below.");
    prm.declare_entry("File", "", Anything(),
                      "CSV with header x,y,z,radius[,vx,vy,vz,wx,wy,wz] (SI units).");
    prm.declare_entry("Density", "2000", List(Double(0), 1, 255),
                      "Density [kg/m^3] of each particle material, material 0 first. A particle "
                      "file names a particle's material in an optional 'material' column; "
                      "generated particles draw theirs with Generate/Material fractions.");
    prm.declare_entry(
        "Material regions", "", Anything(),
        "Boxes whose particles take a material: 'm: x0, y0, z0, x1, y1, z1; ...' (lower and upper "
        "corners as fractions of the sample's extent, the particles' bounding box). Applied to "
        "the particles the run starts with: generated, read, or those of a saved state it "
        "continues (e.g. a notch cut into a prepared sample as a material without adhesion).");
    prm.enter_subsection("Generate");
    prm.declare_entry("Count", "200", Integer(1), "Number of spheres.");
    declare_radius_parameters(prm);
    prm.declare_entry("Seed", "1", Integer(0), "Random seed.");
    prm.declare_entry("Solid fraction", "0.3", Double(0, 0.4),
                      "Target solid fraction: the box is scaled about its centre to reach it "
                      "(0: use the box as given). Random placement jams near 0.35.");
    prm.declare_entry("Initial speed", "0", Double(0),
                      "Velocity components uniform in [-s, s] [m/s].");
    prm.declare_entry("Material fractions", "1", List(Double(0), 1, 255),
                      "Relative share of each material among the generated particles, one per "
                      "Particles/Density entry.");
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Box");
    prm.declare_entry("Lower corner", "0, 0, 0", List(Double(), 3, 3), "[m]");
    prm.declare_entry("Upper corner", "1e-4, 1e-4, 1e-4", List(Double(), 3, 3), "[m]");
    prm.leave_subsection();

    prm.enter_subsection("Contact");
    declare_contact_parameters(prm);
    prm.declare_entry("Own laws for pairs", "", List(Anything()),
                      "Species: pairs of particle materials a-b (0-based, as Particles/Density; "
                      "e.g. 0-1, 1-1) that contact by a law of their own, given in a section "
                      "'Contact a-b' beside this one. Every pair not listed contacts by this "
                      "section's law. The pairs must agree on the normal law's kind (all plastic, "
                      "or all linear springs).");
    prm.leave_subsection();
    for (const std::string &pair : species.pairs)
    {
      prm.enter_subsection("Contact " + pair);
      declare_contact_parameters(prm);
      prm.leave_subsection();
    }

    prm.enter_subsection("Wall contact");
    declare_contact_parameters(prm);
    prm.declare_entry("Own laws for materials", "", List(Anything()),
                      "Species: particle materials m (0-based) that meet the walls of 'Contact "
                      "law = walls' by a law of their own, given in a section 'Wall contact m' "
                      "beside this one; the other materials meet them by this section's law.");
    prm.leave_subsection();
    for (const std::string &m : species.materials)
    {
      prm.enter_subsection("Wall contact " + m);
      declare_contact_parameters(prm);
      prm.leave_subsection();
    }

    prm.enter_subsection("Walls");
    for (const char *face : kFaces)
    {
      prm.enter_subsection(face);
      prm.declare_entry("Enabled", "true", Bool(), "A planar wall on this face of the box.");
      prm.declare_entry("Control", "fixed", Selection("fixed|velocity|cosine|stress"),
                        "Motion along its normal: fixed; velocity (constant inward speed); "
                        "cosine (s(t) = amplitude (1 - cos(2 pi t/period))/2); stress (servo "
                        "holding Target stress).");
      prm.declare_entry("Velocity", "0", Double(), "Inward speed [m/s] (velocity control).");
      prm.declare_entry("Amplitude", "0", Double(), "Inward displacement [m] (cosine control).");
      prm.declare_entry("Period", "1e-6", Double(0), "Period [s] (cosine control).");
      prm.declare_entry("Target stress", "0", Double(),
                        "Compressive stress [Pa] (stress control).");
      prm.declare_entry("Servo damping", "0", Double(0),
                        "Servo dashpot [kg/s]; 0: automatic, stable for the wall's contacts.");
      prm.declare_entry("Maximum speed", "0", Double(0),
                        "Servo speed cap [m/s]; 0: 1 % of the mean radius per contact time.");
      prm.declare_entry("Contact law", "walls", Selection("walls|particles|own"),
                        "walls: the top-level Wall contact law (and its Wall contact m sections); "
                        "particles: the particle-particle law (with species: material m meets the "
                        "wall by the law of pair m-m); own: the Contact subsection of this wall, "
                        "for every material.");
      prm.declare_entry("Adhesion", "-1", Double(-1),
                        "kc [N/m] of this wall's contacts, replacing its contact law's; -1: the "
                        "law's. (The study: 20 k2 on the two axial walls from the sintering on, "
                        "so that the end layers stay on them.)");
      prm.enter_subsection("Contact");
      declare_contact_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }

  RveScene parse_rve_parameters(ParameterHandler &prm)
  {
    RveScene s;
    prm.enter_subsection("Simulation");
    s.plan.progress = parse_step_parameters(prm, s.settings, s.time_step_fraction, s.skin_in_radii);
    s.time_step_of_pairs = prm.get("Time step contacts") == "particle pairs";
    s.steps = prm.get_integer("Number of steps");
    s.end_time = prm.get_double("End time");
    s.plan.output_interval = prm.get_integer("Output interval");
    s.plan.snapshot_interval = prm.get_integer("Snapshot interval");
    s.settings.gravity = parse_vector(prm.get("Gravity"));
    s.allow_overlaps = prm.get_bool("Allow initial overlaps");
    s.settings.threads = prm.get_integer("Threads");
    s.restart_file = prm.get("Restart file");
    prm.leave_subsection();

    prm.enter_subsection("Particles");
    s.generate = prm.get("Source") == "generate";
    s.particle_file = prm.get("File");
    try
    {
      s.material_regions = dem::parse_material_regions(prm.get("Material regions"));
    }
    catch (const std::invalid_argument &e)
    {
      throw std::invalid_argument(std::string("Particles/Material regions: ") + e.what());
    }
    for (const std::string &d : dealii::Utilities::split_string_list(prm.get("Density")))
    {
      if (!(std::stod(d) > 0))
        throw std::invalid_argument("Particles/Density: material " +
                                    std::to_string(s.densities.size()) + " has density " + d +
                                    "; every material needs a density > 0 (a particle's mass)");
      s.densities.push_back(std::stod(d));
    }
    for (const dem::MaterialRegion &r : s.material_regions)
      if (r.material >= s.densities.size())
        throw std::invalid_argument("Particles/Material regions: material " +
                                    std::to_string(r.material) + ", but Particles/Density gives " +
                                    std::to_string(s.densities.size()) +
                                    " materials (0-based): add its density");
    if (!s.generate && s.particle_file.empty())
      throw std::invalid_argument("Particles/Source = file needs Particles/File");
    prm.enter_subsection("Generate");
    s.packing.count = prm.get_integer("Count");
    s.packing.radii = parse_radius_parameters(prm);
    s.packing.seed = prm.get_integer("Seed");
    s.packing.solid_fraction = prm.get_double("Solid fraction");
    s.packing.initial_speed = prm.get_double("Initial speed");
    for (const std::string &f : dealii::Utilities::split_string_list(prm.get("Material fractions")))
      s.material_fractions.push_back(std::stod(f));
    if (s.material_fractions.size() != s.densities.size())
      throw std::invalid_argument("Particles/Generate/Material fractions has " +
                                  std::to_string(s.material_fractions.size()) +
                                  " entries and Particles/Density " +
                                  std::to_string(s.densities.size()) + ": give one per material");
    s.packing.density = s.densities[0];
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Box");
    s.box.lower = parse_vector(prm.get("Lower corner"));
    s.box.upper = parse_vector(prm.get("Upper corner"));
    prm.leave_subsection();
    if (!((s.box.upper - s.box.lower).minCoeff() > 0))
      throw std::invalid_argument("Box/Upper corner must exceed Box/Lower corner in x, y and z");

    prm.enter_subsection("Contact");
    s.contact = parse_contact_parameters(prm);
    const std::vector<std::string> pairs = coupling::list_entries(prm.get("Own laws for pairs"));
    prm.leave_subsection();
    prm.enter_subsection("Wall contact");
    const std::vector<std::string> wall_materials =
        coupling::list_entries(prm.get("Own laws for materials"));
    prm.leave_subsection();
    const std::size_t materials = s.densities.size();
    s.pair_laws = pairs.empty() && wall_materials.empty() ? dem::ContactTable(s.contact)
                                                          : dem::ContactTable(materials, s.contact);
    std::set<std::pair<std::size_t, std::size_t>> seen;
    for (const std::string &pair : pairs)
    {
      const auto [a, b] = parse_material_pair(pair, materials);
      if (!seen.insert({std::min(a, b), std::max(a, b)}).second)
        throw std::invalid_argument("Contact/Own laws for pairs names the pair of materials " +
                                    std::to_string(a) + " and " + std::to_string(b) + " twice");
      prm.enter_subsection("Contact " + pair);
      s.pair_laws.set(a, b, parse_contact_parameters(prm));
      prm.leave_subsection();
    }
    prm.enter_subsection("Wall contact");
    const dem::ContactParameters wall_law = parse_contact_parameters(prm);
    prm.leave_subsection();
    std::vector<dem::ContactParameters> wall_laws;
    if (!wall_materials.empty())
      wall_laws.assign(materials, wall_law);
    std::set<std::size_t> seen_materials;
    for (const std::string &m : wall_materials)
    {
      const std::string entry = "Wall contact/Own laws for materials";
      const std::size_t index = parse_material(m, materials, entry);
      if (!seen_materials.insert(index).second)
        throw std::invalid_argument(entry + " names material " + std::to_string(index) + " twice");
      prm.enter_subsection("Wall contact " + m);
      wall_laws[index] = parse_contact_parameters(prm);
      prm.leave_subsection();
    }
    std::vector<dem::ContactParameters> pair_diagonal;
    if (!s.pair_laws.uniform())
      for (std::size_t m = 0; m < materials; ++m)
        pair_diagonal.push_back(s.pair_laws.law(m, m));

    prm.enter_subsection("Walls");
    for (int f = 0; f < 6; ++f)
    {
      prm.enter_subsection(kFaces[f]);
      if (prm.get_bool("Enabled"))
      {
        dem::Wall w;
        w.axis = f / 2;
        w.side = f % 2 == 0 ? 1 : -1;
        const std::string control = prm.get("Control");
        w.programme.control = control == "fixed"      ? dem::WallControl::fixed
                              : control == "velocity" ? dem::WallControl::velocity
                              : control == "cosine"   ? dem::WallControl::cosine
                                                      : dem::WallControl::stress;
        w.programme.velocity = prm.get_double("Velocity");
        w.programme.amplitude = prm.get_double("Amplitude");
        w.programme.period = prm.get_double("Period");
        w.programme.target_stress = prm.get_double("Target stress");
        w.programme.servo_damping = prm.get_double("Servo damping");
        w.programme.max_speed = prm.get_double("Maximum speed");
        const std::string law = prm.get("Contact law");
        prm.enter_subsection("Contact");
        w.contact = law == "own"     ? parse_contact_parameters(prm)
                    : law == "walls" ? wall_law
                                     : s.pair_laws.law(0, 0);
        w.material_contact = law == "own"     ? std::vector<dem::ContactParameters>{}
                             : law == "walls" ? wall_laws
                                              : pair_diagonal;
        prm.leave_subsection();
        if (const double kc = prm.get_double("Adhesion"); kc >= 0)
        {
          w.contact.kc = kc;
          for (dem::ContactParameters &m : w.material_contact)
            m.kc = kc;
        }
        s.walls.push_back(w);
      }
      prm.leave_subsection();
    }
    prm.leave_subsection();
    return s;
  }

  void read_parameters(ParameterHandler &prm, const std::string &file,
                       const std::vector<std::string> &overrides, bool skip_undefined)
  {
    if (!file.empty())
    {
      const ExpandedPrm expanded = expand_includes(file);
      try
      {
        prm.parse_input_from_string(expanded.text, "", skip_undefined);
      }
      catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        throw std::invalid_argument("in '" + file + "': " + locate(expanded, s.str()) +
                                    " (run with --print-parameters for every valid name)");
      }
    }
    for (const std::string &o : overrides)
    {
      const auto eq = o.find('=');
      if (eq == std::string::npos)
        throw std::invalid_argument("--set '" + o + "': expected \"Section/Name=value\"");
      std::string path = o.substr(0, eq);
      const std::string value = o.substr(eq + 1);
      int depth = 0;
      std::size_t slash;
      try
      {
        while ((slash = path.find('/')) != std::string::npos)
        {
          prm.enter_subsection(path.substr(0, slash));
          path = path.substr(slash + 1);
          ++depth;
        }
        prm.set(path, value);
      }
      catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream s;
        e.print_info(s);
        if (!skip_undefined)
          throw std::invalid_argument("--set '" + o + "': " + s.str());
      }
      for (; depth > 0; --depth)
        prm.leave_subsection();
    }
  }
} // namespace fe2dem::apps
