#pragma once
// The .prm description of a DEM scene for `fe2dem rve`: declaration (names, defaults,
// documentation, ranges) and translation into the DEM engine's plain config structs.
#include "coupling/dem_parameters.h"
#include "dem/contact_parameters.h"
#include "dem/contact_table.h"
#include "dem/generate.h"
#include "dem/material_regions.h"
#include "dem/runner.h"
#include "dem/system.h"
#include "dem/walls.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace fe2dem::apps
{
  struct RveScene
  {
    bool generate = true;
    dem::PackingSpec packing;                          ///< when generating
    std::string particle_file;                         ///< when reading
    std::vector<double> densities;                     ///< per material
    std::vector<double> material_fractions;            ///< per material, when generating
    std::vector<dem::MaterialRegion> material_regions; ///< applied to the starting particles
    dem::Box box;
    std::vector<dem::Wall> walls;
    dem::ContactParameters contact; ///< the Contact section: pairs without a law of their own
    dem::ContactTable pair_laws;    ///< every pair of materials' law (species)
    dem::SimulationSettings settings;
    double time_step_fraction = 0;   ///< of tc, used when settings.time_step == 0
    bool time_step_of_pairs = false; ///< that tc of the particle pairs only (else walls too)
    double skin_in_radii = 0;
    double end_time = 0;
    std::uint64_t steps = 0;
    dem::RunPlan plan;
    bool allow_overlaps = false;
    std::string restart_file;
  };

  /// The contact sections a scene names for its species: `Contact a-b` for each pair of
  /// Contact/Own laws for pairs, `Wall contact m` for each of Wall contact/Own laws for materials.
  struct SpeciesSections
  {
    std::vector<std::string> pairs;     ///< "a-b" as listed
    std::vector<std::string> materials; ///< "m" as listed
  };

  /// Declares a scene's parameters; `species` adds the sections it names (read them first with
  /// read_species_sections).
  void declare_rve_parameters(dealii::ParameterHandler &prm, const SpeciesSections &species = {});
  /// The species sections named in `file` and `overrides` (a first pass over the parameters).
  SpeciesSections read_species_sections(const std::string &file,
                                        const std::vector<std::string> &overrides);
  RveScene parse_rve_parameters(dealii::ParameterHandler &prm);

  // The contact, radius and stepping pieces are shared with the FE^2 material (coupling/).
  using coupling::declare_contact_parameters;
  using coupling::declare_radius_parameters;
  using coupling::declare_step_parameters;
  using coupling::parse_contact_parameters;
  using coupling::parse_radius_parameters;
  using coupling::parse_step_parameters;

  /// Reads `file` (if not empty) and then applies each "Section/Sub/Name=value" override;
  /// errors name the parameter and the file.
  /// With `skip_undefined`, sections and entries that are not declared (and overrides naming
  /// them) are skipped: a first pass that reads the names of sections declared later.
  void read_parameters(dealii::ParameterHandler &prm, const std::string &file,
                       const std::vector<std::string> &overrides, bool skip_undefined = false);
} // namespace fe2dem::apps
