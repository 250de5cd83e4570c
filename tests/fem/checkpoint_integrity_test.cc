// A restart trusts no checkpoint it has not verified: a damaged file (one byte flipped, cut
// short, missing) or a checkpoint of another job is refused, naming the file or the value, before
// deal.II reads anything; a checkpoint left by a kill during its swap is found and continues.
#include "fem/solid.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace fe2dem::fem;
using fe2dem::fem::testing::notched_bar_with_healing;
namespace fs = std::filesystem;

namespace
{
  // A run to t = 0.4 whose checkpoint the tests damage (each a copy of it).
  std::string checkpoint_of_a_short_run(const std::string &suffix)
  {
    auto first = fe2dem::fem::testing::job(notched_bar_with_healing(), suffix);
    first.stepping.end_time = 0.4;
    Solid<2> solid(first, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    EXPECT_TRUE(solid.run().completed);
    return first.output.directory + "/checkpoint";
  }

  // The message of the refused restart from @p checkpoint, empty if it was accepted.
  std::string refusal(const std::string &checkpoint, const std::string &job_text,
                      const std::string &suffix)
  {
    auto job = fe2dem::fem::testing::job(job_text, suffix);
    job.output.restart_from = checkpoint;
    try
    {
      Solid<2> solid(job, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    }
    catch (const std::runtime_error &e)
    {
      return e.what();
    }
    return "";
  }

  void flip_byte(const fs::path &file, const std::uintmax_t at)
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(std::streamoff(at));
    char c = 0;
    f.get(c);
    f.seekp(std::streamoff(at));
    f.put(char(c ^ 0x20));
  }
} // namespace

TEST(CheckpointIntegrity, AFlippedByteInAnyFileIsRefusedNamingTheFile)
{
  const std::string original = checkpoint_of_a_short_run(".original");
  std::vector<fs::path> files;
  for (const auto &entry : fs::directory_iterator(original))
    files.push_back(entry.path().filename());
  ASSERT_GE(files.size(), 5u) << "mesh, mesh.info, mesh_fixed.data, state.txt, manifest.txt";
  unsigned int n = 0;
  for (const auto &name : files)
    for (const double where : {0.0, 0.5, 1.0})
    {
      const std::string copy = original + ".copy" + std::to_string(n++);
      fs::remove_all(copy);
      fs::copy(original, copy);
      const std::uintmax_t size = fs::file_size(fs::path(copy) / name);
      ASSERT_GT(size, 0u) << name;
      flip_byte(fs::path(copy) / name, std::uintmax_t(where * double(size - 1)));
      const std::string message = refusal(copy, notched_bar_with_healing(), ".restart");
      EXPECT_NE(message.find(name.string()), std::string::npos)
          << name << " at " << where << ": " << message;
      EXPECT_NE(message.find("damaged"), std::string::npos) << message;
      fs::remove_all(copy);
    }
  EXPECT_EQ(refusal(original, notched_bar_with_healing(), ".intact"), "");
}

TEST(CheckpointIntegrity, ATruncatedOrMissingFileIsRefusedNamingTheFile)
{
  const std::string original = checkpoint_of_a_short_run(".original");
  const std::string cut = original + ".cut";
  fs::remove_all(cut);
  fs::copy(original, cut);
  fs::resize_file(fs::path(cut) / "mesh_fixed.data", fs::file_size(fs::path(cut) / "mesh_fixed.data") / 2);
  std::string message = refusal(cut, notched_bar_with_healing(), ".cut");
  EXPECT_NE(message.find("mesh_fixed.data' is damaged"), std::string::npos) << message;

  const std::string missing = original + ".missing";
  fs::remove_all(missing);
  fs::copy(original, missing);
  fs::remove(fs::path(missing) / "state.txt");
  message = refusal(missing, notched_bar_with_healing(), ".missing");
  EXPECT_NE(message.find("state.txt' is missing"), std::string::npos) << message;

  fs::remove(fs::path(missing) / "manifest.txt");
  message = refusal(missing, notched_bar_with_healing(), ".no_manifest");
  EXPECT_NE(message.find("not a complete checkpoint"), std::string::npos) << message;
}

TEST(CheckpointIntegrity, ACheckpointOfAnotherJobIsRefusedNamingTheValue)
{
  const std::string checkpoint = checkpoint_of_a_short_run(".original");
  std::string other_mesh = notched_bar_with_healing();
  other_mesh.replace(other_mesh.find("set Coarse cell size = 0.1"), 26,
                     "set Coarse cell size = 0.05");
  std::string message = refusal(checkpoint, other_mesh, ".other_mesh");
  EXPECT_NE(message.find("belongs to another job: Mesh/Coarse cell size is 0.10000000000000001 "
                         "there and 0.050000000000000003 here"),
            std::string::npos)
      << message;

  std::string other_material = notched_bar_with_healing();
  other_material.replace(other_material.find("set Model = damage"), 18, "set Model = elastic");
  message = refusal(checkpoint, other_material, ".other_material");
  EXPECT_NE(message.find("Material/Model is damage there and elastic here"), std::string::npos)
      << message;

  std::string other_boundary = notched_bar_with_healing();
  other_boundary.replace(other_boundary.find("0: xy: 0"), 8, "0: x: 0");
  message = refusal(checkpoint, other_boundary, ".other_boundary");
  EXPECT_NE(message.find("Boundary conditions is"), std::string::npos) << message;
}

TEST(CheckpointIntegrity, AKillDuringTheSwapLeavesACheckpointTheRestartFinds)
{
  // The swap renames checkpoint to checkpoint.old, then checkpoint.tmp to checkpoint. Killed
  // between the two, a run leaves no checkpoint: the restart takes the complete .tmp (newer),
  // or .old where .tmp is incomplete (no manifest yet), and continues exactly.
  const std::string checkpoint = checkpoint_of_a_short_run(".first");
  auto whole = fe2dem::fem::testing::job(notched_bar_with_healing(), ".whole");
  Solid<2> reference(whole, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
  ASSERT_TRUE(reference.run().completed);

  for (const bool tmp_complete : {true, false})
  {
    const std::string killed = checkpoint + (tmp_complete ? ".k1" : ".k2");
    fs::remove_all(killed + ".old");
    fs::remove_all(killed + ".tmp");
    fs::copy(checkpoint, killed + ".old");
    fs::copy(checkpoint, killed + ".tmp");
    if (!tmp_complete)
      fs::remove(fs::path(killed + ".tmp") / "manifest.txt");
    auto job = fe2dem::fem::testing::job(notched_bar_with_healing(),
                                         tmp_complete ? ".from_tmp" : ".from_old");
    job.output.restart_from = killed;
    Solid<2> continued(job, MPI_COMM_WORLD, fe2dem::fem::testing::quiet());
    EXPECT_EQ(continued.time(), 0.4);
    ASSERT_TRUE(continued.run().completed);
    EXPECT_EQ(continued.boundary_results()[1].force, reference.boundary_results()[1].force);
  }
}
