// `fe2dem curves PATHS.prm`: homogenised constitutive curves. Every strain path runs on every
// prepared periodic sample (RVE sizes x seeds) through the material point an FE^2 model uses;
// the (path, sample) jobs are shared round robin over the MPI ranks and rank 0 writes the files.
#include "coupling/collective.h"
#include "curves_output.h"
#include "prm_curves.h"
#include "prm_dem.h"
#include "subcommands.h"

#include "dem/progress.h"
#include "dem/rve/material_point.h"

#include <mpi.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace fe2dem::apps
{
  namespace
  {
    struct Ranks
    {
      int rank = 0, size = 1;
      /// A failure on any rank stops all of them with the lowest failing rank's message.
      void check(const std::string &error) const
      {
        coupling::throw_on_any_rank(error, MPI_COMM_WORLD);
      }
    };

    const char *const kUsage =
        "usage: fe2dem curves PATHS.prm [--set \"Section/Name=value\"]... [--output DIR]\n"
        "       fe2dem curves [PATHS.prm] --print-parameters\n"
        "Runs every strain path of PATHS.prm on every prepared periodic sample and writes\n"
        "curves.h5 and curves_<path>.csv to DIR (default: output/curves); prepared samples are\n"
        "cached in DIR/samples/. Under mpirun the (path, sample) jobs are shared by the ranks.\n"
        "Plots: /usr/bin/python3 scripts/plot_curves.py DIR\n"
        "Exit status: 0 done, 1 error, 3 a path diverged (its curve ends early, status in "
        "curves.h5).\n";

    // One tag: MPI keeps the order of the messages from one rank, and rank 0 receives the jobs
    // of each rank in the order that rank sends them.
    void send(const std::vector<char> &bytes)
    {
      const int tag = 0;
      unsigned long n = bytes.size();
      MPI_Send(&n, 1, MPI_UNSIGNED_LONG, 0, tag, MPI_COMM_WORLD);
      MPI_Send(bytes.data(), int(n), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
    }

    std::vector<char> receive(int from)
    {
      const int tag = 0;
      unsigned long n = 0;
      MPI_Recv(&n, 1, MPI_UNSIGNED_LONG, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::vector<char> bytes(n);
      MPI_Recv(bytes.data(), int(n), MPI_CHAR, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return bytes;
    }

    int run(int argc, char **argv, const Ranks &mpi)
    {
      std::string file, output = "output/curves";
      std::vector<std::string> overrides;
      bool print = false;
      for (int a = 1; a < argc; ++a)
      {
        const std::string arg = argv[a];
        if (arg == "--print-parameters")
          print = true;
        else if (arg == "--help" || arg == "-h")
        {
          if (mpi.rank == 0)
            std::cout << kUsage;
          return 0;
        }
        else if ((arg == "--set" || arg == "--output") && a + 1 < argc)
          (arg == "--set" ? (void)overrides.push_back(argv[++a]) : (void)(output = argv[++a]));
        else if (arg.rfind("--", 0) == 0 || !file.empty())
        {
          if (mpi.rank == 0)
            std::cerr << "fe2dem curves: unexpected argument '" << arg << "'\n" << kUsage;
          return 2;
        }
        else
          file = arg;
      }
      if (!print && file.empty() && overrides.empty())
      {
        if (mpi.rank == 0)
          std::cerr << kUsage;
        return 2;
      }
      // the paths run, and those declared: also the file's own, so that --set "Paths/Names=a"
      // picks one of them without its sections becoming unknown
      const std::vector<std::string> names = file.empty() && overrides.empty()
                                                 ? std::vector<std::string>{kDefaultPathNames}
                                                 : read_path_names(file, overrides);
      std::vector<std::string> declared = names;
      if (!file.empty())
        for (const std::string &n : read_path_names(file, {}))
          if (std::find(declared.begin(), declared.end(), n) == declared.end())
            declared.push_back(n);
      dealii::ParameterHandler prm;
      declare_curves_parameters(prm, declared);
      if (print)
      {
        if (mpi.rank == 0)
          prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
        return 0;
      }
      read_parameters(prm, file, overrides);
      const CurvesSetup setup = parse_curves_parameters(prm, names);
      const std::string folder = file.empty()
                                     ? std::filesystem::current_path().string()
                                     : std::filesystem::absolute(file).parent_path().string();
      std::vector<coupling::SampleFile> list =
          coupling::provide_samples(setup.samples, folder, output, MPI_COMM_WORLD);
      // jobs: every path on every sample, path-major; job j runs on rank j % size
      const std::size_t jobs = setup.paths.size() * list.size();
      std::vector<std::size_t> mine;
      for (std::size_t j = std::size_t(mpi.rank); j < jobs; j += std::size_t(mpi.size))
        mine.push_back(j);

      std::vector<std::vector<char>> done;
      std::string error;
      {
        // every job starts from its sample file; a first pass checks the files and sums the
        // steps for the progress line's ETA (a strain rate needs the sample's time step)
        auto load = [&](const coupling::SampleFile &sample)
        {
          try
          {
            return dem::rve::MaterialPoint::load(sample.file);
          }
          catch (const std::exception &e)
          {
            throw std::runtime_error(
                std::string(e.what()) +
                (setup.samples.prepare ? "; delete this cached sample to prepare it again"
                                       : "; Sample/Files must name prepared periodic samples "
                                         "(material-point files, e.g. OUTPUT/samples/*.h5 of a run "
                                         "with Source = prepare)"));
          }
        };
        std::uint64_t total = 0, finished = 0;
        try
        {
          for (const std::size_t j : mine)
            total += estimated_steps(setup.paths[j / list.size()],
                                     load(list[j % list.size()]).system().settings().time_step);
        }
        catch (const std::exception &e)
        {
          error = e.what();
        }
        mpi.check(error);
        // every sample file is verified: only now is the output folder made (a refused run
        // leaves none; prepared samples have made their cache folder themselves)
        std::filesystem::create_directories(output);
        // one progress line (rank 0's share) keeps stderr readable under mpirun
        dem::Progress progress("fe2dem curves", total, setup.samples.progress && mpi.rank == 0);
        for (std::size_t k = 0; k < mine.size() && error.empty(); ++k)
        {
          const PathSpec &path = setup.paths[mine[k] / list.size()];
          coupling::SampleFile sample = list[mine[k] % list.size()];
          dem::rve::MaterialPoint point = load(sample);
          sample.particles = point.system().particles().size();
          if (!setup.samples.prepare)
            sample.label = "n" + std::to_string(sample.particles) + "_" + sample.label;
          try
          {
            PathResult r = run_path(
                point, path,
                [&](std::uint64_t steps)
                {
                  finished += steps;
                  progress.update(finished & ~std::uint64_t(255)); // it looks at multiples of 256
                });
            r.sample = sample.label;
            r.particles = sample.particles;
            r.seed = sample.seed;
            r.sigma0 = setup.stress_unit > 0 ? setup.stress_unit
                                             : point.scene().pair_contact.k2_max /
                                                   point.system().particles().mean_radius();
            done.push_back(r.to_bytes());
          }
          catch (const std::exception &e)
          {
            error = "path " + path.name + " on sample " + sample.label + ": " + e.what();
          }
        }
        progress.finish(finished);
      }
      mpi.check(error);

      if (mpi.rank != 0)
      {
        for (std::size_t k = 0; k < mine.size(); ++k)
          send(done[k]);
        return 0;
      }
      std::vector<PathResult> results;
      for (std::size_t j = 0; j < jobs; ++j)
        results.push_back(PathResult::from_bytes(j % std::size_t(mpi.size) == 0
                                                     ? done[j / std::size_t(mpi.size)]
                                                     : receive(int(j % std::size_t(mpi.size)))));
      write_curves_h5(output + "/curves.h5", setup.paths, results);
      for (const PathSpec &p : setup.paths)
        write_curves_csv(output + "/curves_" + p.name + ".csv", p, results);
      int status = 0;
      for (const PathResult &r : results)
        if (r.status != "completed")
        {
          std::cerr << "fe2dem curves: path " << r.path << " on " << r.sample << ": " << r.status
                    << '\n';
          status = 3;
        }
      std::cerr << "fe2dem curves: " << setup.paths.size() << " paths x " << list.size()
                << " samples on " << mpi.size << " rank(s) -> " << output
                << "/curves.h5, curves_<path>.csv\n";
      return status;
    }
  } // namespace

  int curves_main(int argc, char **argv)
  {
    Ranks mpi;
    MPI_Comm_rank(MPI_COMM_WORLD, &mpi.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &mpi.size);
    try
    {
      return run(argc, argv, mpi);
    }
    catch (const std::exception &)
    {
      // every rank fails alike (bad input, or a failure made collective): rank 0 reports it
      if (mpi.rank == 0)
        throw;
      return 1;
    }
  }
} // namespace fe2dem::apps
