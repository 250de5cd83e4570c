#pragma once
// Solid<dim>: quasi-static small-strain solid mechanics, distributed over MPI (deal.II step-18 /
// step-44 style). One object runs one job: mesh, load programme, Newton-Raphson with line search
// and adaptive load stepping, output and checkpoints. Constitutive behaviour comes only through
// the Material / MaterialPoint interface (material_point.h).
#include "fresh_mapping.h"
#include "material_point.h"
#include "opening_control.h"
#include "ordered_system.h"
#include "output.h"
#include "parameters.h"

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace fe2dem::fem
{
  /// What one converged (or failed) load step did.
  struct StepReport
  {
    unsigned int step = 0;
    double time = 0; // end of the step
    double step_size = 0;
    bool converged = false;
    std::vector<double> residuals;  // free-dof residual norm after each Newton iteration
    std::vector<double> increments; // norm of each Newton correction (times line-search length)
    std::string failure;            // why it failed (empty when converged)
    double wall_seconds = 0;
  };

  struct RunSummary
  {
    bool completed = false; // reached the end time
    double time = 0;        // last converged time
    unsigned int steps = 0; // converged steps in total (including before a restart)
    std::string message;
  };

  /// Reaction (or applied) force and mean displacement of one boundary at the committed state.
  template <int dim>
  struct BoundaryResult
  {
    dealii::types::boundary_id boundary_id;
    dealii::Tensor<1, dim> mean_displacement;
    dealii::Tensor<1, dim> force; // sum of internal nodal forces on the boundary's dofs
  };

  template <int dim>
  class Solid
  {
  public:
    /// Builds the mesh, the discretisation and the material points (or reads the checkpoint
    /// named in the parameters). Throws std::runtime_error on bad input.
    Solid(const Parameters &parameters, MPI_Comm comm, std::ostream &log);
    /// The same with a material built by the caller (e.g. the FE2 coupling's DEM RVE material);
    /// the "Material" parameters are then ignored. A null material is made from them once the
    /// mesh and its boundary ids have been checked.
    Solid(const Parameters &parameters, std::unique_ptr<Material<dim>> material, MPI_Comm comm,
          std::ostream &log);
    ~Solid();

    /// Steps through the load programme to the end time. When a step cannot converge even at the
    /// minimum step size, stops, keeps and writes the last converged state (fields and
    /// checkpoint) and returns completed = false with the reason.
    RunSummary run();

    /// Writes the committed state to Output/Directory/checkpoint (atomically; collective).
    void save_checkpoint() const;

    // --- results of the committed state, for tests and tools ---
    double time() const { return current_time; }
    const dealii::DoFHandler<dim> &get_dof_handler() const { return dof_handler; }
    const dealii::Mapping<dim> &get_mapping() const { return mapping; }
    const dealii::TrilinosWrappers::MPI::Vector &get_solution() const { return ghosted_solution; }
    const std::vector<StepReport> &step_reports() const { return reports; }
    const std::vector<BoundaryResult<dim>> &boundary_results() const { return boundary_state; }
    /// Calls @p f at every quadrature point of this rank (position, strain, stress).
    void for_each_quadrature_point(
        const std::function<void(const dealii::Point<dim> &, const SymmetricTensor<2, dim> &,
                                 const SymmetricTensor<2, dim> &)> &f) const;
    /// The internal variables of every quadrature point of this rank, in cell order (the order
    /// of for_each_quadrature_point).
    std::vector<std::vector<double>> point_internal_variables() const;
    /// Global mean over all quadrature points of internal variable @p index (collective).
    double mean_internal_variable(unsigned int index) const;

  private:
    struct QuadraturePointData
    {
      std::unique_ptr<MaterialPoint<dim>> point;
      SymmetricTensor<2, dim> committed_strain, trial_strain;
      MaterialResponse<dim> response;
    };
    using CellIterator = typename dealii::Triangulation<dim>::cell_iterator;

    static std::unique_ptr<Material<dim>> create_material(const Parameters &parameters,
                                                          MPI_Comm comm);
    void make_mesh();
    void setup_system();
    void setup_quadrature_point_data();
    // The prescribed displacements: each programme read by @p value (at a time, on its line at
    // a load factor, or its slope).
    std::map<dealii::types::global_dof_index, double>
    dirichlet_values(const std::function<double(const LoadProgramme &)> &value) const;
    // The programmes' values at the step's end: at time t_new, under path following at the
    // current load factor.
    double prescribed(const LoadProgramme &programme, double t_new) const;
    void make_step_constraints(double t_new);

    bool evaluate_material(const EvaluationContext &context, std::string &reason);
    // Under path following also the load vector of the load factor (load_rhs).
    void assemble(double t_new, const dealii::AffineConstraints<double> &constraints);
    // du: the Newton correction, with the constraints distributed into it; du_load (path
    // following): the response to a unit increase of the load factor.
    bool solve_linear(const dealii::AffineConstraints<double> &constraints,
                      dealii::TrilinosWrappers::MPI::Vector &du, std::string &reason,
                      dealii::TrilinosWrappers::MPI::Vector *du_load = nullptr);
    // Reductions over the whole mesh; in the same order on every partition with the direct
    // solver (OrderedSystem), by MPI otherwise.
    double norm(const dealii::TrilinosWrappers::MPI::Vector &v) const;
    std::vector<double> sum_over_cells(const std::vector<double> &values, unsigned int k) const;
    StepReport solve_step(double t_new, double dt);
    void commit_step(const EvaluationContext &context);
    void rollback_step();
    void compute_boundary_results();

    void write_fields(unsigned int step); // output.cc
    void record_curve(unsigned int iterations);
    void load_checkpoint(const std::string &directory); // checkpoint.cc

    const Parameters prm;
    MPI_Comm comm;
    dealii::ConditionalOStream pcout;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    const dealii::FESystem<dim> fe;
    dealii::DoFHandler<dim> dof_handler;
    const FreshMapping<dim> mapping;
    const dealii::QGauss<dim> quadrature;
    const dealii::QGauss<dim - 1> face_quadrature;
    dealii::IndexSet locally_owned_dofs, locally_relevant_dofs;

    dealii::AffineConstraints<double> homogeneous_constraints; // zero Dirichlet increments
    dealii::AffineConstraints<double> step_constraints;        // increments to the step's target
    dealii::AffineConstraints<double> load_constraints; // path following: d(displacements)/d(load)

    dealii::TrilinosWrappers::SparseMatrix tangent_matrix;    // CG and GMRES
    std::unique_ptr<OrderedSystem<dim>> ordered_system;       // direct
    dealii::TrilinosWrappers::MPI::Vector solution;           // current iterate (owned)
    dealii::TrilinosWrappers::MPI::Vector committed_solution; // last converged (owned)
    dealii::TrilinosWrappers::MPI::Vector ghosted_solution;   // current iterate (relevant)
    dealii::TrilinosWrappers::MPI::Vector residual;           // f_ext - f_int, condensed
    dealii::TrilinosWrappers::MPI::Vector internal_force;     // f_int on all dofs (reactions)
    dealii::TrilinosWrappers::MPI::Vector load_rhs; // path following, CG and GMRES: -K du_load

    std::unique_ptr<Material<dim>> material;
    dealii::CellDataStorage<CellIterator, QuadraturePointData> qp_data;

    // Path following: the opening it controls (null without), the load factor of the current
    // iterate and of the last converged step.
    std::unique_ptr<OpeningControl<dim>> opening;
    double load_factor = 0.0, committed_load_factor = 0.0;

    double current_time = 0.0;
    double step_size = 0.0;
    unsigned int step_number = 0;
    double force_scale = 0.0; // largest |f_int| so far: scale of the residual tolerance
    // The responses in the quadrature-point data describe the committed state (the last step
    // converged and its commit changed nothing): the next predictor needs no evaluation.
    bool responses_are_committed = false;

    std::vector<BoundaryResult<dim>> boundary_state;
    std::vector<StepReport> reports;
    PvdLog pvd;
    CurveLog curve;
  };
} // namespace fe2dem::fem
