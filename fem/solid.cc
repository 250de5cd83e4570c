#include "solid.h"

#include "mesh.h"

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <set>
#include <stdexcept>

namespace fe2dem::fem
{
  using namespace dealii;

  template <int dim>
  Solid<dim>::Solid(const Parameters &parameters, MPI_Comm comm, std::ostream &log)
      : Solid(parameters, nullptr, comm, log)
  {
  }

  template <int dim>
  std::unique_ptr<Material<dim>> Solid<dim>::create_material(const Parameters &parameters,
                                                             MPI_Comm comm)
  {
    const auto &factory = parameters.material.factory;
    if (!factory)
      throw std::runtime_error("Material/Model '" + parameters.material.model +
                               "': the material parameters were not parsed");
    const MaterialContext context{comm, parameters.output.directory};
    if constexpr (dim == 2)
      return factory->create_2d(context);
    else
      return factory->create_3d(context);
  }

  template <int dim>
  Solid<dim>::Solid(const Parameters &parameters, std::unique_ptr<Material<dim>> model,
                    MPI_Comm comm, std::ostream &log)
      : prm(parameters)
      , comm(comm)
      , pcout(log, Utilities::MPI::this_mpi_process(comm) == 0)
      , triangulation(comm)
      , fe(FE_Q<dim>(parameters.degree), dim)
      , dof_handler(triangulation)
      , mapping(parameters.degree)
      , quadrature(parameters.degree + 1)
      , face_quadrature(parameters.degree + 1)
      , material(std::move(model))
      , step_size(parameters.stepping.initial_step)
  {
    if (parameters.dimension != dim)
      throw std::runtime_error("Solid<" + std::to_string(dim) +
                               "> built for Dimension = " + std::to_string(parameters.dimension));
    make_mesh();
    // only a job whose mesh and boundaries are right builds its material (an RVE material
    // prepares samples, minutes of work a refused job should not cost)
    if (!material)
      material = create_material(parameters, comm);
    if (!prm.output.restart_from.empty())
      load_checkpoint(prm.output.restart_from);
    else
    {
      setup_system();
      setup_quadrature_point_data();
      std::vector<std::string> columns = {"step", "time", "iterations"};
      if (opening)
        columns.insert(columns.end(), {"load_factor", "opening"});
      const char axis[] = {'x', 'y', 'z'};
      for (const auto id : prm.boundary.conditions.boundary_ids())
      {
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back("u" + std::to_string(id) + "_" + axis[d]);
        for (unsigned int d = 0; d < dim; ++d)
          columns.push_back("F" + std::to_string(id) + "_" + axis[d]);
      }
      curve.set_header(columns);
    }
    pcout << "fe2dem macro: " << dim << "D, Q" << prm.degree << ", "
          << triangulation.n_global_active_cells() << " cells, " << dof_handler.n_dofs()
          << " dofs, material '" << material->name() << "', "
          << Utilities::MPI::n_mpi_processes(comm) << " rank(s)" << std::endl;
  }

  template <int dim>
  Solid<dim>::~Solid()
  {
    qp_data.clear();
  }

  template <int dim>
  void Solid<dim>::make_mesh()
  {
    Triangulation<dim> coarse;
    make_coarse_mesh(prm.mesh, coarse);
    check_boundary_ids(coarse, prm.boundary.conditions, prm.mesh.type);
    triangulation.copy_triangulation(coarse);
    // A transfinite-interpolation manifold refers to the triangulation it was initialised with:
    // re-initialise the copies on the distributed one.
    for (const auto id : triangulation.get_manifold_ids())
      if (id != numbers::flat_manifold_id &&
          dynamic_cast<const TransfiniteInterpolationManifold<dim> *>(
              &triangulation.get_manifold(id)))
      {
        triangulation.reset_manifold(id);
        TransfiniteInterpolationManifold<dim> manifold;
        manifold.initialize(triangulation);
        triangulation.set_manifold(id, manifold);
      }
    // A restart loads the refined forest from the checkpoint instead.
    if (prm.output.restart_from.empty())
      triangulation.refine_global(prm.mesh.refinements);
  }

  template <int dim>
  void Solid<dim>::setup_system()
  {
    dof_handler.distribute_dofs(fe);
    locally_owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);

