#pragma once
// The material-point interface: the only thing the macro solver knows about a constitutive law.
//
// Contract (see docs/fem.md, "Material-point interface"):
//  * Every quadrature point owns one MaterialPoint, created by Material::create_point().
//  * A point holds a *committed* state (the end of the last converged load step) and a *trial*
//    state. Evaluation always starts from the committed state: during the Newton iterations of a
//    step the solver may evaluate the same point many times with different strain increments
//    (each measured from the committed strain), and only the last evaluation matters.
//  * commit() makes the last trial state the committed one (called once per converged step) and
//    says whether it changed the state beyond that (healing does);
//    rollback() discards the trial state (called when a step is cut).
//  * save()/load() serialise the committed state (checkpoint/restart, possibly on another rank).
//  * All points of one rank are evaluated in one call to Material::evaluate(), so an expensive
//    material (a DEM RVE) can distribute its points over threads or processes. A point may
//    refuse an increment (returns false with a reason); the solver then cuts the load step.
//  * The tangent may be approximate (tangent_kind() says which); the solver's Newton iteration
//    with line search converges with secant or elastic tangents too, only more slowly.

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace fe2dem::fem
{
  using dealii::Point;
  using dealii::SymmetricTensor;

  /// What a point returns for a strain increment: Cauchy stress and d(stress)/d(strain).
  template <int dim>
  struct MaterialResponse
  {
    SymmetricTensor<2, dim> stress;
    SymmetricTensor<4, dim> tangent;
  };

  /// Where a point sits: its position (reference configuration) and the size of its cell,
  /// measure^(1/dim) (the length a crack-band regularisation scales with).
  template <int dim>
  struct PointSite
  {
    Point<dim> location;
    double cell_size = 1.0;
  };

  /// The pseudo-time of the step being evaluated: the target time and the step length.
  struct EvaluationContext
  {
    double time = 0.0;
    double time_step = 0.0;
    /// The Newton iteration of the step this evaluation belongs to (1 for the predictor's
    /// result); 0 outside the iterations (the committed state, commit).
    unsigned int iteration = 0;
  };

  /// How good the tangent a material returns is; decides the expected Newton convergence rate.
  enum class TangentKind
  {
    consistent, ///< exact derivative of the stress update: quadratic convergence
    secant,     ///< secant stiffness (e.g. (1-d) C): linear convergence
    elastic     ///< initial elastic stiffness: linear, slower convergence
  };

  template <int dim>
  class MaterialPoint
  {
  public:
    virtual ~MaterialPoint() = default;

    /// Trial state from the committed state and the strain increment since the committed state.
    /// Returns false (and sets @p reason) if the point cannot take this increment.
    virtual bool evaluate(const EvaluationContext &context,
                          const SymmetricTensor<2, dim> &strain_increment,
                          MaterialResponse<dim> &response, std::string &reason) = 0;

    /// Accept the trial state of the last evaluation (the step converged at @p context.time).
    /// Returns true if the committed state then differs from that trial state (e.g. it healed),
    /// so that the last response no longer describes it; false lets the solver reuse the last
    /// response for the next step's predictor instead of evaluating the point again.
    virtual bool commit(const EvaluationContext &context) = 0;

    /// Discard the trial state (the step is cut and will be retried).
    virtual void rollback() = 0;

    /// Internal variables of the committed state, in the order of
    /// Material::internal_variable_names().
    virtual std::vector<double> internal_variables() const = 0;

    /// Binary serialisation of the committed state.
    virtual void save(std::ostream &out) const = 0;
    virtual void load(std::istream &in) = 0;
  };

  /// One entry of a batch: which point, by how much strain, and where its response goes.
  template <int dim>
  struct EvaluationRequest
  {
    MaterialPoint<dim> *point;
    SymmetricTensor<2, dim> strain_increment;
    MaterialResponse<dim> *response;
  };

  /// Result of evaluating a batch: accepted, or refused with the reason of the first refusal.
  struct BatchStatus
  {
    bool accepted = true;
    std::string reason;
  };

  template <int dim>
  class Material
  {
  public:
    virtual ~Material() = default;

    virtual std::string name() const = 0;

    /// A new point in its initial state at @p site.
    virtual std::unique_ptr<MaterialPoint<dim>> create_point(const PointSite<dim> &site) const = 0;

    virtual TangentKind tangent_kind() const = 0;

    /// Names of the values returned by MaterialPoint::internal_variables() (for output).
    virtual std::vector<std::string> internal_variable_names() const = 0;

    /// A line for the end of the run's log (e.g. the work an expensive material did on this
    /// rank); empty: nothing to say.
    virtual std::string summary() const { return {}; }

    /// A line for the log after each converged step (called on every rank, collectively, e.g.
    /// the work the step cost and how the points were evaluated); empty: nothing to say.
    virtual std::string step_report() const { return {}; }

    /// Called on every rank, collectively, once every point of a converged step has committed
    /// (before output and checkpoints): a material whose points share state finishes their
    /// commit here. Returns whether a point's state changed, as MaterialPoint::commit does.
    virtual bool finish_commit(const EvaluationContext &) { return false; }

    /// Evaluate every point of this rank for one Newton iterate. The default evaluates them one by
    /// one; a material with expensive points overrides this to run them concurrently.
    virtual BatchStatus evaluate(const EvaluationContext &context,
                                 const std::vector<EvaluationRequest<dim>> &batch) const
    {
      BatchStatus status;
      for (const auto &request : batch)
      {
        std::string reason;
        if (!request.point->evaluate(context, request.strain_increment, *request.response,
                                     reason) &&
            status.accepted)
        {
          status.accepted = false;
          status.reason = reason;
        }
      }
      return status;
    }
  };
} // namespace fe2dem::fem
