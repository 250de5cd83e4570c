#include "prm_protocol.h"

#include "dem/io/csv_rows.h"
#include "dem/io/state_file.h"
#include "dem/io/vtu_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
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
  namespace pr = dem::protocols;

  namespace
  {
    void declare_static(ParameterHandler &prm)
    {
      prm.declare_entry("Output interval", "5000", Integer(0), "Steps between curve rows.");
      declare_static_criterion(prm);
    }

    pr::StaticCriterion parse_static(ParameterHandler &prm, std::uint64_t &output_interval)
    {
      output_interval = prm.get_integer("Output interval");
      return parse_static_criterion(prm);
    }

    std::vector<double> parse_list(const std::string &text)
    {
      std::vector<double> v;
      std::stringstream s(text);
      std::string item;
      while (std::getline(s, item, ','))
        if (item.find_first_not_of(" \t") != std::string::npos)
          v.push_back(std::stod(item));
      return v;
    }

    std::string strain_tag(double eps)
    {
      char b[32];
      std::snprintf(b, sizeof b, "%.4f", std::abs(eps));
      return b;
    }

    /// curve.csv of a protocol run: one row per recorded state, stresses in Pa and in sigma0.
    class CurveRecorder : public pr::Recorder
    {
    public:
      CurveRecorder(const std::string &dir, const dem::System &system, double sigma0, int axis,
                    bool append)
          : dir_(dir)
          , sigma0_(sigma0)
          , axis_(axis)
          , k2_(system.pair_contact().k2_max)
          , pvd_(dir + "/particles.pvd")
          , start_(std::chrono::steady_clock::now())
      {
        // a resumed stage appends to the curve it continues, if that is in the same folder,
        // after the rows up to the state it resumes
        append = append && std::filesystem::exists(dir + "/curve.csv");
        if (append)
          dem::io::drop_rows_after_step(dir + "/curve.csv", system.step_count(), 2);
        out_.open(dir + "/curve.csv", append ? std::ios::app : std::ios::trunc);
        if (!out_)
          throw std::runtime_error("cannot write '" + dir + "/curve.csv'");
        out_ << std::setprecision(9);
        if (append)
          return;
        out_ << "stage,time,step,strain,kc_over_k2,axial_stress_over_sigma0,axial_stress,"
                "lateral_stress_1,lateral_stress_2,axial_wall_stress,lateral_wall_stress,"
                "coordination,coordination_no_rattlers,solid_fraction,contacts,broken_contacts,"
                "kinetic_over_elastic,wall_seconds\n";
      }
      void set_axis(int axis) { axis_ = axis; }

      void row(const dem::System &s, const dem::Observables &o, const pr::StageRow &r) override
      {
        const int a = axis_, b = (axis_ + 1) % 3, c = (axis_ + 2) % 3;
        double axial_wall = 0, lateral_wall = 0;
        for (const dem::Wall &w : s.walls())
          (w.axis == a ? axial_wall : lateral_wall) += pr::wall_stress(s, w);
        const double elastic = o.stored_normal + o.stored_springs;
        out_ << r.stage << ',' << o.time << ',' << s.step_count() << ','
             << (std::isnan(r.strain) ? 0.0 : r.strain) << ',' << r.pair_kc / k2_ << ','
             << o.stress(a, a) / sigma0_ << ',' << o.stress(a, a) << ',' << o.stress(b, b) << ','
             << o.stress(c, c) << ',' << axial_wall / 2 << ',' << lateral_wall / 4 << ','
             << o.coordination << ',' << o.coordination_without_rattlers << ',' << o.solid_fraction
             << ',' << o.contacts << ',' << s.broken_contacts() << ','
             << (elastic > 0 ? (o.kinetic + o.rotational) / elastic : 0.0) << ','
             << std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
             << '\n';
        out_.flush();
      }
      void snapshot(const dem::System &s, const pr::StageRow &r) override
      {
        const std::string name = "particles_strain_" + strain_tag(r.strain) + ".vtu";
        dem::io::write_particles_vtu(dir_ + "/" + name, s.particles(), s.contacts_per_particle());
        pvd_.add(s.time(), name);
      }
      void save_state(const dem::System &s, const pr::StageRow &r) override
      {
        dem::io::save_state(dir_ + "/state_strain_" + strain_tag(r.strain) + ".h5", s.state());
      }

    private:
      std::string dir_;
      double sigma0_;
      int axis_;
      double k2_;
      std::ofstream out_;
      dem::io::PvdCollection pvd_;
      std::chrono::steady_clock::time_point start_;
    };
    /// "any" or a material index.
    int parse_healing_material(const std::string &text)
    {
      if (text == "any")
        return -1;
      std::size_t end = 0;
      int m = -1;
      try
      {
        m = std::stoi(text, &end);
      }
      catch (const std::exception &)
      {
        end = 0;
      }
      if (end == 0 || end != text.size() || m < 0 || m > 255)
        throw std::invalid_argument("Protocol/Uniaxial/Healing/Material: '" + text +
                                    "' is neither 'any' nor a material index (0-based, one per "
                                    "Particles/Density entry)");
      return m;
    }
  } // namespace

  void declare_protocol_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Protocol");
    prm.declare_entry("Stages", "", List(Selection("sinter|relax|uniaxial")),
                      "Stages run in order, e.g. \"sinter, relax\" (sample preparation) or "
                      "\"uniaxial\" (from a prepared sample given as Simulation/Restart file). "
                      "Empty: no protocol, the scene runs Simulation/Number of steps as usual.");
    prm.declare_entry("Stress unit", "0", Double(0),
                      "sigma0 [Pa] of the normalised stress columns; 0: k2 / mean radius.");
    prm.enter_subsection("Sintering");
    prm.declare_entry("Pressure", "1e10", Double(0), "p_s [Pa] on all six walls.");
    prm.declare_entry("Adhesion", "0", Double(0), "Particle kc [N/m] while sintering.");
    declare_static(prm);
    prm.leave_subsection();
    prm.enter_subsection("Relaxation");
    prm.declare_entry("Pressure", "1e7", Double(0), "p_r [Pa] on all six walls (> 0).");
    prm.declare_entry("Adhesion", "1e6", Double(0), "Particle kc [N/m] from now on.");
    prm.declare_entry("Ramp time", "2e-7", Double(0),
                      "Time [s] over which the wall stress is lowered linearly to p_r.");
    prm.declare_entry("Sliding friction", "-1", Double(-1),
                      "Particle sliding friction while relaxing, the scene's restored after it "
                      "(-1: the scene's throughout). The paper states friction for sintering "
                      "only; 0 keeps the contacts of the unloading sample (docs/validation.md).");
    declare_static(prm);
    prm.leave_subsection();
    prm.enter_subsection("Uniaxial");
    prm.declare_entry("Axis", "z", Selection("x|y|z"), "Loading axis; its upper wall moves.");
    prm.declare_entry("Direction", "compression", Selection("compression|tension"), "");
    prm.declare_entry("End strain", "0.05", Double(0),
                      "|eps| reached at half the cosine period, where the stage ends.");
    prm.declare_entry("Period", "4e-6", Double(0), "Period T of the cosine displacement [s].");
    prm.declare_entry("Lateral stress", "1e7", Double(0),
                      "Stress [Pa] held by the four lateral walls (> 0).");
    prm.declare_entry("Plane strain axis", "none", Selection("none|x|y|z"),
                      "A lateral axis whose two walls stay where they are (plane strain across "
                      "it; adhesive walls, Walls/.../Adhesion, hold a contracting sample); "
                      "none: all four lateral walls hold the lateral stress (uniaxial stress).");
    prm.declare_entry("Adhesion", "-1", Double(-1),
                      "Particle kc [N/m] at the start; -1: keep the sample's (after relaxation, "
                      "or the Relaxation/Adhesion when starting from a saved state).");
    prm.declare_entry("Axial wall adhesion", "1e8", Double(-1),
                      "kc [N/m] the two axial walls get at the start of loading (paper: 20 k2, "
                      "so that the end layers follow the loading wall in tension); -1: keep the "
                      "walls' (examples/paper gives it them from the sintering on, "
                      "Walls/z-/Adhesion).");
    prm.declare_entry("Resume", "false", Bool(),
                      "Continue a uniaxial stage from a state it saved (Simulation/Restart file "
                      "= state_strain_<eps>.h5): same L0, programme and time origin.");
    prm.declare_entry("Row strain interval", "2.5e-4", Double(0), "|eps| between curve rows.");
    prm.declare_entry("Snapshot strains", "", Anything(),
                      "Comma-separated |eps| at which VTU snapshots are written.");
    prm.declare_entry("Save strains", "", Anything(),
                      "Comma-separated |eps| at which the state is saved (healing branches).");
    prm.enter_subsection("Healing");
    prm.declare_entry("Trigger", "none", Selection("none|strain|time|stiffness loss|broken rate"),
                      "strain: |eps| >= At; time: stage time >= At [s]; stiffness loss: "
                      "1 - tangent/C1 >= At; broken rate: broken contacts per contact per unit "
                      "strain >= At.");
    prm.declare_entry("At", "0", Double(0), "Trigger level.");
    prm.declare_entry("Adhesion", "5e6", Double(0), "kc [N/m] reached.");
    prm.declare_entry("Ramp time", "0", Double(0),
                      "Time [s] over which kc rises linearly to its new value; 0: at once (local "
                      "healing is always at once).");
    prm.declare_entry("Where", "all", Selection("all|damaged|region"),
                      "all: every contact, existing and new (the paper); damaged: contacts "
                      "broken since the last healing (pairs still in the neighbour lists) or "
                      "pulling on the tensile branch; region: pairs whose midpoint lies in the "
                      "slab below. Local healing keeps a kc per contact (switched on only then).");
    prm.declare_entry("Region axis", "z", Selection("x|y|z"), "Axis across the healing slab.");
    prm.declare_entry("Region from", "0", Double(0, 1),
                      "Lower slab bound, as a fraction of the sample's extent along the axis.");
    prm.declare_entry("Region to", "1", Double(0, 1), "Upper slab bound (fraction).");
    prm.declare_entry("Material", "any", Anything(),
                      "Species: heal only the contacts (among those Where selects) that have a "
                      "particle of this material, e.g. 1 for the healing agent's (local healing, "
                      "at once); any: the pairs of the Contact section's law (pairs with a law "
                      "of their own, Contact a-b, keep theirs, as in a global event).");
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
  }

  ProtocolScene parse_protocol_parameters(ParameterHandler &prm)
  {
    ProtocolScene s;
    prm.enter_subsection("Protocol");
    std::stringstream stages(prm.get("Stages"));
    std::string item;
    while (std::getline(stages, item, ','))
    {
      item.erase(0, item.find_first_not_of(" \t"));
      item.erase(item.find_last_not_of(" \t") + 1);
      if (!item.empty())
        s.stages.push_back(item);
    }
    s.stress_unit = prm.get_double("Stress unit");
    prm.enter_subsection("Sintering");
    s.sinter.pressure = prm.get_double("Pressure");
    s.sinter.pair_kc = prm.get_double("Adhesion");
    s.sinter.until = parse_static(prm, s.sinter.output_interval);
    prm.leave_subsection();
    prm.enter_subsection("Relaxation");
    s.relax.pressure = prm.get_double("Pressure");
    s.relax.pair_kc = prm.get_double("Adhesion");
    s.relax.ramp_time = prm.get_double("Ramp time");
    if (prm.get_double("Sliding friction") >= 0)
      s.relax.sliding_friction = prm.get_double("Sliding friction");
    s.relax.until = parse_static(prm, s.relax.output_interval);
    prm.leave_subsection();
    prm.enter_subsection("Uniaxial");
    pr::UniaxialConfig &u = s.uniaxial;
    u.axis = prm.get("Axis")[0] - 'x';
    u.tension = prm.get("Direction") == "tension";
    u.end_strain = prm.get_double("End strain");
    u.period = prm.get_double("Period");
    u.lateral_stress = prm.get_double("Lateral stress");
    const std::string plane = prm.get("Plane strain axis");
    u.plane_strain_axis = plane == "none" ? -1 : plane[0] - 'x';
    if (u.plane_strain_axis == u.axis)
      throw std::invalid_argument("Protocol/Uniaxial/Plane strain axis = " + plane +
                                  " is the loading axis: choose a lateral axis, or none");
    const double kc = prm.get_double("Adhesion"), wall_kc = prm.get_double("Axial wall adhesion");
    u.pair_kc = kc < 0 ? NAN : kc;
    u.axial_wall_kc = wall_kc < 0 ? NAN : wall_kc;
    u.resume = prm.get_bool("Resume");
    u.row_strain_interval = prm.get_double("Row strain interval");
    try
    {
      u.snapshot_strains = parse_list(prm.get("Snapshot strains"));
      u.save_strains = parse_list(prm.get("Save strains"));
    }
    catch (const std::exception &)
    {
      throw std::invalid_argument("Protocol/Uniaxial/Snapshot strains and Save strains must be "
                                  "comma-separated numbers");
    }
    prm.enter_subsection("Healing");
    const int healing_material = parse_healing_material(prm.get("Material"));
    if (prm.get("Trigger") != "none")
      u.healing.push_back({pr::parse_healing_trigger(prm.get("Trigger")), prm.get_double("At"),
                           prm.get_double("Adhesion"), prm.get_double("Ramp time"),
                           pr::parse_healing_where(prm.get("Where")),
                           int(prm.get("Region axis")[0] - 'x'), prm.get_double("Region from"),
                           prm.get_double("Region to"), healing_material});
    prm.leave_subsection();
    prm.leave_subsection();
    prm.leave_subsection();
    // bad values are refused before any stage runs (not after a long preparation)
    auto has = [&](const char *st)
    { return std::find(s.stages.begin(), s.stages.end(), st) != s.stages.end(); };
    if (has("sinter") && !(s.sinter.pressure > 0))
      throw std::invalid_argument("Protocol/Sintering/Pressure must be > 0");
    if (has("relax") && !(s.relax.pressure > 0))
      throw std::invalid_argument("Protocol/Relaxation/Pressure must be > 0 (a small value such as "
                                  "1e-5 sigma0 stands for \"virtually zero\")");
    if (has("uniaxial") && !(u.end_strain > 0 && u.period > 0 && u.lateral_stress > 0))
      throw std::invalid_argument("uniaxial loading needs Protocol/Uniaxial/End strain > 0, "
                                  "Period > 0 and Lateral stress > 0");
    if (u.resume && (s.stages.size() != 1 || s.stages[0] != "uniaxial"))
      throw std::invalid_argument("Protocol/Uniaxial/Resume = true continues a saved uniaxial "
                                  "stage: set Stages = uniaxial");
    return s;
  }

  int run_protocol(dem::System &system, const ProtocolScene &scene, const std::string &output)
  {
    const double sigma0 = scene.stress_unit > 0
                              ? scene.stress_unit
                              : system.pair_contact().k2_max / system.particles().mean_radius();
    CurveRecorder curve(output, system, sigma0, scene.uniaxial.axis, scene.uniaxial.resume);
    std::ofstream summary(output + "/stages.csv");
    summary << std::setprecision(6)
            << "stage,steps,converged,solid_fraction,coordination,coordination_no_rattlers,"
               "peak_stress_over_sigma0,peak_strain,initial_stiffness_over_sigma0,"
               "healed_at_strain,wall_seconds\n";
    pr::UniaxialConfig uniaxial = scene.uniaxial;
    if (std::isnan(uniaxial.pair_kc))
      uniaxial.pair_kc = scene.relax.pair_kc; // a state does not carry kc: the sample's is this
    for (const std::string &stage : scene.stages)
    {
      const auto start = std::chrono::steady_clock::now();
      pr::StageOutcome o;
      double peak = NAN, peak_strain = NAN, c1 = NAN, healed = NAN;
      if (stage == "sinter")
        o = pr::sinter(system, scene.sinter, &curve);
      else if (stage == "relax")
        o = pr::relax(system, scene.relax, &curve);
      else
      {
        pr::UniaxialOutcome u = pr::load_uniaxially(system, uniaxial, &curve);
        o = u;
        peak = u.peak_stress / sigma0;
        peak_strain = u.peak_strain;
        c1 = uniaxial.resume ? NAN : u.initial_stiffness / sigma0; // resumed: no start seen
        if (!u.healing.empty())
          healed = u.healing.front().strain;
        for (const pr::HealingRecord &h : u.healing)
          std::cerr << "fe2dem rve: healed at eps " << h.strain << ": kc " << h.kc_from << " -> "
                    << h.kc_to << " N/m for " << h.healed_pairs << " of " << h.listed_pairs
                    << " listed pairs (" << h.touching_pairs << " touching)\n";
        std::ofstream lost(output + "/lost_contacts.csv");
        lost << "axial_position_over_length,lost_contacts\n";
        for (std::size_t b = 0; b < u.lost_contacts.size(); ++b)
          lost << (b + 0.5) / u.lost_contacts.size() << ',' << u.lost_contacts[b] << '\n';
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      summary << stage << ',' << o.steps << ',' << o.converged << ',' << o.last.solid_fraction
              << ',' << o.last.coordination << ',' << o.last.coordination_without_rattlers << ','
              << peak << ',' << peak_strain << ',' << c1 << ',' << healed << ',' << seconds << '\n';
      summary.flush();
      dem::io::save_state(output + "/state_after_" + stage + ".h5", system.state());
      std::cerr << "fe2dem rve: stage " << stage << ": " << o.steps << " steps, "
                << (o.converged ? "done" : "NOT converged (Maximum steps reached)")
                << ", solid fraction " << o.last.solid_fraction << ", coordination "
                << o.last.coordination << ", " << seconds << " s\n";
    }
    return 0;
  }
} // namespace fe2dem::apps
