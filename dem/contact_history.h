#pragma once
// Per-contact history kept in flat arrays parallel to a contact candidate list. Only the arrays
// of the effects a run evaluates are allocated (delta_max for plasticity, one spring per active
// friction mode).
#include "contact_parameters.h"
#include "vec3.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  /// Pointers to one contact's history entries (null for absent effects).
  struct HistoryRef
  {
    double *delta_max;
    Vec3 *xi_t, *xi_r;
    double *xi_o;
    double *kc;
  };

  struct ContactHistory
  {
    Effects effects;
    std::vector<std::uint8_t> touching; ///< 1 while the pair overlaps
    std::vector<double> delta_max;
    std::vector<Vec3> xi_t, xi_r;
    std::vector<double> xi_o;
    /// Local adhesion only: each listed pair's kc (kept while listed, touching or not; a pair
    /// entering the list takes new_kc), and whether it broke since the last healing.
    std::vector<double> kc;
    std::vector<std::uint8_t> broken;
    double new_kc = 0;

    std::size_t size() const { return touching.size(); }

    /// No entries, the same effects and new-pair adhesion.
    ContactHistory empty_like() const
    {
      ContactHistory h;
      h.effects = effects;
      h.new_kc = new_kc;
      return h;
    }

    /// Switches to the entries of effects e: history of modes kept stays, new modes start from
    /// zero springs, dropped ones are discarded. A plastic history cannot be invented: returns
    /// false (and changes nothing) if e adds plasticity.
    bool adapt_to(const Effects &e)
    {
      if (e.plastic && !effects.plastic)
        return false;
      const std::size_t n = size();
      if (!e.plastic)
        delta_max.clear();
      if (e.sliding != effects.sliding)
        xi_t.assign(e.sliding ? n : 0, Vec3::Zero());
      if (e.rolling != effects.rolling)
        xi_r.assign(e.rolling ? n : 0, Vec3::Zero());
      if (e.torsion != effects.torsion)
        xi_o.assign(e.torsion ? n : 0, 0.0);
      if (e.local_adhesion != effects.local_adhesion)
      {
        kc.assign(e.local_adhesion ? n : 0, new_kc);
        broken.assign(e.local_adhesion ? n : 0, 0);
      }
      effects = e;
      return true;
    }

    /// True if a list made with effects e keeps the same history entries.
    bool same_entries(const Effects &e) const
    {
      return e.plastic == effects.plastic && e.sliding == effects.sliding &&
             e.rolling == effects.rolling && e.torsion == effects.torsion &&
             e.local_adhesion == effects.local_adhesion;
    }

    void resize(std::size_t n)
    {
      touching.assign(n, 0);
      delta_max.assign(effects.plastic ? n : 0, 0.0);
      xi_t.assign(effects.sliding ? n : 0, Vec3::Zero());
      xi_r.assign(effects.rolling ? n : 0, Vec3::Zero());
      xi_o.assign(effects.torsion ? n : 0, 0.0);
      kc.assign(effects.local_adhesion ? n : 0, new_kc);
      broken.assign(effects.local_adhesion ? n : 0, 0);
    }

    /// The pair separated: its history is deleted (its adhesion stays with the listed pair).
    void clear(std::size_t c)
    {
      touching[c] = 0;
      if (effects.plastic)
        delta_max[c] = 0;
      if (effects.sliding)
        xi_t[c].setZero();
      if (effects.rolling)
        xi_r[c].setZero();
      if (effects.torsion)
        xi_o[c] = 0;
      if (effects.local_adhesion)
        broken[c] = 1;
    }

    void copy_entry(const ContactHistory &from, std::size_t from_c, std::size_t to_c)
    {
      touching[to_c] = from.touching[from_c];
      if (effects.plastic)
        delta_max[to_c] = from.delta_max[from_c];
      if (effects.sliding)
        xi_t[to_c] = from.xi_t[from_c];
      if (effects.rolling)
        xi_r[to_c] = from.xi_r[from_c];
      if (effects.torsion)
        xi_o[to_c] = from.xi_o[from_c];
      if (effects.local_adhesion)
      {
        kc[to_c] = from.kc[from_c];
        broken[to_c] = from.broken[from_c];
      }
    }
  };
} // namespace fe2dem::dem
