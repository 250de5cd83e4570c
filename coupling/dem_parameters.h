#pragma once
// The .prm pieces of a DEM run that several commands and the FE^2 material share: the contact
// law, the radii, the stepping settings and the static criterion, each declared in the current
// subsection (names, defaults, ranges, documentation) and read back into the engine's structs.
#include "dem/contact_parameters.h"
#include "dem/generate.h"
#include "dem/protocols/stage.h"
#include "dem/system.h"

#include <deal.II/base/parameter_handler.h>

#include "dem/rve/material_point.h"

#include <string>
#include <vector>

namespace fe2dem::coupling
{
  /// The entries of a ','-separated .prm list, empty ones dropped.
  std::vector<std::string> list_entries(const std::string &list);
  /// The numbers of a ','-separated .prm list.
  std::vector<double> list_numbers(const std::string &list);

  /// How an increment is driven: Steps per increment (or a Strain rate with Minimum steps) and
  /// Relaxation steps, in the current subsection, with @p what saying what an increment is.
  void declare_increment_parameters(dealii::ParameterHandler &prm, const std::string &what);
  /// Fills steps, strain_rate, min_steps and relax_steps of @p load; refuses zero steps without
  /// a strain rate, naming the parameter under @p section (e.g. "Material/RVE/").
  void parse_increment_parameters(dealii::ParameterHandler &prm, dem::rve::LoadSettings &load,
                                  const std::string &section);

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
