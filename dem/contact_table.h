#pragma once
// The contact law of every pair of particle materials (LAMMPS's pair coefficients per pair of
// atom types, MercuryDPM's mixed species): a symmetric table indexed by Particles::material, so
// that a matrix, a healing agent and their interface each contact by their own law.
#include "contact_parameters.h"
#include "kernel_law.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fe2dem::dem
{
  class ContactTable
  {
  public:
    /// One material (or any number whose pairs all share this law).
    explicit ContactTable(const ContactParameters &law = {});
    /// `materials` materials, every pair contacting by `unset` until set() gives it its own law.
    ContactTable(std::size_t materials, const ContactParameters &unset);

    /// Gives the pair of materials a and b (either order) its own law.
    void set(std::size_t a, std::size_t b, const ContactParameters &law);
    /// Whether set() gave the pair a law of its own (else it has the table's `unset` law).
    bool own(std::size_t a, std::size_t b) const { return own_[a * materials_ + b]; }
    /// The adhesion of the pairs without a law of their own becomes kc (a protocol's adhesion:
    /// the pairs with their own law keep theirs).
    void set_unset_adhesion(double kc);
    /// Changes every pair's law by f(ContactParameters &) (e.g. a new adhesion for all).
    template <class F>
    void modify_all(F f)
    {
      for (ContactParameters &p : laws_)
        f(p);
    }

    std::size_t materials() const { return materials_; }
    const ContactParameters &law(std::size_t a, std::size_t b) const
    {
      return laws_[a * materials_ + b];
    }
    /// The laws row by row (materials x materials entries), as the force kernels index them.
    const std::vector<ContactParameters> &laws() const { return laws_; }

    /// Every pair contacts by the same law: the kernels need no lookup per contact.
    bool uniform() const;
    /// What the kernels must evaluate: the effects of any pair (a mode absent from some pairs
    /// then evaluates to zero force for them, see kernel_laws).
    Effects effects(bool local_adhesion) const;
    /// Checks every law (naming the pair) and that the pairs agree on the normal law's kind.
    void check(const char *where) const;

    /// The largest normal stiffness of any pair, max(k2, kc) (the cell servo's and the
    /// stability check's).
    double stiffest_normal() const;

  private:
    std::size_t materials_ = 1;
    std::vector<ContactParameters> laws_;
    std::vector<bool> own_;
  };

  bool same_law(const ContactParameters &a, const ContactParameters &b);
  /// All of `laws` are the same law (a kernel then needs no lookup per contact).
  bool one_law(const std::vector<ContactParameters> &laws);
  /// The effects of any of `laws` (a table's entries, or a wall's law for each material).
  Effects effects_of_any(const std::vector<ContactParameters> &laws, bool local_adhesion);
  /// Throws std::invalid_argument (naming `where` and the law) unless all laws are plastic or
  /// all are linear springs: a kernel compiles the normal law's kind in for all its contacts.
  void check_same_normal_kind(const std::vector<ContactParameters> &laws, const char *where,
                              const char *law_name);

  /// The laws as one kernel compiled for `compiled` reads them: the one law, if all are equal
  /// (the kernel without the lookup per contact), else all of them; a sliding, rolling or
  /// torsion mode compiled in that a law has without a spring (k = 0, so inactive) is given a
  /// unit spring and no friction or viscosity, so that it gives zero force (slider_force divides
  /// by k). Laws with a spring keep their parameters (mu = 0 gives zero force already).
  std::vector<KernelLaw> kernel_laws(const std::vector<ContactParameters> &laws,
                                     const Effects &compiled);
} // namespace fe2dem::dem
