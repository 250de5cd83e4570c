#include "sintering.h"

#include <stdexcept>

namespace fe2dem::dem::protocols
{
  StageOutcome sinter(System &system, const SinteringConfig &c, Recorder *recorder)
  {
    if (system.walls().size() != 6)
      throw std::invalid_argument("sintering needs the six walls of the box (the scene has " +
                                  std::to_string(system.walls().size()) + ")");
    if (!(c.pressure > 0))
      throw std::invalid_argument("the sintering pressure must be > 0");
    system.set_pair_adhesion(c.pair_kc);
    system.set_protocol_stage("sinter");
    servo_all_walls(system, c.pressure);
    return run_until_static(system, c.until, {"sinter", NAN, c.pair_kc}, c.output_interval,
                            recorder);
  }
} // namespace fe2dem::dem::protocols
