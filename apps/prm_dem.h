#pragma once
// The .prm description of a DEM scene for `fe2dem rve`: declaration (names, defaults,
// documentation, ranges) and translation into the DEM engine's plain config structs.
#include "dem/contact_parameters.h"
#include "dem/generate.h"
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
    dem::PackingSpec packing;               ///< when generating
    std::string particle_file;              ///< when reading
    std::vector<double> densities;          ///< per material
    std::vector<double> material_fractions; ///< per material, when generating
    dem::Box box;
    std::vector<dem::Wall> walls;
    dem::ContactParameters contact;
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

  void declare_rve_parameters(dealii::ParameterHandler &prm);
  RveScene parse_rve_parameters(dealii::ParameterHandler &prm);

  /// Mean radius, Radius standard deviation (relative), Radius truncation: Gaussian radii.
  void declare_radius_parameters(dealii::ParameterHandler &prm);
  dem::RadiusDistribution parse_radius_parameters(dealii::ParameterHandler &prm);

  /// Time step (or its fraction of tc), neighbour skin, energy tracking, background damping and
  /// the progress line, in the current subsection: what every DEM run is stepped with.
  void declare_step_parameters(dealii::ParameterHandler &prm);
  /// Fills those fields of `settings` (time_step 0: use time_step_fraction of tc; the skin is in
  /// smallest radii) and returns whether to show progress.
  bool parse_step_parameters(dealii::ParameterHandler &prm, dem::SimulationSettings &settings,
                             double &time_step_fraction, double &skin_in_radii);

  /// Declares k1, k2, kc, phi_f, gamma and the three sliders in the current subsection.
  void declare_contact_parameters(dealii::ParameterHandler &prm);
  dem::ContactParameters parse_contact_parameters(dealii::ParameterHandler &prm);

  /// Reads `file` (if not empty) and then applies each "Section/Sub/Name=value" override;
  /// errors name the parameter and the file.
  /// With `skip_undefined`, sections and entries that are not declared (and overrides naming
  /// them) are skipped: a first pass that reads the names of sections declared later.
  void read_parameters(dealii::ParameterHandler &prm, const std::string &file,
                       const std::vector<std::string> &overrides, bool skip_undefined = false);
} // namespace fe2dem::apps
