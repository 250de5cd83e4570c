#include "sample_set.h"

#include "collective.h"
#include "dem_parameters.h"

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace fe2dem::coupling
{
  using dealii::ParameterHandler;
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  void declare_sample_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Sample");
    prm.declare_entry("Source", "prepare", Selection("prepare|file"),
                      "prepare: periodic samples made here (sintered and relaxed, see "
                      "Preparation), one per Particle counts x Seeds entry; file: the prepared "
                      "samples of Files.");
    prm.declare_entry("Files", "", List(Anything(), 0, 10000),
                      "Prepared periodic samples (HDF5 written by a material point's save, e.g. "
                      "the cache files of an earlier run), relative to this .prm file. Samples "
                      "with the same particle count count as seeds of one RVE size.");
    prm.declare_entry("Particle counts", "200", List(Integer(8), 1, 1000),
                      "RVE sizes to prepare: number of spheres of each sample.");
    prm.declare_entry("Seeds", "1", List(Integer(0), 1, 1000),
                      "Random seeds: every size is prepared with each; curves give mean and "
                      "spread over them.");
    prm.declare_entry("Cache", "true", Bool(),
                      "Keep prepared samples in OUTPUT/samples/ (the name holds a hash of every "
                      "input of the preparation) and reuse them on the next run.");
    prm.declare_entry("Cache folder", "", Anything(),
                      "Where prepared samples are cached; empty: OUTPUT/samples/. A folder "
                      "shared by several jobs prepares each sample once for all of them.");
    prm.declare_entry("Density", "2000", Double(0), "Particle density [kg/m^3].");
    prm.declare_entry("Initial solid fraction", "0.3", Double(0, 0.4),
                      "Solid fraction of the loose random gas in the periodic cube.");
    declare_radius_parameters(prm);
    prm.enter_subsection("Preparation");
    prm.declare_entry("Precompression rate", "0", Double(0),
                      "Isotropic compression at this strain rate [1/s] until the pressure first "
                      "reaches the sintering pressure; 0: the servo alone from the start (a "
                      "loose gas carries no stress, so the servo compresses at its cap).");
    prm.declare_entry("Sintering pressure", "1e10", Double(0),
                      "p_s [Pa] held on all three normal components while sintering (> 0).");
    prm.declare_entry("Sintering adhesion", "0", Double(0), "Particle kc [N/m] while sintering.");
    prm.declare_entry("Relaxed pressure", "1e7", Double(0),
                      "p_r [Pa] of the relaxed sample (> 0; 1e-5 sigma0 stands for \"virtually "
                      "zero\").");
    prm.declare_entry("Adhesion", "1e6", Double(0),
                      "Particle kc [N/m] of the relaxed sample (paper: k2/5).");
    prm.declare_entry("Ramp time", "2e-7", Double(0),
                      "Time [s] over which the pressure falls linearly from p_s to p_r.");
    prm.declare_entry("Sliding friction", "0", Double(-1),
                      "Particle sliding friction while relaxing, the contact law's restored "
                      "for the relaxed sample. 0 (default): frictionless unloading, as the "
                      "study's walled sample (its relaxed packing, C1 = 0.24 sigma0, "
                      "docs/validation.md); -1: the law's throughout.");
    declare_static_criterion(prm);
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Contact");
    declare_contact_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Simulation");
    declare_step_parameters(prm);
    prm.leave_subsection();
  }

  SampleSetup parse_sample_parameters(ParameterHandler &prm)
  {
    SampleSetup s;
    prm.enter_subsection("Sample");
    s.prepare = prm.get("Source") == "prepare";
    s.files = list_entries(prm.get("Files"));
    for (const double c : list_numbers(prm.get("Particle counts")))
      s.counts.push_back(std::size_t(c));
    for (const double c : list_numbers(prm.get("Seeds")))
      s.seeds.push_back(std::uint64_t(c));
    s.cache = prm.get_bool("Cache");
    s.cache_folder = prm.get("Cache folder");
    s.recipe.packing.density = prm.get_double("Density");
    s.recipe.packing.solid_fraction = prm.get_double("Initial solid fraction");
    s.recipe.packing.radii = parse_radius_parameters(prm);
    prm.enter_subsection("Preparation");
    dem::rve::PreparationSettings &p = s.recipe.preparation;
    p.precompression_rate = prm.get_double("Precompression rate");
    p.sintering_pressure = prm.get_double("Sintering pressure");
    p.sintering_kc = prm.get_double("Sintering adhesion");
    p.relaxed_pressure = prm.get_double("Relaxed pressure");
    p.relaxed_kc = prm.get_double("Adhesion");
    p.ramp_time = prm.get_double("Ramp time");
    if (prm.get_double("Sliding friction") >= 0)
      p.relaxed_sliding_friction = prm.get_double("Sliding friction");
    p.until = parse_static_criterion(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    if (!s.prepare && s.files.empty())
      throw std::invalid_argument("Sample/Source = file needs Sample/Files (prepared samples)");
    if (s.prepare && !(s.recipe.packing.solid_fraction > 0))
      throw std::invalid_argument("Sample/Initial solid fraction must be > 0 (the periodic cube "
                                  "is sized for it)");
    if (s.prepare && !(p.sintering_pressure > 0 && p.relaxed_pressure > 0))
      throw std::invalid_argument("Sample/Preparation/Sintering pressure and Relaxed pressure "
                                  "must be > 0");

    prm.enter_subsection("Contact");
    s.recipe.scene.pair_contact = parse_contact_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Simulation");
    s.progress = parse_step_parameters(prm, s.recipe.scene.settings, s.recipe.time_step_fraction,
                                       s.recipe.skin_in_radii);
    prm.leave_subsection();
    return s;
  }

  std::vector<SampleFile> provide_samples(const SampleSetup &s, const std::string &folder,
                                          const std::string &output_folder, MPI_Comm comm)
  {
    const std::string cache_folder =
        s.cache_folder.empty() ? output_folder + "/samples" : s.cache_folder;
    std::vector<SampleFile> list;
    if (!s.prepare)
    {
      for (std::size_t f = 0; f < s.files.size(); ++f)
      {
        std::filesystem::path file = s.files[f];
        if (file.is_relative())
          file = std::filesystem::path(folder) / file;
        if (!std::filesystem::exists(file))
          throw std::invalid_argument("Sample/Files: '" + file.string() +
                                      "' does not exist "
                                      "(relative paths start at " +
                                      folder + ")");
        list.push_back({file.stem().string(), file.string(), 0, f});
      }
      return list;
    }
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    if (rank == 0)
      std::filesystem::create_directories(cache_folder);
    for (const std::size_t count : s.counts)
      for (const std::uint64_t seed : s.seeds)
      {
        const std::string label = "n" + std::to_string(count) + "_seed" + std::to_string(seed);
        list.push_back(
            {label,
             cache_folder + "/" + label + "_" + dem::rve::recipe_key(s.recipe, count, seed) + ".h5",
             count, seed});
      }
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < list.size(); ++k)
      if (!s.cache || !std::filesystem::exists(list[k].file))
        todo.push_back(k);
    MPI_Barrier(comm); // all ranks see the same missing samples before one is written
    std::string error;
    for (std::size_t t = std::size_t(rank); t < todo.size() && error.empty();
         t += std::size_t(size))
      try
      {
        dem::rve::prepare_sample(s.recipe, list[todo[t]].particles, list[todo[t]].seed,
                                 list[todo[t]].file, std::cerr);
      }
      catch (const std::exception &e)
      {
        error = "preparing sample " + list[todo[t]].label + ": " + e.what();
      }
    throw_on_any_rank(error, comm);
    MPI_Barrier(comm); // every cache file is written before anyone reads one
    return list;
  }
} // namespace fe2dem::coupling
