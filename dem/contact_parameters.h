#pragma once
// Parameters of Luding's contact law for one kind of contact (particle-particle or one wall),
// and the set of effects they switch on. SI units throughout.

namespace fe2dem::dem
{
  /// One spring-dashpot-slider (sliding, rolling or torsion): stiffness, viscosity, Coulomb
  /// coefficient. mu == 0 makes the mode's force identically zero.
  struct SliderParameters
  {
    double k = 0;     ///< spring stiffness [N/m]
    double gamma = 0; ///< viscosity [kg/s]
    double mu = 0;    ///< Coulomb coefficient [-]

    bool active() const { return mu > 0 && (k > 0 || gamma > 0); }
  };

  struct ContactParameters
  {
    double k1 = 0;     ///< plastic (virgin) loading stiffness [N/m]
    double k2_max = 0; ///< maximal elastic (un/reloading) stiffness k^_2 [N/m]
    double kc = 0;     ///< adhesion (tensile) stiffness [N/m]
    double phi_f = 0;  ///< plasticity depth: delta_max* = k^_2/(k^_2 - k1) phi_f 2 R
    double gamma = 0;  ///< normal viscosity [kg/s]
    SliderParameters sliding, rolling, torsion;

    /// k1 < k^_2 and phi_f > 0: the hysteretic (plastic, adhesive) branch exists. Otherwise the
    /// normal law is a linear spring of stiffness k^_2 (and kc only enters the Coulomb limit).
    bool plastic() const { return k1 < k2_max && phi_f > 0; }

    /// Throws std::invalid_argument naming the offending value.
    void check(const char *where) const;
  };

  /// The effects a contact law evaluates; chosen once per run from the parameters, each absent
  /// effect compiled out of the force kernel.
  struct Effects
  {
    bool plastic = false, viscous = false, sliding = false, rolling = false, torsion = false;
    /// Each contact keeps its own kc (local healing); only with the plastic law.
    bool local_adhesion = false;

    static Effects of(const ContactParameters &p, bool local_adhesion = false)
    {
      return {p.plastic(),        p.gamma > 0,        p.sliding.active(),
              p.rolling.active(), p.torsion.active(), local_adhesion && p.plastic()};
    }
  };
} // namespace fe2dem::dem
