// Bad input to the RVE material: each is refused with an error that names the parameter or the
// file, before any step runs.
#include "helpers.h"

#include <gtest/gtest.h>

using namespace fe2dem;
using namespace fe2dem::coupling::testing;

namespace
{
  /// The message of constructing the job's Solid (parsing included), or empty.
  std::string error_of(const std::string &material)
  {
    try
    {
      fem::Solid<2> solid(job(pulled_bar(), material), MPI_COMM_SELF, quiet());
    }
    catch (const std::exception &e)
    {
      return e.what();
    }
    return {};
  }

  std::string from_files(const std::string &files, const std::string &extra = "")
  {
    return rve_material("  subsection Sample\n   set Source = file\n   set Files = " + files +
                        "\n  end\n" + extra);
  }
} // namespace

TEST(RveBadInput, ASampleFileThatIsNotAMaterialPointIsNamed)
{
  const std::string file = std::string(FE2DEM_SOURCE_DIR) + "/tests/apps/not_a_state.bin";
  const std::string e = error_of(from_files(file));
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("prepared periodic material point"), std::string::npos) << e;
}

TEST(RveBadInput, AMissingSampleFileIsNamed)
{
  const std::string e = error_of(from_files("/nonexistent/sample.h5"));
  EXPECT_NE(e.find("/nonexistent/sample.h5"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

TEST(RveBadInput, ASampleWhoseContactLawTheSectionContradictsIsRefused)
{
  // prepare the sample (cached), then use its file with another k1
  {
    fem::Solid<2> solid(job(pulled_bar(), rve_material(), ".prepare"), MPI_COMM_SELF, quiet());
  }
  std::string file;
  for (const auto &f : std::filesystem::directory_iterator(sample_cache()))
    if (f.path().filename().string().rfind("n64_seed1_", 0) == 0)
      file = f.path().string();
  ASSERT_FALSE(file.empty());
  EXPECT_EQ(error_of(from_files(file)), "") << "the same law is accepted";
  const std::string e =
      error_of(from_files(file, "  subsection Contact\n   set k1 = 1e6\n  end\n"));
  EXPECT_NE(e.find(file), std::string::npos) << e;
  EXPECT_NE(e.find("contradicts"), std::string::npos) << e;
  EXPECT_NE(e.find("Contact/k1 = 1000000"), std::string::npos) << e;
}

TEST(RveBadInput, ZeroStepsPerIncrementIsRefused)
{
  const std::string e = error_of(rve_material("", 64, 0));
  EXPECT_NE(e.find("Material/RVE/Steps per increment"), std::string::npos) << e;
}

TEST(RveBadInput, AnUnknownTangentIsRefused)
{
  const std::string e = error_of(rve_material("  set Tangent = magic\n"));
  EXPECT_NE(e.find("magic"), std::string::npos) << e;
  EXPECT_NE(e.find("contact network|perturbation|consistent|elastic"), std::string::npos) << e;
}

TEST(RveBadInput, ASecantUpdateOfTheConsistentTangentIsRefused)
{
  const std::string e =
      error_of(rve_material("  set Tangent = consistent\n  set Secant update = true\n"));
  EXPECT_NE(e.find("Secant update = true with Tangent = consistent"), std::string::npos) << e;
  EXPECT_NE(e.find("set Secant update = false"), std::string::npos) << e;
}

TEST(RveBadInput, AnUnstableHealingAdhesionIsRefusedBeforeTheRun)
{
  const std::string e =
      error_of(rve_material("  subsection Healing\n   set Trigger = time\n   set Adhesion = 1e12\n"
                            "  end\n"));
  EXPECT_NE(e.find("Material/RVE/Healing/Adhesion"), std::string::npos) << e;
  EXPECT_NE(e.find("unstable"), std::string::npos) << e;
}

TEST(RveBadInput, SharingOrExtrapolationWithoutAdaptivityIsRefused)
{
  for (const std::string name : {"Sharing", "Extrapolate unloading"})
  {
    const std::string e =
        error_of(rve_material("  subsection Adaptivity\n   set " + name + " = true\n  end\n"));
    EXPECT_NE(e.find(name + " = true needs Material/RVE/Adaptivity/Enabled = true"),
              std::string::npos)
        << e;
  }
}
