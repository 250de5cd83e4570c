#include "stage_order.h"

#include <algorithm>
#include <stdexcept>

namespace fe2dem::dem::protocols
{
  std::string uniaxial_stage_label(const UniaxialConfig &c)
  {
    return std::string("uniaxial ") + "xyz"[c.axis] + (c.tension ? " tension" : " compression") +
           (c.plane_strain_axis >= 0 ? std::string(", plane strain ") + "xyz"[c.plane_strain_axis]
                                     : std::string());
  }

  namespace
  {
    /// The labels a stage may start from, and what to do otherwise.
    struct Requirement
    {
      std::vector<std::string> after;
      std::string needs, fix;
    };

    Requirement requirement(const std::string &stage, const UniaxialConfig &u)
    {
      if (stage == "sinter")
        return {{"none", "sinter"},
                "a fresh packing",
                "sintering makes the sample: put sinter first and start from a fresh packing "
                "(no Simulation/Restart file, or one that an unfinished sintering left)"};
      if (stage == "relax")
        return {{"sinter", "relax"},
                "a sintered sample",
                "put sinter before it, or set Simulation/Restart file to a sintered sample "
                "(state_after_sinter.h5)"};
      if (u.resume)
        return {{uniaxial_stage_label(u)},
                "a state saved during a " + uniaxial_stage_label(u) + " loading",
                "set Simulation/Restart file to a state_strain_<eps>.h5 that this loading saved, "
                "or Protocol/Uniaxial/Resume = false to start a new loading from a prepared "
                "sample"};
      return {{"sinter", "relax"},
              "a sintered (and relaxed) sample",
              "put sinter and relax before it, or set Simulation/Restart file to a prepared "
              "sample (state_after_relax.h5); a state saved during a loading is continued with "
              "Protocol/Uniaxial/Resume = true"};
    }
  } // namespace

  void check_stage_order(const std::vector<std::string> &stages, const std::string &start,
                         const UniaxialConfig &uniaxial, const std::string &source)
  {
    std::string previous = start;
    for (std::size_t k = 0; k < stages.size(); ++k)
    {
      const Requirement r = requirement(stages[k], uniaxial);
      const bool unchecked = k == 0 && start == "unknown";
      if (!unchecked && std::find(r.after.begin(), r.after.end(), previous) == r.after.end())
      {
        const std::string from = k > 0 ? "the state after stage '" + stages[k - 1] + "'"
                                 : previous == "none"
                                     ? (source.empty() ? std::string("a fresh packing")
                                                       : "'" + source + "', which no stage made")
                                     : "'" + source + "', a state of stage '" + previous + "'";
        throw std::invalid_argument("Protocol/Stages: " + stages[k] + " needs " + r.needs +
                                    ", but would start from " + from + ": " + r.fix);
      }
      previous = stages[k] == "uniaxial" ? uniaxial_stage_label(uniaxial) : stages[k];
    }
  }
} // namespace fe2dem::dem::protocols
