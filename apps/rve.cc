// `fe2dem rve SCENE.prm`: a standalone DEM run (a representative volume between walls).
#include "prm_dem.h"
#include "prm_protocol.h"
#include "subcommands.h"

#include "dem/initial_scene.h"
#include "dem/io/particles_csv.h"
#include "dem/io/state_file.h"
#include "dem/protocols/stage_order.h"
#include "dem/runner.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

namespace fe2dem::apps
{
  namespace
  {
    const char *const kUsage =
        "usage: fe2dem rve SCENE.prm [--set \"Section/Name=value\"]... [--output DIR]\n"
        "       fe2dem rve --print-parameters\n"
        "Runs a DEM scene; writes curve.csv, particles_final.csv, state_final.h5 and (with a\n"
        "Snapshot interval) particles.pvd + VTU files to DIR (default: output/rve).\n"
        "With Protocol/Stages (sinter, relax, uniaxial) it runs the self-healing study's stages\n"
        "instead and writes curve.csv, stages.csv and the states after each stage.\n";

    dem::Particles make_particles(RveScene &scene)
    {
      if (!scene.generate)
        return dem::io::read_particles_csv(scene.particle_file, scene.densities);
      dem::Particles P = dem::generate_random_packing(scene.packing, scene.box);
      if (scene.densities.size() > 1)
        dem::assign_materials(P, scene.densities, scene.material_fractions, scene.packing.seed);
      return P;
    }

    /// Particles/Material regions on the particles a run starts with, saying how many moved.
    void apply_material_regions(dem::Particles &P, const RveScene &scene)
    {
      if (scene.material_regions.empty())
        return;
      const std::size_t n =
          dem::assign_material_regions(P, scene.material_regions, scene.densities);
      std::cerr << "fe2dem rve: Particles/Material regions: " << n << " of " << P.size()
                << " particles in the regions\n";
    }

    /// Places every wall on its face of the (possibly resized) box.
    void place_walls(RveScene &scene)
    {
      for (dem::Wall &w : scene.walls)
        w.position = w.start_position =
            w.side > 0 ? scene.box.lower[w.axis] : scene.box.upper[w.axis];
    }

    /// Continues `system` from the state in `file`, naming the file when the state belongs to
    /// another kind of scene.
    void restore_from(dem::System &system, const dem::SystemState &state, const std::string &file,
                      bool adapt_effects)
    {
      try
      {
        system.restore(state, adapt_effects);
      }
      catch (const std::invalid_argument &e)
      {
        throw std::invalid_argument("Simulation/Restart file '" + file +
                                    "' cannot continue this scene: " + e.what());
      }
    }

    double time_step(const RveScene &scene, const dem::Particles &P)
    {
      if (scene.settings.time_step > 0)
        return scene.settings.time_step;
      const std::vector<dem::Wall> none;
      return scene.time_step_fraction *
             dem::shortest_contact_time(P, scene.pair_laws,
                                        scene.time_step_of_pairs ? none : scene.walls)
                 .tc;
    }
  } // namespace

