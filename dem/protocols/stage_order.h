#pragma once
// Which stages of the study can follow which. Each stage runs on the state the one before it
// left, the first on a fresh packing or on a restart file's state, whose label
// (SystemState::protocol_stage, set by each stage) says which stage made it: loading a packing
// that was never sintered, or resuming a loading from another stage's state, would run to a
// result that does not describe the study's sample.
#include "uniaxial.h"

#include <string>
#include <vector>

namespace fe2dem::dem::protocols
{
  /// The label load_uniaxially gives its states: "uniaxial <axis> <compression|tension>".
  std::string uniaxial_stage_label(const UniaxialConfig &c);

  /// Throws std::invalid_argument when `stages` (sinter, relax, uniaxial) cannot run in this
  /// order on a state labelled `start` ("none": a fresh packing; "unknown": a file from before
  /// labels, whose first stage is not checked), naming the stage, what it needs and the fix.
  /// `source` names the starting state's file for the message.
  void check_stage_order(const std::vector<std::string> &stages, const std::string &start,
                         const UniaxialConfig &uniaxial, const std::string &source);
} // namespace fe2dem::dem::protocols
