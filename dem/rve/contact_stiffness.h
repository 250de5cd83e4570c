#pragma once
// Affine stiffness of a periodic sample's contact network: every contact deforms with the cell
// (branch vectors d -> (I + dG) d, no particle rotation, no relaxation), so
//   dsigma_ij = C_ijkl dG_kl,  C_ijkl = (1/V) sum_c [k_n n_i n_k + k_t (delta_ik - n_i n_k)] d_j
//   d_l
// (tension positive, n = d/|d|). It over-estimates the true stiffness: the non-affine
// fluctuations of a disordered packing soften it. Geometric terms (f dn, the change of V) are
// left out: they are of order f/(k |d|) = overlap/diameter against these.
#include "../system.h"

#include <Eigen/Core>

namespace fe2dem::dem::rve
{
  /// C as a 9x9 matrix, row 3 i + j, column 3 k + l.
  using Tensor4 = Eigen::Matrix<double, 9, 9>;

  /// Stiffness of one contact for an increment of loading.
  struct ContactStiffness
  {
    /// Normal: k1 on the virgin (plastic) loading branch (delta = delta_max < delta_max*), else
    /// the slope of the current k2(delta_max) line (also after the adhesive branch, from where a
    /// loading increment goes back along k2); k^_2 for the linear law.
    double normal = 0;
    /// Sliding spring while the contact sticks (k_t |xi| below the Coulomb limit), 0 while it
    /// slides or without sliding friction.
    double tangential = 0;
  };

  /// The stiffness of the touching contact c of the system's pair list (see ContactStiffness).
  ContactStiffness contact_stiffness(const System &system, std::size_t c, double overlap);

  /// The affine contact-network stiffness of a periodic system's current state.
  Tensor4 contact_network_stiffness(const System &system);
} // namespace fe2dem::dem::rve
