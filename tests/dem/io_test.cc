// Particle tables and snapshots: what is written is read back, malformed input is refused with
// the file, line and column named.
#include "dem/io/particles_csv.h"
#include "dem/io/vtu_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace fe2dem::dem;

namespace
{
  std::string write_file(const std::string &name, const std::string &text)
  {
    const std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path) << text;
    return path;
  }

  std::string error_of(const std::string &path)
  {
    try
    {
      io::read_particles_csv(path, {2000});
    }
    catch (const std::exception &e)
    {
      return e.what();
    }
    return "";
  }
} // namespace

TEST(ParticleCsv, WrittenTableIsReadBackExactly)
{
  Particles P;
  P.add(Vec3(1e-5, 2e-5, 3.25e-5), 5.1e-6, 2000, Vec3(0.1, -0.2, 0.3), Vec3(1, 2, 3));
  P.add(Vec3(-1e-5, 0, 1.0 / 3.0), 4.9e-6, 2000);
  const std::string path = testing::TempDir() + "/particles_roundtrip.csv";
  io::write_particles_csv(path, P);
  const Particles Q = io::read_particles_csv(path, {2000});
  ASSERT_EQ(Q.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
  {
    EXPECT_EQ(Q.position[i], P.position[i]);
    EXPECT_EQ(Q.velocity[i], P.velocity[i]);
    EXPECT_EQ(Q.spin[i], P.spin[i]);
    EXPECT_EQ(Q.radius[i], P.radius[i]);
    EXPECT_EQ(Q.mass[i], P.mass[i]);
  }
  std::remove(path.c_str());
}

TEST(ParticleCsv, ColumnsAreFoundByNameAndVelocitiesAreOptional)
{
  const std::string path = write_file("reordered.csv", "radius, z, y, x\n1e-6, 3, 2, 1\n");
  const Particles P = io::read_particles_csv(path, {1000});
  ASSERT_EQ(P.size(), 1u);
  EXPECT_EQ(P.position[0], Vec3(1, 2, 3));
  EXPECT_EQ(P.velocity[0], Vec3::Zero());
  EXPECT_DOUBLE_EQ(P.mass[0], 1000 * 4.0 / 3.0 * M_PI * 1e-18);
}

TEST(ParticleCsv, MalformedInputNamesFileLineAndColumn)
{
  EXPECT_NE(error_of(write_file("no_radius.csv", "x,y,z\n1,2,3\n")).find("'radius'"),
            std::string::npos);
  const std::string bad =
      error_of(write_file("bad_number.csv", "x,y,z,radius\n1,2,3,1e-6\n1,2,oops,1e-6\n"));
  EXPECT_NE(bad.find("line 3"), std::string::npos) << bad;
  EXPECT_NE(bad.find("'z'"), std::string::npos) << bad;
  EXPECT_NE(
      error_of(write_file("negative.csv", "x,y,z,radius\n1,2,3,-1\n")).find("radius must be > 0"),
      std::string::npos);
  EXPECT_NE(error_of(write_file("empty.csv", "x,y,z,radius\n")).find("no particles"),
            std::string::npos);
  EXPECT_NE(error_of(testing::TempDir() + "/missing.csv").find("cannot be opened"),
            std::string::npos);
}

TEST(Vtu, SnapshotListsEveryParticleWithItsFields)
{
  Particles P;
  for (int i = 0; i < 3; ++i)
    P.add(Vec3(i, 0, 0), 0.5, 1000, Vec3(0, i, 0));
  const std::string path = testing::TempDir() + "/snapshot.vtu";
  io::write_particles_vtu(path, P, {1, 2, 1});
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string vtu = text.str();
  EXPECT_NE(vtu.find("NumberOfPoints=\"3\""), std::string::npos);
  for (const char *field : {"radius", "velocity", "spin", "force", "contacts"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + field + "\""), std::string::npos) << field;
  EXPECT_NE(vtu.find("0 2 0\n"), std::string::npos) << "velocity of particle 2";
  io::PvdCollection pvd(testing::TempDir() + "/snapshots.pvd");
  pvd.add(0.5, "snapshot.vtu");
  std::ifstream pvd_in(testing::TempDir() + "/snapshots.pvd");
  std::stringstream pvd_text;
  pvd_text << pvd_in.rdbuf();
  EXPECT_NE(pvd_text.str().find("timestep=\"0.5\" part=\"0\" file=\"snapshot.vtu\""),
            std::string::npos);
}

TEST(ParticleCsv, MaterialColumnPicksEachParticlesDensity)
{
  const std::string path =
      write_file("materials.csv", "x,y,z,radius,material\n0,0,0,1e-6,1\n1,0,0,1e-6,0\n");
  const Particles P = io::read_particles_csv(path, {1000, 3000});
  ASSERT_EQ(P.size(), 2u);
  EXPECT_EQ(P.material[0], 1);
  EXPECT_DOUBLE_EQ(P.mass[0], 3 * P.mass[1]);
  const std::string bad = error_of(
      write_file("material_range.csv", "x,y,z,radius,material\n0,0,0,1e-6,0\n1,0,0,1e-6,2\n"));
  EXPECT_NE(bad.find("line 3"), std::string::npos) << bad;
  EXPECT_NE(bad.find("material"), std::string::npos) << bad;
}
