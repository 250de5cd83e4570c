#pragma once
// Running totals of the work that entered the particles and of what each contact mechanism
// absorbed, accumulated every step of a run that tracks energy.
#include "contact_tally.h"

namespace fe2dem::dem
{
  struct EnergyLedger
  {
    double wall_work = 0;    ///< work done by the walls on the particles
    double gravity_work = 0; ///< work done by gravity
    double background = 0;   ///< dissipated by background damping
    double viscous = 0;      ///< dissipated by contact viscosity
    double normal_work = 0;  ///< absorbed by the hysteretic normal forces (stored + plastic)
    double sliding_work = 0, rolling_work = 0, torsion_work = 0; ///< absorbed by the springs
    double initial_energy = 0;         ///< total mechanical energy when tracking started
    double initial_stored_normal = 0;  ///< normal elastic energy then
    double initial_stored_springs = 0; ///< sliding + rolling + torsion spring energy then

    void add_contacts(const ContactTally &t)
    {
      viscous += t.viscous;
      normal_work += t.work_normal;
      sliding_work += t.work_sliding;
      rolling_work += t.work_rolling;
      torsion_work += t.work_torsion;
    }
  };
} // namespace fe2dem::dem
