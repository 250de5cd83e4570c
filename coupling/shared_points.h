#pragma once
// Adaptive FE², shared points (Material/RVE/Adaptivity/Sharing): the points of one sample (and
// of one side of the healing region) start in one cluster, since their states are equal. One RVE,
// the cluster's replica, runs at the cluster's centre (the midrange of its members' trial
// strains, componentwise: exact, so every rank computes the same), on the first rank that holds
// members, which sends its answer and, at every commit, its state to the others. Each member
// answers the replica's response corrected to first order by its tangent, and takes the
// replica's committed state at every commit, so that it can leave with it.
//
// A member leaves when its trial strain is farther from the centre than the cluster's reach, in
// any component: the farthest one first, then the centre is taken again, until every member is
// within. The members that leave one cluster in a step form a new one, whose replica first runs
// from their shared state to the centre of their committed strains (at the loading rate); a
// member that leaves a cluster formed in this step runs its own RVE from then on, first its gap
// from the shared state (at the loading rate). Nobody rejoins. The reach
// is measured, not assumed: after every converged step the member farthest from the centre is
// run in DEM (its gap applied to a copy of the cluster's state, the a-posteriori check), and the
// reach becomes the gap at which the observed error, extrapolated as the square of the gap (the
// first-order answer's error), reaches the tolerance, at most 4x the checked gap. A checked
// member whose error exceeds the tolerance leaves with its checked state. The first step trusts
// every member (no error is known yet); its check follows it. docs/fe2.md, "Shared points".
#include "fem/material_point.h"

#include <deal.II/base/symmetric_tensor.h>

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fe2dem::coupling
{
  template <int dim>
  class RveMaterial;
  namespace detail
  {
    template <int dim>
    class RvePoint;
  }

  /// What a cluster carries from step to step besides its replica's state (each member keeps a
  /// copy, so that a checkpoint restores it).
  struct ClusterRecord
  {
    /// a member leaves once a component of its strain is farther than this from the centre
    double reach = std::numeric_limits<double>::infinity();
    double step = 0; ///< the centre's last converged strain step, largest component
  };

  /// The reach after a check of a member @p gap (largest component) from its cluster's centre
  /// whose answer was off by the relative @p error: the gap at which error x (gap / checked)^2
  /// reaches @p tolerance, at most 4x the checked gap; 0 when the check failed (error < 0).
  double reach_after_check(double gap, double error, double tolerance);

  template <int dim>
  class SharedPoints
  {
  public:
    SharedPoints(const RveMaterial<dim> &material, MPI_Comm comm);
    ~SharedPoints();

    /// The cluster a new point joins.
    std::size_t cluster_of(std::size_t sample, bool in_healing_region) const
    {
      return 2 * sample + (in_healing_region ? 1 : 0);
    }

    /// Before a batch's DEM (collective over the ranks): the pending check, the clusters'
    /// centres and which members follow or leave. Leaves in @p own the batch entries that run
    /// their own RVE; returns the clusters whose replica runs in this iterate.
    std::vector<std::size_t> assign(const fem::EvaluationContext &context,
                                    const std::vector<fem::EvaluationRequest<dim>> &batch,
                                    std::vector<std::size_t> &own);
    /// Runs cluster @p c's replica at its centre (a task of the batch).
    void run(std::size_t c, const fem::EvaluationContext &context);
    /// After the batch: the followers' answers, and the replicas' refusals as theirs.
    void answer(const std::vector<fem::EvaluationRequest<dim>> &batch, std::vector<char> &accepted,
                std::vector<std::string> &reasons);

    /// The replica's commit on the rank that runs it, once per converged step (its first
    /// member's commit there calls it); returns whether it healed.
    bool commit(std::size_t c, const fem::EvaluationContext &context);
    /// After every point's commit (collective): the replicas' committed states, sent by the
    /// ranks that run them, become their members' RVEs. Returns whether a replica healed.
    bool finish_commit(const fem::EvaluationContext &context);
    void rollback(std::size_t c);

    /// The largest relative error the checks observed since the last call (< 0: none).
    double take_largest_error();
    /// How many clusters have members on any rank (collective).
    unsigned int replicas() const;

  private:
    struct Cluster;
    void build(const std::vector<fem::EvaluationRequest<dim>> &batch);
    void check(const std::vector<fem::EvaluationRequest<dim>> &batch);
    /// Per cluster, the midrange of its members' strain_of(point, request) over all ranks.
    template <class StrainOf>
    std::vector<dealii::SymmetricTensor<2, dim>>
    midranges(const std::vector<fem::EvaluationRequest<dim>> &batch,
              const StrainOf &strain_of) const;
    /// A member's trial distance from its cluster's centre over the reach (> 1: beyond it).
    double excess(const detail::RvePoint<dim> &p,
                  const dealii::SymmetricTensor<2, dim> &increment) const;

    /// @p text of rank @p root, to every rank (collective).
    void broadcast(std::string &text, int root) const;

    const RveMaterial<dim> &material;
    MPI_Comm comm;
    int rank = 0;
    std::vector<detail::RvePoint<dim> *> here; ///< this rank's members, at the last assign
    std::vector<Cluster> clusters;             ///< empty until the first batch (or after a restart)
    /// the step (its target time and length) whose first iterate ran the check
    double checked_time = std::numeric_limits<double>::quiet_NaN(), checked_step = 0;
    double largest_error = -1;
  };
} // namespace fe2dem::coupling
