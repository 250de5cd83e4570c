#pragma once
// The .prm pieces of a DEM run that several commands and the FE^2 material share: the contact
// law, the radii, the stepping settings and the static criterion, each declared in the current
// subsection (names, defaults, ranges, documentation) and read back into the engine's structs.
#include "dem/contact_parameters.h"
#include "dem/generate.h"
#include "dem/protocols/stage.h"
#include "dem/system.h"

#include <deal.II/base/parameter_handler.h>

namespace fe2dem::coupling
{
  /// k1, k2, kc, phi_f, gamma and the three sliders.
  void declare_contact_parameters(dealii::ParameterHandler &prm);
  dem::ContactParameters parse_contact_parameters(dealii::ParameterHandler &prm);

  /// Mean radius, Radius standard deviation (relative), Radius truncation: Gaussian radii.
  void declare_radius_parameters(dealii::ParameterHandler &prm);
  dem::RadiusDistribution parse_radius_parameters(dealii::ParameterHandler &prm);

  /// Time step (or its fraction of tc), neighbour skin, energy tracking, background damping and
  /// the progress line: what every DEM run is stepped with.
  void declare_step_parameters(dealii::ParameterHandler &prm);
  /// Fills those fields of `settings` (time_step 0: use time_step_fraction of tc; the skin is in
  /// smallest radii) and returns whether to show progress.
  bool parse_step_parameters(dealii::ParameterHandler &prm, dem::SimulationSettings &settings,
                             double &time_step_fraction, double &skin_in_radii);

  /// Energy ratio, stress tolerance, check interval, maximum steps of a stage run until static.
  void declare_static_criterion(dealii::ParameterHandler &prm);
  dem::protocols::StaticCriterion parse_static_criterion(dealii::ParameterHandler &prm);
} // namespace fe2dem::coupling
