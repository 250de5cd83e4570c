// Checkpoint/restart of Solid<dim>: the refined forest, the committed displacement and every
// material point's committed state, plus the step counters and output records.
//
// Layout: DIR/checkpoint/{mesh*, state.txt, manifest.txt}. It is written into
// DIR/checkpoint.tmp, the manifest last, and then renamed over the previous checkpoint, so an
// interrupted write never leaves a broken one (the previous one is kept as DIR/checkpoint.old
// during the swap, and a restart finds either). A restart verifies the manifest (the job, every
// file's size and CRC) before deal.II reads anything. Loading works on any number of ranks: the
// states travel with their cells through p4est.
#include "checkpoint_manifest.h"
#include "solid.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/solution_transfer.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fe2dem::fem
{
  using namespace dealii;
  namespace fs = std::filesystem;

  namespace
  {
    std::string exact(const double x)
    {
      std::ostringstream out;
      out << std::setprecision(17) << x;
      return out.str();
    }

    // What a checkpoint's states and mesh belong to. The load programmes and the stepping may
    // change on a restart (to extend a run); the mesh, the conditions' boundaries and kinds,
    // and the material may not.
    template <int dim>
    JobIdentity job_identity(const Parameters &prm, const std::string &material)
    {
      const MeshParameters &m = prm.mesh;
      JobIdentity job = {{"Dimension", std::to_string(prm.dimension)},
                         {"Degree", std::to_string(prm.degree)},
                         {"Mesh/Type", m.type},
                         {"Mesh/File", m.file},
                         {"Mesh/Length", exact(m.length)},
                         {"Mesh/Width", exact(m.width)},
                         {"Mesh/Thickness", exact(m.thickness)},
                         {"Mesh/Coarse cell size", exact(m.coarse_cell_size)},
                         {"Mesh/Notch depth", exact(m.notch_depth)},
                         {"Mesh/Notch width", exact(m.notch_width)},
                         {"Mesh/Hole radius", exact(m.hole_radius)},
                         {"Mesh/Inner radius", exact(m.inner_radius)},
                         {"Mesh/Outer radius", exact(m.outer_radius)},
                         {"Mesh/Global refinements", std::to_string(m.refinements)},
                         {"Mesh/Distortion", exact(m.distortion)},
                         {"Material/Model", material},
                         {"Path following/Control", prm.path_following.control}};
      std::string conditions;
      const auto &c = prm.boundary.conditions;
      for (const auto &d : c.displacement)
      {
        conditions += "displacement " + std::to_string(d.boundary_id) + ":";
        for (unsigned int i = 0; i < dim; ++i)
          conditions += d.components[i] ? "1" : "0";
        conditions += "; ";
      }
      for (const auto &t : c.traction)
        conditions += "traction " + std::to_string(t.boundary_id) + "; ";
      for (const auto &p : c.pressure)
        conditions += "pressure " + std::to_string(p.boundary_id) + "; ";
      job.emplace_back("Boundary conditions", conditions);
      return job;
    }

  } // namespace

  template <int dim>
  void Solid<dim>::save_checkpoint() const
  {
    const std::string dir = prm.output.directory + "/checkpoint";
    const std::string temporary = dir + ".tmp", old = dir + ".old";
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
    if (root)
    {
      fs::remove_all(temporary);
      fs::create_directories(temporary);
    }
    MPI_Barrier(comm);

    auto &tria = const_cast<parallel::distributed::Triangulation<dim> &>(triangulation);
    TrilinosWrappers::MPI::Vector committed(locally_owned_dofs, locally_relevant_dofs, comm);
    committed = committed_solution;
    parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector> transfer(
        dof_handler);
    transfer.prepare_for_serialization(committed);
    tria.register_data_attach(
        [this](const CellIterator &cell, const auto)
        {
          std::ostringstream out(std::ios::binary);
          for (const auto &data : qp_data.get_data(cell))
          {
            out.write(reinterpret_cast<const char *>(&data->committed_strain),
                      sizeof(data->committed_strain));
            out.write(reinterpret_cast<const char *>(&data->response), sizeof(data->response));
            data->point->save(out);
          }
          const std::string bytes = out.str();
          return std::vector<char>(bytes.begin(), bytes.end());
        },
        true);
    tria.save(temporary + "/mesh");

    if (root)
    {
      std::ofstream state(temporary + "/state.txt");
      state << std::setprecision(17) << current_time << ' ' << step_size << ' ' << step_number
            << ' ' << force_scale << ' ' << responses_are_committed << ' ' << committed_load_factor
            << '\n';
      pvd.save(state);
      curve.save(state);
      state.close();
      if (!state)
        throw std::runtime_error("cannot write the checkpoint in '" + temporary + "'");
      write_checkpoint_manifest(temporary, job_identity<dim>(prm, material->name()));
      fs::remove_all(old);
      if (fs::exists(dir))
        fs::rename(dir, old);
      fs::rename(temporary, dir);
      fs::remove_all(old);
    }
    MPI_Barrier(comm);
  }

  template <int dim>
  void Solid<dim>::load_checkpoint(const std::string &requested)
  {
    // Rank 0 verifies, every rank gets its verdict: no rank may start reading a file another
    // has refused.
    std::string directory, refusal;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      try
      {
        directory = resolve_checkpoint(requested, job_identity<dim>(prm, material->name()));
      }
      catch (const std::exception &e)
      {
        refusal = e.what();
      }
    refusal = Utilities::MPI::broadcast(comm, refusal, 0);
    if (!refusal.empty())
      throw std::runtime_error(refusal);
    directory = Utilities::MPI::broadcast(comm, directory, 0);
    if (directory != requested)
      pcout << "no checkpoint '" << requested << "' (a run was killed while it replaced it): "
            << "restarting from the complete '" << directory << "'" << std::endl;

    std::ifstream state(directory + "/state.txt");
    state >> current_time >> step_size >> step_number >> force_scale >> responses_are_committed >>
        committed_load_factor;
    load_factor = committed_load_factor;
    pvd.load(state);
    curve.load(state);
    if (!state)
      throw std::runtime_error("Output/Restart from: '" + directory + "/state.txt' is damaged");

    try
    {
      triangulation.load(directory + "/mesh");
    }
    catch (const std::exception &e)
    {
      throw std::runtime_error(
          "Output/Restart from: cannot load the mesh of '" + directory +
          "' (the Mesh parameters must be those of the run that wrote it): " + e.what());
    }
    setup_system();
    setup_quadrature_point_data();

    parallel::distributed::SolutionTransfer<dim, TrilinosWrappers::MPI::Vector> transfer(
        dof_handler);
    transfer.deserialize(committed_solution);
    solution = committed_solution;
    ghosted_solution = solution;

    const unsigned int handle = triangulation.register_data_attach(
        [](const CellIterator &, const auto) { return std::vector<char>(); }, true);
    triangulation.notify_ready_to_unpack(
        handle,
        [this](const CellIterator &cell, const auto, const auto &range)
        {
          std::istringstream in(std::string(range.begin(), range.end()), std::ios::binary);
          for (const auto &data : qp_data.get_data(cell))
          {
            in.read(reinterpret_cast<char *>(&data->committed_strain),
                    sizeof(data->committed_strain));
            in.read(reinterpret_cast<char *>(&data->response), sizeof(data->response));
            data->point->load(in);
            data->trial_strain = data->committed_strain;
          }
        });
    pcout << "restarted from '" << directory << "' at t = " << current_time << " (step "
          << step_number << ")" << std::endl;
  }

  template void Solid<2>::save_checkpoint() const;
  template void Solid<3>::save_checkpoint() const;
  template void Solid<2>::load_checkpoint(const std::string &);
  template void Solid<3>::load_checkpoint(const std::string &);
} // namespace fe2dem::fem