    homogeneous_constraints.clear();
    homogeneous_constraints.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, homogeneous_constraints);
    const auto dirichlet_dofs = dirichlet_values([](const LoadProgramme &) { return 0.0; });
    for (const auto &[dof, value] : dirichlet_dofs)
      if (!homogeneous_constraints.is_constrained(dof))
        homogeneous_constraints.add_line(dof);
    homogeneous_constraints.close();

    const auto &path = prm.path_following;
    if (path.active())
    {
      // The same constrained dofs, with the displacements' rates per unit load factor.
      load_constraints.clear();
      load_constraints.reinit(locally_relevant_dofs);
      DoFTools::make_hanging_node_constraints(dof_handler, load_constraints);
      for (const auto &[dof, rate] :
           dirichlet_values([](const LoadProgramme &p) { return p.slope(); }))
        if (!load_constraints.is_constrained(dof))
        {
          load_constraints.add_line(dof);
          load_constraints.set_inhomogeneity(dof, rate);
        }
      load_constraints.close();
      std::array<Point<dim>, 2> points;
      for (unsigned int p = 0; p < 2; ++p)
        for (unsigned int d = 0; d < dim; ++d)
          points[p][d] = path.points[p][d];
      opening =
          std::make_unique<OpeningControl<dim>>(mapping, dof_handler, points, path.component, comm);
      pcout << "path following: the opening " << opening->describe()
            << " follows Path following/Opening" << std::endl;
    }

    if (prm.linear_solver.type == "direct")
      ordered_system =
          std::make_unique<OrderedSystem<dim>>(dof_handler, homogeneous_constraints, comm);
    else
    {
      TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs, locally_owned_dofs,
                                                 locally_relevant_dofs, comm);
      DoFTools::make_sparsity_pattern(dof_handler, sparsity, homogeneous_constraints, false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      tangent_matrix.reinit(sparsity);
    }

    solution.reinit(locally_owned_dofs, comm);
    committed_solution.reinit(locally_owned_dofs, comm);
    residual.reinit(locally_owned_dofs, comm);
    internal_force.reinit(locally_owned_dofs, comm);
    if (opening && !ordered_system)
      load_rhs.reinit(locally_owned_dofs, comm);
    ghosted_solution.reinit(locally_owned_dofs, locally_relevant_dofs, comm);
  }

  template <int dim>
  void Solid<dim>::setup_quadrature_point_data()
  {
    FEValues<dim> fe_values(mapping, fe, quadrature, update_quadrature_points);
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        qp_data.initialize(cell, quadrature.size());
        fe_values.reinit(cell);
        auto data = qp_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          data[q]->point = material->create_point(
              {fe_values.quadrature_point(q), std::pow(cell->measure(), 1.0 / dim)});
      }
  }

  template <int dim>
  std::map<types::global_dof_index, double>
  Solid<dim>::dirichlet_values(const std::function<double(const LoadProgramme &)> &of) const
  {
    std::map<types::global_dof_index, double> values;
    for (const auto &c : prm.boundary.conditions.displacement)
    {
      std::vector<bool> mask(c.components.begin(), c.components.begin() + dim);
      std::vector<double> value(dim, of(c.programme));
      VectorTools::interpolate_boundary_values(mapping, dof_handler, c.boundary_id,
                                               Functions::ConstantFunction<dim>(value), values,
                                               ComponentMask(mask));
    }
    return values;
  }

  template <int dim>
  double Solid<dim>::prescribed(const LoadProgramme &programme, const double t_new) const
  {
    return opening ? programme.value_on_line(load_factor) : programme.value(t_new);
  }

  template <int dim>
  void Solid<dim>::make_step_constraints(const double t_new)
  {
    step_constraints.clear();
    step_constraints.reinit(locally_relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, step_constraints);
    for (const auto &[dof, value] :
         dirichlet_values([&](const LoadProgramme &p) { return prescribed(p, t_new); }))
      if (locally_relevant_dofs.is_element(dof) && !step_constraints.is_constrained(dof))
      {
        step_constraints.add_line(dof);
        step_constraints.set_inhomogeneity(dof, value - ghosted_solution(dof));
      }
    step_constraints.close();
  }

  template <int dim>
  bool Solid<dim>::evaluate_material(const EvaluationContext &context, std::string &reason)
  {
    ghosted_solution = solution;
    FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<SymmetricTensor<2, dim>> strains(quadrature.size());
    std::vector<EvaluationRequest<dim>> batch;
    batch.reserve(triangulation.n_locally_owned_active_cells() * quadrature.size());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        fe_values[displacement].get_function_symmetric_gradients(ghosted_solution, strains);
        auto data = qp_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          data[q]->trial_strain = strains[q];
          batch.push_back(
              {data[q]->point.get(), strains[q] - data[q]->committed_strain, &data[q]->response});
        }
      }
    const BatchStatus status = material->evaluate(context, batch);
    const bool accepted = Utilities::MPI::min(status.accepted ? 1 : 0, comm) == 1;
    if (!accepted)
      reason = status.accepted ? "a material point on another rank refused the increment"
                               : "material point refused the increment: " + status.reason;
    return accepted;
  }

  template <int dim>
  void Solid<dim>::assemble(const double t_new, const AffineConstraints<double> &constraints)
  {
    if (ordered_system)
      ordered_system->begin_assembly();
    else
    {
      tangent_matrix = 0;
      residual = 0;
      internal_force = 0;
      if (opening)
        load_rhs = 0;
    }

    FEValues<dim> fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values);
    FEFaceValues<dim> fe_face_values(mapping, fe, face_quadrature,
                                     update_values | update_normal_vectors | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    const unsigned int n = fe.n_dofs_per_cell();
    FullMatrix<double> cell_matrix(n, n);
    Vector<double> cell_residual(n), cell_internal(n);
    const Vector<double> no_load(n); // the load factor acts only through load_constraints
    std::vector<types::global_dof_index> dofs(n);
    std::vector<SymmetricTensor<2, dim>> grad(n), grad_times_tangent(n);

    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        cell_matrix = 0;
        cell_residual = 0;
        cell_internal = 0;
        const auto data = qp_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const auto &response = data[q]->response;
          const double JxW = fe_values.JxW(q);
          for (unsigned int i = 0; i < n; ++i)
          {
            grad[i] = fe_values[displacement].symmetric_gradient(i, q);
            grad_times_tangent[i] = grad[i] * response.tangent;
            cell_internal(i) += grad[i] * response.stress * JxW;
          }
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              cell_matrix(i, j) += grad_times_tangent[i] * grad[j] * JxW;
        }

        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
          {
            Tensor<1, dim> traction;
            bool loaded = false;
            for (const auto &c : prm.boundary.conditions.traction)
              if (c.boundary_id == face->boundary_id())
              {
                for (unsigned int d = 0; d < dim; ++d)
                  traction[d] += c.direction[d] * c.programme.value(t_new);
                loaded = true;
              }
            double pressure = 0;
            for (const auto &c : prm.boundary.conditions.pressure)
              if (c.boundary_id == face->boundary_id())
              {
                pressure += c.programme.value(t_new);
                loaded = true;
              }
            if (!loaded)
              continue;
            fe_face_values.reinit(cell, face);
            for (unsigned int q = 0; q < face_quadrature.size(); ++q)
            {
              const Tensor<1, dim> t = traction - pressure * fe_face_values.normal_vector(q);
              for (unsigned int i = 0; i < n; ++i)
                cell_residual(i) +=
                    fe_face_values[displacement].value(i, q) * t * fe_face_values.JxW(q);
            }
          }

        cell_residual -= cell_internal;
        if (ordered_system)
          ordered_system->add_cell(cell_matrix, cell_residual, cell_internal);
        else
        {
          cell->get_dof_indices(dofs);
          constraints.distribute_local_to_global(cell_matrix, cell_residual, dofs, tangent_matrix,
                                                 residual);
          internal_force.add(dofs, cell_internal);
          if (opening)
            load_constraints.distribute_local_to_global(no_load, dofs, load_rhs, cell_matrix);
        }
      }
    if (ordered_system)
      ordered_system->finish_assembly(constraints, residual, internal_force,
                                      opening ? &load_constraints : nullptr);
    else
    {
      tangent_matrix.compress(VectorOperation::add);
      residual.compress(VectorOperation::add);
      internal_force.compress(VectorOperation::add);
      if (opening)
        load_rhs.compress(VectorOperation::add);
    }
  }

  template <int dim>
  double Solid<dim>::norm(const TrilinosWrappers::MPI::Vector &v) const
  {
    return ordered_system ? ordered_system->l2_norm(v) : v.l2_norm();
  }

  template <int dim>
  std::vector<double> Solid<dim>::sum_over_cells(const std::vector<double> &values,
                                                 const unsigned int k) const
  {
    if (ordered_system)
      return ordered_system->sum_over_cells(values, k);
    std::vector<double> totals(k, 0.0);
    for (std::size_t i = 0; i < values.size(); ++i)
      totals[i % k] += values[i];
    for (auto &t : totals)
      t = Utilities::MPI::sum(t, comm);
    return totals;
  }

  template <int dim>
  bool Solid<dim>::solve_linear(const AffineConstraints<double> &constraints,
                                TrilinosWrappers::MPI::Vector &du, std::string &reason,
                                TrilinosWrappers::MPI::Vector *du_load)
  {
    du.reinit(locally_owned_dofs, comm);
    if (du_load)
      du_load->reinit(locally_owned_dofs, comm);
    else if (norm(residual) == 0.0)
    {
      constraints.distribute(du);
      return true;
    }
    if (ordered_system)
      return ordered_system->solve(constraints, du, reason, du_load ? &load_constraints : nullptr,
                                   du_load);
    const auto &ls = prm.linear_solver;
    SolverControl control(ls.max_iterations, 0.0);
    try
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData amg;
      amg.elliptic = true;
      amg.higher_order_elements = prm.degree > 1;
      amg.smoother_sweeps = 2;
      amg.aggregation_threshold = 0.02;
      DoFTools::extract_constant_modes(dof_handler, ComponentMask(dim, true), amg.constant_modes);
      TrilinosWrappers::PreconditionAMG preconditioner;
      preconditioner.initialize(tangent_matrix, amg);
      // One preconditioner for both right-hand sides of a path-following iteration.
      auto krylov = [&](const TrilinosWrappers::MPI::Vector &rhs, TrilinosWrappers::MPI::Vector &x)
      {
        const double rhs_norm = norm(rhs);
        if (rhs_norm == 0.0)
          return;
        control.set_tolerance(ls.relative_tolerance * rhs_norm);
        if (ls.type == "CG")
          SolverCG<TrilinosWrappers::MPI::Vector>(control).solve(tangent_matrix, x, rhs,
                                                                 preconditioner);
        else
          SolverGMRES<TrilinosWrappers::MPI::Vector>(
              control, SolverGMRES<TrilinosWrappers::MPI::Vector>::AdditionalData(100))
              .solve(tangent_matrix, x, rhs, preconditioner);
      };
      krylov(residual, du);
      if (du_load)
        krylov(load_rhs, *du_load);
    }
    catch (const std::exception &e)
    {
      reason = "linear solver (" + ls.type + ") failed after " +
               std::to_string(control.last_step()) + " iterations (residual " +
               std::to_string(control.last_value()) + ")" +
               (ls.type == "CG" ? "; a softening tangent is not positive definite: try "
                                  "Linear solver/Type = GMRES"
                                : "; try Linear solver/Type = direct or more iterations");
      return false;
    }
    constraints.distribute(du);
    if (du_load)
      load_constraints.distribute(*du_load);
    return true;
  }

  template <int dim>
  StepReport Solid<dim>::solve_step(const double t_new, const double dt)
  {
    Timer timer;
    EvaluationContext context{t_new, dt};
    const auto &newton = prm.newton;
    StepReport report;
    report.step = step_number + 1;
    report.time = t_new;
    report.step_size = dt;

    auto fail = [&](const std::string &why)
    {
      report.failure = why;
      report.wall_seconds = timer.wall_time();
      return report;
    };

    // Path following controls every step but time 0, the state at load factor 0.
    const bool controlled = opening && dt > 0.0;
    const double target = controlled ? prm.path_following.opening.value(t_new) : 0.0;
    const double target_change = controlled ? target - (*opening)(committed_solution) : 0.0;

    ghosted_solution = solution;
    // Iteration 0 (predictor) takes the boundary displacements to their new values through the
    // tangent; later iterations correct with zero increments on the constrained dofs. Under path
    // following every iteration corrects the load factor too, from the opening's error.
    if (!controlled)
      make_step_constraints(t_new);
    std::string reason;
    if (!responses_are_committed && !evaluate_material(context, reason))
      return fail(reason);
    assemble(t_new, controlled ? homogeneous_constraints : step_constraints);

    TrilinosWrappers::MPI::Vector du, du_load, base(locally_owned_dofs, comm), step_increment;
    double residual_norm = 0;
    for (unsigned int k = 0; k < newton.max_iterations; ++k)
    {
      context.iteration = k + 1;
      double load_change = 0;
      if (controlled)
      {
        // Bordering: du = du_r + dl du_load with the opening's linear constraint met exactly.
        if (!solve_linear(homogeneous_constraints, du, reason, &du_load))
          return fail(reason);
        const double response = (*opening)(du_load);
        if (!(std::abs(response) > 0.0))
          return fail("the opening does not change with the load factor (check Path "
                      "following/Opening points against the loaded boundaries)");
        load_change = (target - (*opening)(solution) - (*opening)(du)) / response;
        du.add(load_change, du_load);
      }
      else if (!solve_linear(k == 0 ? step_constraints : homogeneous_constraints, du, reason))
        return fail(reason);

      // Backtracking line search on the residual norm (not for the predictor, whose starting
      // residual is the previous equilibrium).
      base = solution;
      const double base_load = load_factor;
      double alpha = 1.0;
      const double previous = residual_norm;
      for (unsigned int ls = 0;; ++ls)
      {
        solution = base;
        solution.add(alpha, du);
        load_factor = base_load + alpha * load_change;
        if (!evaluate_material(context, reason))
          return fail(reason);
        assemble(t_new, homogeneous_constraints);
        residual_norm = norm(residual);
        const bool last_try = k == 0 || !newton.line_search || ls + 1 >= newton.max_line_search;
        if (last_try || residual_norm <= (1.0 - 1e-4 * alpha) * previous)
          break;
        alpha *= 0.5;
      }
      force_scale = std::max(force_scale, norm(internal_force));

      step_increment = solution;
      step_increment -= committed_solution;
      const double increment = alpha * norm(du);
      report.residuals.push_back(residual_norm);
      report.increments.push_back(increment);
      const double opening_error = controlled ? (*opening)(solution)-target : 0.0;
      pcout << "    iteration " << std::setw(2) << k + 1 << ": |r| = " << std::scientific
            << std::setprecision(3) << residual_norm << " (tol "
            << newton.residual_tolerance * force_scale << "), |du| = " << increment
            << (alpha < 1 ? ", line search " + std::to_string(alpha) : std::string());
      if (controlled)
        pcout << ", load factor " << std::setprecision(6) << load_factor;
      pcout << std::defaultfloat << std::endl;

      if (!std::isfinite(residual_norm) || !std::isfinite(increment) || !std::isfinite(load_factor))
        return fail("Newton diverged (residual not finite)");
      // The correction is measured against the step's increment, or against the displacement
      // itself in steps that hardly move (a hold); the opening (after a shortened line-search
      // step) against its change in the step.
      if (residual_norm <= newton.residual_tolerance * force_scale &&
          increment <=
              newton.increment_tolerance * std::max(norm(step_increment), norm(solution)) &&
          std::abs(opening_error) <=
              newton.increment_tolerance * std::max(std::abs(target_change), std::abs(target)))
      {
        report.converged = true;
        report.wall_seconds = timer.wall_time();
        return report;
      }
      // (a residual within its tolerance does not stagnate: the step waits on its increment)
      const unsigned int m = newton.stagnation_iterations;
      if (m > 0 && k >= m && residual_norm > newton.residual_tolerance * force_scale &&
          residual_norm > 0.5 * report.residuals[k - m])
        return fail("Newton stagnated: the residual did not halve in the " + std::to_string(m) +
                    " iterations up to iteration " + std::to_string(k + 1));
    }
    return fail("Newton did not converge in " + std::to_string(newton.max_iterations) +
                " iterations");
  }

  template <int dim>
  void Solid<dim>::commit_step(const EvaluationContext &context)
  {
    committed_solution = solution;
    committed_load_factor = load_factor;
    bool changed = false;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &data : qp_data.get_data(cell))
        {
          data->committed_strain = data->trial_strain;
          changed = data->point->commit(context) || changed;
        }
    changed = material->finish_commit(context) || changed;
    responses_are_committed = Utilities::MPI::max(changed ? 1 : 0, comm) == 0;
  }

  template <int dim>
  void Solid<dim>::rollback_step()
  {
    solution = committed_solution;
    load_factor = committed_load_factor;
    ghosted_solution = solution;
    responses_are_committed = false;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &data : qp_data.get_data(cell))
        {
          data->trial_strain = data->committed_strain;
          data->point->rollback();
        }
  }

  template <int dim>
  void Solid<dim>::compute_boundary_results()
  {
    boundary_state.clear();
    ghosted_solution = solution;
    FEFaceValues<dim> fe_face_values(mapping, fe, face_quadrature,
                                     update_values | update_JxW_values);
    const FEValuesExtractors::Vector displacement(0);
    std::vector<Tensor<1, dim>> u(face_quadrature.size());
    for (const auto id : prm.boundary.conditions.boundary_ids())
    {
      // Per cell: the integral of u over its faces on the boundary, then their area.
      std::vector<double> per_cell;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
        {
          Tensor<1, dim> integral;
          double area = 0;
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() == id)
            {
              fe_face_values.reinit(cell, face);
              fe_face_values[displacement].get_function_values(ghosted_solution, u);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
              {
                integral += u[q] * fe_face_values.JxW(q);
                area += fe_face_values.JxW(q);
              }
            }
          for (unsigned int d = 0; d < dim; ++d)
            per_cell.push_back(integral[d]);
          per_cell.push_back(area);
        }
      const std::vector<double> totals = sum_over_cells(per_cell, dim + 1);

      BoundaryResult<dim> result{id, {}, {}};
      for (unsigned int d = 0; d < dim; ++d)
      {
        result.mean_displacement[d] = totals[d] / totals[dim];
        std::vector<bool> mask(dim, false);
        mask[d] = true;
        const IndexSet dofs =
            DoFTools::extract_boundary_dofs(dof_handler, ComponentMask(mask), {id});
        if (ordered_system)
          result.force[d] = ordered_system->sum(internal_force, dofs);
        else
        {
          for (const auto i : dofs)
            if (locally_owned_dofs.is_element(i))
              result.force[d] += internal_force(i);
          result.force[d] = Utilities::MPI::sum(result.force[d], comm);
        }
      }
      boundary_state.push_back(result);
    }
  }

  template <int dim>
  void Solid<dim>::record_curve(const unsigned int iterations)
  {
    std::vector<double> row = {double(step_number), current_time, double(iterations)};
    if (opening)
      row.insert(row.end(), {load_factor, (*opening)(solution)});
    for (const auto &b : boundary_state)
    {
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back(b.mean_displacement[d]);
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back(b.force[d]);
    }
    curve.add(row);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
    {
      std::filesystem::create_directories(prm.output.directory);
      curve.write(prm.output.directory + "/curve.csv");
    }
  }

  template <int dim>
  RunSummary Solid<dim>::run()
  {
    const auto &stepping = prm.stepping;
    // Steps end on the programmes' kinks, the opening's too.
    std::set<double> breakpoints;
    for (const double t : prm.boundary.conditions.breakpoints())
      breakpoints.insert(t);
    if (opening)
      for (const double t : prm.path_following.opening.times())
        breakpoints.insert(t);
    const double eps = 1e-12 * stepping.end_time;
    if (step_number == 0)
    {
      // Time 0: the state the programmes prescribe at t = 0 (usually unloaded).
      pcout << "step 0: t = 0 (initial state)" << std::endl;
      const StepReport initial = solve_step(0.0, 0.0);
      if (!initial.converged)
        throw std::runtime_error("the initial state (time 0) does not converge: " +
                                 initial.failure);
      commit_step({0.0, 0.0});
      if (const std::string line = material->step_report(); !line.empty())
        pcout << "  " << line << std::endl;
      compute_boundary_results();
      record_curve(initial.residuals.size());
      if (prm.output.vtu_interval > 0)
        write_fields(0);
    }

    RunSummary summary;
    while (current_time < stepping.end_time - eps)
    {
      double t_new = std::min(current_time + step_size, stepping.end_time);
      for (const double b : breakpoints)
        if (b > current_time + eps && b < t_new - eps)
        {
          t_new = b;
          break;
        }
      const double dt = t_new - current_time;
      pcout << "step " << step_number + 1 << ": t = " << t_new << " (dt = " << dt << ")"
            << std::endl;
      StepReport report = solve_step(t_new, dt);
      reports.push_back(report);
      if (!report.converged)
      {
        rollback_step();
        step_size = dt * stepping.cut_factor;
        pcout << "  step failed: " << report.failure << "; cutting the step to " << step_size
              << std::endl;
        if (step_size < stepping.min_step)
        {
          summary.message = "stopped at t = " + std::to_string(current_time) +
                            ": the step to t = " + std::to_string(t_new) + " failed (" +
                            report.failure + ") and a step below Load stepping/Minimum step (" +
                            std::to_string(stepping.min_step) +
                            ") would be needed; the last converged state is in " +
                            prm.output.directory + " (fields and checkpoint)";
          break;
        }
        continue;
      }

      ++step_number;
      current_time = t_new;
      commit_step({t_new, dt});
      compute_boundary_results();
      record_curve(report.residuals.size());
      pcout << "  converged in " << report.residuals.size()
            << " iterations, |r| = " << report.residuals.back() << ", " << report.wall_seconds
            << " s" << std::endl;
      if (const std::string line = material->step_report(); !line.empty())
        pcout << "  " << line << std::endl;
      if (report.residuals.size() <= stepping.easy_iterations)
        step_size = std::min(stepping.max_step, step_size * stepping.growth_factor);

      const unsigned int vtu = prm.output.vtu_interval, checkpoint = prm.output.checkpoint_interval;
      if (vtu > 0 && step_number % vtu == 0)
        write_fields(step_number);
      if (checkpoint > 0 && step_number % checkpoint == 0)
        save_checkpoint();
    }

    summary.completed = current_time >= stepping.end_time - eps;
    summary.time = current_time;
    summary.steps = step_number;
    if (summary.completed)
      summary.message = "reached the end time " + std::to_string(stepping.end_time) + " in " +
                        std::to_string(step_number) + " steps";
    const unsigned int vtu = prm.output.vtu_interval;
    if (vtu > 0 && step_number % vtu != 0)
      write_fields(step_number);
    save_checkpoint();
    if (const std::string line = material->summary(); !line.empty())
      pcout << line << std::endl;
    return summary;
  }

  template <int dim>
  void Solid<dim>::for_each_quadrature_point(
      const std::function<void(const Point<dim> &, const SymmetricTensor<2, dim> &,
                               const SymmetricTensor<2, dim> &)> &f) const
  {
    FEValues<dim> fe_values(mapping, fe, quadrature, update_quadrature_points);
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        fe_values.reinit(cell);
        const auto data = qp_data.get_data(cell);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          f(fe_values.quadrature_point(q), data[q]->committed_strain, data[q]->response.stress);
      }
  }

  template <int dim>
  std::vector<std::vector<double>> Solid<dim>::point_internal_variables() const
  {
    std::vector<std::vector<double>> values;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &data : qp_data.get_data(cell))
          values.push_back(data->point->internal_variables());
    return values;
  }

  template <int dim>
  double Solid<dim>::mean_internal_variable(const unsigned int index) const
  {
    std::vector<double> per_cell;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        double sum = 0;
        for (const auto &data : qp_data.get_data(cell))
          sum += data->point->internal_variables().at(index);
        per_cell.push_back(sum);
        per_cell.push_back(qp_data.get_data(cell).size());
      }
    const auto totals = sum_over_cells(per_cell, 2);
    return totals[0] / totals[1];
  }

  template class Solid<2>;
  template class Solid<3>;
} // namespace fe2dem::fem
