#pragma once
// The `Protocol` section of an `fe2dem rve` scene: the study's stages (sinter, relax, uniaxial,
// with healing events) chained in a .prm, and their outputs. Without stages the rve command runs
// plain steps exactly as before.
#include "coupling/dem_parameters.h"
#include "dem/protocols/relaxation.h"
#include "dem/protocols/sintering.h"
#include "dem/protocols/uniaxial.h"

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace fe2dem::apps
{
  struct ProtocolScene
  {
    std::vector<std::string> stages; ///< in order; empty: no protocol
    double stress_unit = 0;          ///< sigma0 [Pa]; 0: k^_2 / mean radius
    dem::protocols::SinteringConfig sinter;
    dem::protocols::RelaxationConfig relax;
    dem::protocols::UniaxialConfig uniaxial;

    /// A healing event acts on chosen contacts only: the system must keep a kc per contact.
    bool heals_locally() const
    {
      for (const auto &e : uniaxial.healing)
        if (e.local())
          return true;
      return false;
    }
  };

  void declare_protocol_parameters(dealii::ParameterHandler &prm);
  /// Energy ratio, Stress tolerance, Check interval, Maximum steps (when a stage is static), in
  /// the current subsection; shared by every stage that runs until static.
  using coupling::declare_static_criterion;
  using coupling::parse_static_criterion;
  ProtocolScene parse_protocol_parameters(dealii::ParameterHandler &prm);

  /// Runs the stages on `system` (prepared and possibly restored by the caller) and writes to
  /// `output`: curve.csv, stages.csv, state_after_<stage>.h5, state_strain_<eps>.h5 at the
  /// save strains, particles_strain_<eps>.vtu at the snapshot strains, lost_contacts.csv.
  int run_protocol(dem::System &system, const ProtocolScene &scene, const std::string &output);
} // namespace fe2dem::apps
