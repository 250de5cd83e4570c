#include "contact_table.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace fe2dem::dem
{
  namespace
  {
    bool same_slider(const SliderParameters &a, const SliderParameters &b)
    {
      return a.k == b.k && a.gamma == b.gamma && a.mu == b.mu;
    }

    std::string pair_name(std::size_t a, std::size_t b)
    {
      return "materials " + std::to_string(a) + "-" + std::to_string(b);
    }
  } // namespace

  bool same_law(const ContactParameters &a, const ContactParameters &b)
  {
    return a.k1 == b.k1 && a.k2_max == b.k2_max && a.kc == b.kc && a.phi_f == b.phi_f &&
           a.gamma == b.gamma && same_slider(a.sliding, b.sliding) &&
           same_slider(a.rolling, b.rolling) && same_slider(a.torsion, b.torsion);
  }

  bool one_law(const std::vector<ContactParameters> &laws)
  {
    return std::all_of(laws.begin(), laws.end(),
                       [&](const ContactParameters &p) { return same_law(p, laws.front()); });
  }

  Effects effects_of_any(const std::vector<ContactParameters> &laws, bool local_adhesion)
  {
    Effects e;
    for (const ContactParameters &p : laws)
    {
      const Effects f = Effects::of(p, local_adhesion);
      e.plastic |= f.plastic;
      e.viscous |= f.viscous;
      e.sliding |= f.sliding;
      e.rolling |= f.rolling;
      e.torsion |= f.torsion;
      e.local_adhesion |= f.local_adhesion;
    }
    return e;
  }

  void check_same_normal_kind(const std::vector<ContactParameters> &laws, const char *where,
                              const char *law_name)
  {
    for (const ContactParameters &p : laws)
      if (p.plastic() != laws.front().plastic())
        throw std::invalid_argument(
            std::string(where) + ": " + law_name +
            " mix plastic normal laws (k1 < k2, phi_f > 0) with linear springs; the contacts of "
            "one kernel share the normal law's kind (for a nearly elastic pair among plastic "
            "ones, give it k1 close to k2)");
  }

  std::vector<KernelLaw> kernel_laws(const std::vector<ContactParameters> &laws, const Effects &e)
  {
    std::vector<KernelLaw> out;
    for (ContactParameters p : laws)
    {
      for (auto [compiled, s] : {std::pair{e.sliding, &p.sliding}, std::pair{e.rolling, &p.rolling},
                                 std::pair{e.torsion, &p.torsion}})
        if (compiled && !(s->k > 0))
          *s = SliderParameters{1, 0, 0};
      out.emplace_back(p);
      if (one_law(laws))
        break;
    }
    return out;
  }

  namespace
  {
    std::size_t checked_count(std::size_t materials)
    {
      if (materials == 0 || materials > 256)
        throw std::invalid_argument("a contact table needs 1 to 256 materials");
      return materials;
    }
  } // namespace

  ContactTable::ContactTable(const ContactParameters &law)
      : laws_{law}
      , own_{false}
  {
  }

  ContactTable::ContactTable(std::size_t materials, const ContactParameters &unset)
      : materials_(checked_count(materials))
      , laws_(materials * materials, unset)
      , own_(materials * materials, false)
  {
  }

  void ContactTable::set_unset_adhesion(double kc)
  {
    for (std::size_t k = 0; k < laws_.size(); ++k)
      if (!own_[k])
        laws_[k].kc = kc;
  }

  void ContactTable::set(std::size_t a, std::size_t b, const ContactParameters &law)
  {
    if (a >= materials_ || b >= materials_)
      throw std::invalid_argument("contact law for " + pair_name(a, b) + ": the scene has " +
                                  std::to_string(materials_) +
                                  " materials (0-based, one per Particles/Density entry)");
    laws_[a * materials_ + b] = laws_[b * materials_ + a] = law;
    own_[a * materials_ + b] = own_[b * materials_ + a] = true;
  }

  bool ContactTable::uniform() const
  {
    return one_law(laws_);
  }

  Effects ContactTable::effects(bool local_adhesion) const
  {
    return effects_of_any(laws_, local_adhesion);
  }

  void ContactTable::check(const char *where) const
  {
    for (std::size_t a = 0; a < materials_; ++a)
      for (std::size_t b = a; b < materials_; ++b)
        law(a, b).check(materials_ == 1 ? where
                                        : (std::string(where) + ", " + pair_name(a, b)).c_str());
    check_same_normal_kind(laws_, where, "the pairs of materials");
  }

  double ContactTable::stiffest_normal() const
  {
    double k = 0;
    for (const ContactParameters &p : laws_)
      k = std::max({k, p.k2_max, p.kc});
    return k;
  }
} // namespace fe2dem::dem
