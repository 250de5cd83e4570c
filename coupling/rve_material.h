#pragma once
// The FE^2 material: every quadrature point owns a periodic DEM sample (dem::rve::MaterialPoint)
// cloned from prepared samples, and answers the macro solver's strain increments with its
// homogenised (Love-Weber) stress. In 2D the sample is the 3D cell under plane strain
// (eps_i3 = 0) and sigma_33 is reported. The points of one batch run concurrently on threads;
// each point's arithmetic is its own, so results do not depend on the thread count.
// docs/fe2.md describes the parameters (Material/RVE) and the measured cost.
#include "elastic_range.h"
#include "fem/healing_region.h"
#include "fem/material_point.h"
#include "fem/materials/registry.h"
#include "rve_healing.h"
#include "sample_set.h"
#include "shared_points.h"

#include "dem/rve/material_point.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fe2dem::coupling
{
  enum class RveTangent
  {
    contact_network, ///< affine stiffness of the committed contacts (secant-type, cheap)
    perturbation,    ///< forward differences of short runs from the committed state
    /// forward differences of the iterate's own increment: the derivative of the stress Newton
    /// solves for (one more run of the whole increment per in-plane strain component)
    consistent,
    elastic ///< contact-network stiffness of the prepared sample, never updated
  };

  /// Particle snapshots (VTU + PVD) of the RVEs nearest to chosen positions.
  struct RveSnapshots
  {
    std::vector<std::vector<double>> positions; ///< dim coordinates each
    unsigned int interval = 0;                  ///< every this many converged steps; 0: never
  };

  struct RveMaterialParameters
  {
    SampleSetup samples;
    double adhesion = -1; ///< particle kc [N/m] at the start; < 0: the samples' own
    /// Steps per increment, or from a strain rate; relaxation steps. Fully strain-controlled:
    /// the macro strain fixes every component (plane strain: eps_i3 = 0).
    dem::rve::LoadSettings load;
    double max_strain_increment = 0; ///< > 0: larger increments are refused (the step is cut)
    RveTangent tangent = RveTangent::contact_network;
    dem::rve::TangentSettings perturbation;
    double consistent_strain = 1e-8; ///< Tangent = consistent: the forward differences' step
    /// > 0: after this many Newton iterations of a step, the consistent tangent replaces
    /// `tangent` for the rest of the step (steps that converge fast keep the cheaper one); 0: never
    unsigned int consistent_after = 0;
    /// Broyden's update of a point's tangent along each Newton iterate's strain change, so that
    /// it reproduces the RVE's measured stress change along it (unsymmetric).
    bool secant_update = false;
    RveHealing healing;
    /// Frozen points: a point inside its trusted elastic range answers from its linear model
    /// without running DEM (docs/fe2.md, "Adaptive FE²"); off: every point runs DEM.
    AdaptivitySettings adaptivity;
    RveSnapshots snapshots;
    unsigned int threads = 0; ///< of the RVE batches; 0: the cores / the ranks on this machine
  };

  /// Work done by the RVEs of this rank (for the run's summary and the benchmarks).
  struct RveStatistics
  {
    std::uint64_t updates = 0, dem_steps = 0, particle_steps = 0;
    double evaluation_seconds = 0; ///< wall time inside evaluate(), all points of a batch
    /// converged steps committed by DEM, frozen and shared points (adaptivity)
    std::uint64_t dem_commits = 0, frozen_commits = 0, shared_commits = 0;
    /// the largest relative stress error of a frozen point's prediction, observed when it ran
    /// DEM again (the a-posteriori check), since the last step_report(); < 0: none
    double largest_frozen_error = -1;
  };

  template <int dim>
  class RveMaterial : public fem::Material<dim>
  {
  public:
    /// Provides the samples (reads or prepares them, collectively over context.comm) and checks
    /// them against the parameters. Throws std::runtime_error naming the parameter or file.
    RveMaterial(const RveMaterialParameters &parameters, const fem::MaterialContext &context);

    std::string name() const override { return "rve"; }
    std::unique_ptr<fem::MaterialPoint<dim>>
    create_point(const fem::PointSite<dim> &site) const override;
    fem::TangentKind tangent_kind() const override;
    std::vector<std::string> internal_variable_names() const override;
    fem::BatchStatus evaluate(const fem::EvaluationContext &context,
                              const std::vector<fem::EvaluationRequest<dim>> &batch) const override;
    std::string summary() const override;
    std::string step_report() const override;
    bool finish_commit(const fem::EvaluationContext &context) override;

    /// The prepared samples, in the order of Sample/Files or counts x seeds.
    const std::vector<dem::rve::MaterialPoint> &samples() const { return prototypes; }
    /// Which sample the point at @p location gets: a hash of its position, so that the same
    /// point gets the same sample on any partition, and neighbouring points independent ones.
    std::size_t sample_of(const dealii::Point<dim> &location) const;
    /// A hash of the position: the same on any partition and after a restart.
    std::uint64_t position_key(const dealii::Point<dim> &location) const;
    RveStatistics statistics() const;

    // used by the points
    const RveMaterialParameters &get_parameters() const { return parameters; }
    const fem::HealingRegion<dim> &healing_region() const { return region; }
    const dealii::SymmetricTensor<4, dim> &elastic_tangent(std::size_t sample) const
    {
      return elastic_tangents[sample];
    }
    /// The internal variables of a prepared sample, measured once for all its points.
    const dem::rve::InternalVariables &sample_variables(std::size_t sample) const
    {
      return prototype_variables[sample];
    }
    void count(std::uint64_t dem_steps, std::uint64_t particles) const;
    /// A converged step of one point: by DEM or frozen; @p frozen_error: the relative error of
    /// its frozen prediction seen by this DEM step (< 0: it was not frozen before).
    void count_commit(bool frozen, double frozen_error) const;
    void count_shared_commit() const { ++shared_commits; }
    /// The clusters of shared points (Adaptivity/Sharing).
    SharedPoints<dim> &shared_points() const { return *shared; }
    std::string snapshot_folder(unsigned int index) const;

  private:
    void select_snapshot_points(const std::vector<fem::EvaluationRequest<dim>> &batch) const;

    RveMaterialParameters parameters;
    fem::HealingRegion<dim> region;
    fem::MaterialContext context;
    std::vector<dem::rve::MaterialPoint> prototypes;
    std::vector<dealii::SymmetricTensor<4, dim>> elastic_tangents;
    std::vector<dem::rve::InternalVariables> prototype_variables;
    unsigned int threads; ///< of the RVE batches
    mutable bool snapshots_selected = false;
    mutable std::atomic<std::uint64_t> updates{0}, dem_steps{0}, particle_steps{0};
    mutable double evaluation_seconds = 0;
    mutable double idle_seconds = 0; ///< waiting in evaluate() for the slowest rank's batch
    mutable std::atomic<std::uint64_t> dem_commits{0}, frozen_commits{0}, shared_commits{0};
    std::unique_ptr<SharedPoints<dim>> shared; ///< with Adaptivity/Sharing
    mutable double largest_frozen_error = -1;  ///< < 0: none; commits run one after another
    /// the totals at the last step_report(), whose differences it reports
    mutable RveStatistics reported;
  };

  /// Voigt 6x6 (11, 22, 33, 23, 13, 12; engineering shears) to the in-plane C_ijkl.
  template <int dim>
  dealii::SymmetricTensor<4, dim> from_voigt_tangent(const dem::rve::Matrix6 &C);
} // namespace fe2dem::coupling
