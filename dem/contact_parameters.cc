#include "contact_parameters.h"

#include <sstream>
#include <stdexcept>
#include <string>

namespace fe2dem::dem
{
  namespace
  {
    void require(bool ok, const char *where, const std::string &what)
    {
      if (!ok)
        throw std::invalid_argument(std::string(where) + ": " + what);
    }
  } // namespace

  void ContactParameters::check(const char *where) const
  {
    require(k2_max > 0, where, "the elastic stiffness k2 must be > 0");
    require(k1 > 0 && k1 <= k2_max, where,
            "the loading stiffness k1 must satisfy 0 < k1 <= k2 (k1 = k2 gives a linear spring)");
    require(kc >= 0 && gamma >= 0, where, "kc and gamma must be >= 0");
    // delta_max* = k2/(k2-k1) phi_f 2a: phi_f is the plastic overlap's share of the reduced
    // diameter, beyond which the law has no meaning (the centres would pass each other)
    std::ostringstream phi;
    phi << "the plasticity depth phi_f = " << phi_f
        << " must satisfy 0 <= phi_f < 1 (0: a linear spring k2; the study: 0.05)";
    require(phi_f >= 0 && phi_f < 1, where, phi.str());
    require(kc == 0 || plastic(), where,
            "adhesion kc > 0 needs the plastic normal law (k1 < k2 and phi_f > 0)");
    const SliderParameters *modes[] = {&sliding, &rolling, &torsion};
    const char *names[] = {"sliding", "rolling", "torsion"};
    for (int m = 0; m < 3; ++m)
    {
      const auto &s = *modes[m];
      require(s.k >= 0 && s.gamma >= 0 && s.mu >= 0, where,
              std::string(names[m]) + " stiffness, viscosity and friction must be >= 0");
      require(!s.active() || s.k > 0, where,
              std::string(names[m]) + " friction mu > 0 needs a spring stiffness > 0");
    }
  }
} // namespace fe2dem::dem
