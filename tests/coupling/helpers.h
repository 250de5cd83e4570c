#pragma once
// Shared by the coupling tests: FE^2 jobs from .prm text with the paper's material
// (examples/curves/material.prm) in small RVEs, prepared once per build of the test binary into
// a cache folder that every test process shares.
#include "coupling/rve_material.h"
#include "fem/parameters.h"
#include "fem/solid.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace fe2dem::coupling::testing
{
  inline std::ostream &quiet()
  {
    static std::ostream null(nullptr);
    return null;
  }

  /// A fresh scratch directory named after the running test (and @p suffix).
  inline std::string scratch_directory(const std::string &suffix = "")
  {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto dir = std::filesystem::temp_directory_path() / "fe2dem_coupling_tests" /
                     (std::string(info->test_suite_name()) + "." + info->name() + suffix);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::filesystem::remove_all(dir);
    MPI_Barrier(MPI_COMM_WORLD);
    return dir.string();
  }

  /// The sample cache of this build of the test binary (a file of another build is never read).
  inline std::string sample_cache()
  {
    const auto built = std::filesystem::last_write_time("/proc/self/exe").time_since_epoch();
    return (std::filesystem::temp_directory_path() /
            ("fe2dem_coupling_samples_" + std::to_string(built.count())))
        .string();
  }

  /// `subsection Material` of an FE^2 job: the paper's material in RVEs of @p particles spheres
  /// at dt = tc/50, @p steps DEM steps per increment, and @p extra lines inside Material/RVE.
  inline std::string rve_material(const std::string &extra = "", unsigned int particles = 64,
                                  unsigned int steps = 200)
  {
    std::ostringstream s;
    s << "subsection Material\n set Model = rve\n subsection RVE\n"
      << "  include " << FE2DEM_SOURCE_DIR << "/examples/curves/material.prm\n"
      << "  subsection Simulation\n   set Time step fraction = 0.02\n   set Progress = false\n"
      << "  end\n  subsection Sample\n   set Particle counts = " << particles
      << "\n   set Seeds = 1\n   set Cache folder = " << sample_cache() << "\n  end\n"
      << "  set Steps per increment = " << steps << "\n  set Threads = 1\n"
      << extra << " end\nend\n";
    return s.str();
  }

  /// Parameters of @p prm_text (the mesh, loads and stepping) with @p material, writing to a
  /// scratch directory without VTU files.
  inline fem::Parameters job(const std::string &prm_text, const std::string &material,
                             const std::string &suffix = "")
  {
    return fem::parameters_from_string(
        prm_text + material + "\nsubsection Output\n set Directory = " + scratch_directory(suffix) +
        "\n set VTU interval = 0\nend\n");
  }

  /// The RVE material of a job's Material section, made on this process alone.
  template <int dim>
  std::unique_ptr<RveMaterial<dim>> rve_material_of(const fem::Parameters &p)
  {
    const fem::MaterialContext context{MPI_COMM_SELF, p.output.directory};
    std::unique_ptr<fem::Material<dim>> m;
    if constexpr (dim == 2)
      m = p.material.factory->create_2d(context);
    else
      m = p.material.factory->create_3d(context);
    return std::unique_ptr<RveMaterial<dim>>(dynamic_cast<RveMaterial<dim> *>(m.release()));
  }

  /// A 2D bar of 2 x 1 cells pulled in x to strain 2e-4 in 4 steps, the lateral faces held at
  /// the samples' relaxed pressure p_r = 1e7 Pa (so that the initial state is in equilibrium),
  /// loose Newton tolerances, as DEM stresses need.
  inline std::string pulled_bar(unsigned int dimension = 2)
  {
    std::ostringstream s;
    s << "set Dimension = " << dimension << "\nsubsection Mesh\n set Type = bar\n"
      << " set Length = 2\n set Width = 1\n set Thickness = 1\n set Coarse cell size = 1\nend\n"
      << "subsection Boundary conditions\n set Symmetry = 0: x; 2: y"
      << (dimension == 3 ? "; 4: z" : "") << "\n set Displacement = 1: x: 0 0, 1 4e-4\n"
      << " set Pressure = 3: 1e7" << (dimension == 3 ? "; 5: 1e7" : "") << "\nend\n"
      << "subsection Load stepping\n set Initial step = 0.25\n set Maximum step = 0.25\n"
      << " set Minimum step = 0.01\nend\n"
      << "subsection Newton\n set Residual tolerance = 1e-3\n set Increment tolerance = 1e-3\n"
      << " set Maximum iterations = 30\nend\n"
      << "subsection Linear solver\n set Type = direct\nend\n";
    return s.str();
  }

  /// One cell with every node prescribed: uniaxial strain in x, 1e-4 per step (4 steps); every
  /// point's strain is the prescribed one to round-off.
  inline std::string one_element(unsigned int dimension)
  {
    std::ostringstream s;
    s << "set Dimension = " << dimension << "\nsubsection Mesh\n set Type = bar\n"
      << " set Length = 1\n set Width = 1\n set Thickness = 1\n set Coarse cell size = 1\nend\n"
      << "subsection Boundary conditions\n set Displacement = 0: xy" << (dimension == 3 ? "z" : "")
      << ": 0; 1: x: 0 0, 1 4e-4; 1: y" << (dimension == 3 ? "z" : "") << ": 0\nend\n"
      << "subsection Load stepping\n set Initial step = 0.25\n set Maximum step = 0.25\nend\n"
      << "subsection Linear solver\n set Type = direct\nend\n";
    return s.str();
  }

  /// Every committed quadrature-point stress of this rank, in cell order.
  template <int dim>
  std::vector<double> stresses(const fem::Solid<dim> &solid)
  {
    std::vector<double> all;
    solid.for_each_quadrature_point(
        [&](const dealii::Point<dim> &, const dealii::SymmetricTensor<2, dim> &,
            const dealii::SymmetricTensor<2, dim> &sigma)
        {
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = i; j < dim; ++j)
              all.push_back(sigma[i][j]);
        });
    return all;
  }

  /// The bit patterns of values (NaN, e.g. an energy that is not tracked, compares equal to
  /// itself there).
  inline std::vector<std::uint64_t> bits(const std::vector<std::vector<double>> &values)
  {
    std::vector<std::uint64_t> b;
    for (const auto &row : values)
      for (const double v : row)
      {
        std::uint64_t u;
        std::memcpy(&u, &v, sizeof u);
        b.push_back(u);
      }
    return b;
  }

  inline std::string read_file(const std::string &path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// The job @p bar with @p material restarted from the checkpoint of the run @p first ends
  /// as the uninterrupted run @p whole (of the job @p whole_job), bit for bit.
  inline void expect_restart_ends_as(const std::string &bar, const std::string &material,
                                     const fem::Parameters &first, const fem::Solid<2> &whole,
                                     const fem::Parameters &whole_job)
  {
    fem::Parameters second = job(bar, material, ".second");
    second.output.restart_from = first.output.directory + "/checkpoint";
    fem::Solid<2> continued(second, MPI_COMM_SELF, quiet());
    ASSERT_TRUE(continued.run().completed);
    EXPECT_EQ(stresses(continued), stresses(whole));
    EXPECT_EQ(bits(continued.point_internal_variables()), bits(whole.point_internal_variables()));
    EXPECT_TRUE(read_file(second.output.directory + "/curve.csv") ==
                read_file(whole_job.output.directory + "/curve.csv"));
  }
} // namespace fe2dem::coupling::testing
