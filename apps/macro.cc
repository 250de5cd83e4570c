// `fe2dem macro JOB.prm`: a quasi-static macro-scale solid mechanics job (fem::Solid).
#include "prm_dem.h"
#include "subcommands.h"

#include "fem/mesh.h"
#include "fem/parameters.h"
#include "fem/solid.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fe2dem::apps
{
  namespace
  {
    const char *usage =
        "usage: fe2dem macro JOB.prm [--set \"Section/Name=value\"]... [--output DIR]\n"
        "       fe2dem macro [JOB.prm] --print-parameters\n"
        "       fe2dem macro JOB.prm --check [--set ...]\n"
        "Runs the quasi-static solid mechanics job JOB.prm (MPI-parallel under mpirun).\n"
        "--print-parameters lists every parameter with its default and documentation.\n"
        "--check reads the job, builds its coarse mesh and checks the boundary ids, without\n"
        "building the material (an RVE material's samples) or solving.\n"
        "Exit status: 0 finished, 1 error, 2 bad command line, 3 stopped early (last converged\n"
        "state saved).\n";

    /// --check: the job's parameters, coarse mesh and boundary ids are valid.
    template <int dim>
    int check(const fem::Parameters &parameters, const std::string &job)
    {
      dealii::Triangulation<dim> coarse;
      fem::make_coarse_mesh(parameters.mesh, coarse);
      fem::check_boundary_ids(coarse, parameters.boundary.conditions, parameters.mesh.type);
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "fe2dem macro: " << job << ": a valid job (" << dim << "D, "
                  << coarse.n_active_cells() << " coarse cells, material '"
                  << parameters.material.model << "')" << std::endl;
      return 0;
    }

    /// Builds the job (a refused one writes nothing), records the parameters used, runs it.
    template <int dim>
    int run(const fem::Parameters &parameters, const dealii::ParameterHandler &prm)
    {
      fem::Solid<dim> solid(parameters, MPI_COMM_WORLD, std::cout);
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::filesystem::create_directories(parameters.output.directory);
        std::ofstream used(parameters.output.directory + "/parameters.prm");
        prm.print_parameters(used, dealii::ParameterHandler::ShortPRM);
      }
      const fem::RunSummary summary = solid.run();
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "fe2dem macro: " << summary.message << std::endl;
      return summary.completed ? 0 : 3;
    }
  } // namespace

  int macro_main(int argc, char **argv)
  {
    std::string job, output;
    std::vector<std::string> assignments;
    bool print_parameters = false, check_only = false;
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h")
      {
        std::cout << usage;
        return 0;
      }
      if (arg == "--print-parameters")
        print_parameters = true;
      else if (arg == "--check")
        check_only = true;
      else if ((arg == "--set" || arg == "--output") && i + 1 < argc)
        (arg == "--set" ? assignments.emplace_back() : output) = argv[++i];
      else if (arg.rfind("--", 0) == 0 || !job.empty())
      {
        std::cerr << "fe2dem macro: unexpected argument '" << arg << "'\n" << usage;
        return 2;
      }
      else
        job = arg;
    }
    if (job.empty() && !print_parameters)
    {
      std::cerr << "fe2dem macro: no job file given\n" << usage;
      return 2;
    }

    if (!output.empty())
      assignments.push_back("Output/Directory=" + output);
    dealii::ParameterHandler prm;
    fem::Parameters::declare(prm);
    read_parameters(prm, job, assignments);

    if (print_parameters)
    {
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        prm.print_parameters(std::cout, dealii::ParameterHandler::PRM |
                                            dealii::ParameterHandler::KeepDeclarationOrder);
      return 0;
    }

    fem::Parameters parameters;
    parameters.parse(prm);
    if (check_only)
      return parameters.dimension == 2 ? check<2>(parameters, job) : check<3>(parameters, job);
    return parameters.dimension == 2 ? run<2>(parameters, prm) : run<3>(parameters, prm);
  }
} // namespace fe2dem::apps