  int rve_main(int argc, char **argv)
  {
    dealii::ParameterHandler prm;
    declare_rve_parameters(prm);
    declare_protocol_parameters(prm);
    std::string file, output = "output/rve";
    std::vector<std::string> overrides;
    for (int a = 1; a < argc; ++a)
    {
      const std::string arg = argv[a];
      if (arg == "--print-parameters")
      {
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
        return 0;
      }
      if (arg == "--help" || arg == "-h")
      {
        std::cout << kUsage;
        return 0;
      }
      if ((arg == "--set" || arg == "--output") && a + 1 < argc)
        (arg == "--set" ? (void)overrides.push_back(argv[++a]) : (void)(output = argv[++a]));
      else if (arg.rfind("--", 0) == 0 || !file.empty())
      {
        std::cerr << "fe2dem rve: unexpected argument '" << arg << "'\n" << kUsage;
        return 2;
      }
      else
        file = arg;
    }
    if (file.empty() && overrides.empty())
    {
      std::cerr << kUsage;
      return 2;
    }
    // The species' contact sections are named in the file: a first pass reads their names.
    dealii::ParameterHandler job;
    declare_rve_parameters(job, read_species_sections(file, overrides));
    declare_protocol_parameters(job);
    read_parameters(job, file, overrides);
    RveScene scene = parse_rve_parameters(job);
    const ProtocolScene protocol = parse_protocol_parameters(job);
    for (const auto &e : protocol.uniaxial.healing)
      if (e.material >= int(scene.densities.size()))
        throw std::invalid_argument(
            "Protocol/Uniaxial/Healing/Material = " + std::to_string(e.material) +
            ": the scene has " + std::to_string(scene.densities.size()) +
            " materials (0-based, one per Particles/Density entry)");
    // data files named in the scene are relative to the scene file
    const std::filesystem::path folder = file.empty()
                                             ? std::filesystem::current_path()
                                             : std::filesystem::absolute(file).parent_path();
    for (std::string *path : {&scene.particle_file, &scene.restart_file})
      if (!path->empty() && std::filesystem::path(*path).is_relative())
        *path = (folder / *path).string();

    if (protocol.uniaxial.resume && !scene.material_regions.empty())
      throw std::invalid_argument(
          "Particles/Material regions with Protocol/Uniaxial/Resume = true: a resumed loading "
          "continues its saved state exactly, materials included; remove the regions (the state "
          "carries those of the run that saved it)");
    // A protocol continuing a saved sample takes its particles (and so its time step) from it.
    std::unique_ptr<dem::SystemState> saved;
    if (!protocol.stages.empty() && !scene.restart_file.empty())
    {
      saved = std::make_unique<dem::SystemState>(dem::io::load_state(scene.restart_file));
      if (saved->periodic || saved->wall_position.size() != scene.walls.size())
        throw std::invalid_argument(
            "Simulation/Restart file '" + scene.restart_file +
            "' cannot continue this scene: it holds " +
            (saved->periodic ? std::string("a periodic sample (a material point)")
                             : std::to_string(saved->wall_position.size()) + " walls") +
            ", the scene has " + std::to_string(scene.walls.size()) + " walls");
    }
    dem::protocols::check_stage_order(protocol.stages, saved ? saved->protocol_stage : "none",
                                      protocol.uniaxial, scene.restart_file);
    if (saved)
      apply_material_regions(saved->particles, scene); // the restore takes them from there
    dem::Particles particles = saved ? saved->particles : make_particles(scene);
    if (!saved && scene.restart_file.empty())
      apply_material_regions(particles, scene);
    // ... and its box: the walls start where the saved ones are (restore moves them there anyway;
    // the check that every particle lies inside the walls must see the saved box)
    if (saved && saved->wall_position.size() == scene.walls.size())
      for (std::size_t w = 0; w < scene.walls.size(); ++w)
        (scene.walls[w].side > 0 ? scene.box.lower : scene.box.upper)[scene.walls[w].axis] =
            saved->wall_position[w];
    place_walls(scene);
    scene.settings.time_step = time_step(scene, particles);
    scene.settings.skin = scene.skin_in_radii * particles.min_radius();
    scene.settings.local_adhesion = protocol.heals_locally();
    dem::System system(std::move(particles), scene.box, scene.walls, scene.pair_laws,
                       scene.settings);
    if (!system.time_step_warning().empty())
      std::cerr << "fe2dem rve: " << system.time_step_warning() << '\n';

    // Everything is checked before the output folder is made: a refused run leaves nothing.
    if (saved)
      restore_from(system, *saved, scene.restart_file, true); // a variant may add friction modes
    else if (!scene.restart_file.empty())
    {
      dem::SystemState state = dem::io::load_state(scene.restart_file);
      apply_material_regions(state.particles, scene);
      restore_from(system, state, scene.restart_file, false);
    }
    else
      dem::check_initial_scene(system, scene.allow_overlaps);

    scene.plan.continued =
        !scene.restart_file.empty() && !saved && std::filesystem::exists(output + "/curve.csv");
    std::filesystem::create_directories(output);
    scene.plan.output_dir = output;
    if (!protocol.stages.empty())
    {
      std::string stages;
      for (const std::string &st : protocol.stages)
        stages += (stages.empty() ? "" : ", ") + st;
      std::cerr << "fe2dem rve: protocol " << stages << ", " << system.particles().size()
                << " particles, dt = " << system.settings().time_step << " s = tc/"
                << system.contact_time().tc / system.settings().time_step << " -> " << output
                << '\n';
      try
      {
        return run_protocol(system, protocol, output);
      }
      catch (const dem::SimulationDiverged &e)
      {
        std::cerr << "fe2dem rve: error: " << e.what() << '\n';
        dem::io::save_state(output + "/state_last_good.h5", system.state());
        return 3;
      }
    }

    const double dt = system.settings().time_step;
    scene.plan.steps =
        scene.end_time > 0
            ? std::uint64_t(std::max(0.0, std::ceil((scene.end_time - system.time()) / dt - 1e-9)))
            : scene.steps;
    std::cerr << "fe2dem rve: " << system.particles().size() << " particles, "
              << system.walls().size() << " walls, dt = " << dt << " s = tc/"
              << system.contact_time().tc / dt << " (tc = " << system.contact_time().tc << " s), "
              << scene.plan.steps << " steps -> " << output << '\n';
    try
    {
      dem::run(system, scene.plan);
    }
    catch (const dem::SimulationDiverged &e)
    {
      std::cerr << "fe2dem rve: error: " << e.what() << "; the last good state is in " << output
                << "/state_last_good.h5\n";
      return 3;
    }
    return 0;
  }
} // namespace fe2dem::apps
