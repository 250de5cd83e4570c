// Particle tables and snapshots: what is written is read back, malformed input is refused with
// the file, line and column named.
#include "dem/io/particles_csv.h"
#include "dem/io/vtu_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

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

// A write that fails on the way (here: the temporary file is /dev/full, every write ENOSPC)
// is refused before the rename: the old file stays whole and no temporary is left.
TEST(AtomicWrite, FailedStreamLeavesTheOldFileAndNoTemporary)
{
  if (!std::filesystem::exists("/dev/full"))
    GTEST_SKIP() << "no /dev/full on this system";
  Particles P;
  P.add(Vec3(1e-5, 2e-5, 3e-5), 5e-6, 2000);
  const std::string path = testing::TempDir() + "/particles_full_disk.csv";
  io::write_particles_csv(path, P);
  std::ifstream in(path);
  const std::string before((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(path + ".tmp");
  std::filesystem::create_symlink("/dev/full", path + ".tmp");
  P.add(Vec3(3e-5, 2e-5, 3e-5), 5e-6, 2000);
  try
  {
    io::write_particles_csv(path, P);
    FAIL() << "a write to a full disk must throw";
  }
  catch (const std::runtime_error &e)
  {
    EXPECT_NE(std::string(e.what()).find("a full disk?"), std::string::npos) << e.what();
  }
  std::ifstream again(path);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), {}), before);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(path + ".tmp")));
  std::filesystem::remove(path);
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

namespace
{
  /// A VTU's DataArray as read back here, independently of the writer: its attributes, the
  /// byte count of its raw block's header and its values (integers widened to int64).
  struct DecodedArray
  {
    std::string section, type;
    int components = 1;
    std::uint64_t header_bytes = 0;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
  };

  std::string read_bytes(const std::string &path)
  {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  }

  std::map<std::string, std::string> attributes(const std::string &tag)
  {
    std::map<std::string, std::string> a;
    const std::regex attribute("([A-Za-z_]+)=\"([^\"]*)\"");
    for (std::sregex_iterator m(tag.begin(), tag.end(), attribute), end; m != end; ++m)
      a[(*m)[1]] = (*m)[2];
    return a;
  }

  std::uint64_t little_endian(const std::string &bytes, std::size_t at, int width)
  {
    std::uint64_t v = 0;
    for (int k = width - 1; k >= 0; --k)
      v = (v << 8) | std::uint8_t(bytes.at(at + k));
    return v;
  }

  /// Reads a VTU with raw appended data: every DataArray by name, the VTKFile and Piece
  /// attributes, and what follows the last block.
  struct DecodedVtu
  {
    std::map<std::string, std::string> file, piece;
    std::map<std::string, DecodedArray> arrays;
    std::string tail;

    explicit DecodedVtu(const std::string &bytes)
    {
      const std::string start = "<AppendedData encoding=\"raw\">\n_";
      const std::size_t appended = bytes.find(start);
      if (appended == std::string::npos)
        throw std::runtime_error("no raw AppendedData");
      const std::size_t data = appended + start.size();
      const std::string xml = bytes.substr(0, appended);
      std::string section;
      std::size_t end_of_blocks = data;
      const std::regex tag("<(/?)([A-Za-z]+)([^>]*)>");
      for (std::sregex_iterator m(xml.begin(), xml.end(), tag), end; m != end; ++m)
      {
        const std::string name = (*m)[2];
        const bool closing = (*m)[1] == "/";
        if (name == "VTKFile" && !closing)
          file = attributes((*m)[3]);
        else if (name == "Piece" && !closing)
          piece = attributes((*m)[3]);
        else if (name == "PointData" || name == "Points" || name == "Cells")
          section = closing ? "" : name;
        else if (name == "DataArray")
        {
          auto a = attributes((*m)[3]);
          if (a["format"] != "appended")
            throw std::runtime_error(a["Name"] + " is not appended");
          DecodedArray &d = arrays[a["Name"]];
          d.section = section;
          d.type = a["type"];
          d.components = a.count("NumberOfComponents") ? std::stoi(a["NumberOfComponents"]) : 1;
          const std::size_t at = data + std::stoull(a["offset"]);
          d.header_bytes = little_endian(bytes, at, 8);
          const int width = d.type == "Float64" || d.type == "Int64" ? 8
                            : d.type == "UInt32"                     ? 4
                            : d.type == "UInt8"                      ? 1
                                                                     : 0;
          if (width == 0)
            throw std::runtime_error("unexpected type " + d.type);
          for (std::size_t b = 0; b < d.header_bytes; b += width)
          {
            const std::uint64_t v = little_endian(bytes, at + 8 + b, width);
            if (d.type == "Float64")
            {
              double x;
              std::memcpy(&x, &v, sizeof x);
              d.reals.push_back(x);
            }
            else
              d.integers.push_back(std::int64_t(v));
          }
          end_of_blocks = std::max<std::size_t>(end_of_blocks, at + 8 + d.header_bytes);
        }
      }
      tail = bytes.substr(end_of_blocks);
    }
  };
} // namespace

TEST(Vtu, SnapshotDecodesToEveryParticlesFieldsExactly)
{
  Particles P;
  P.add(Vec3(1.0 / 3.0, -2e-5, 7.25e-6), 5.1e-6, 2000, Vec3(0.1, -0.2, 0.3), Vec3(1e3, 0, -7), 1);
  P.add(Vec3(-1e-300, 0, M_PI), 4.9e-6, 2500, Vec3(0, 2, 0), Vec3(), 0);
  P.add(Vec3(1e10, -1.5, 2.0 / 3.0), 5.000000000000001e-6, 2000, Vec3(-1e-9, 1.0 / 7.0, 0),
        Vec3(4, 5, 6), 2);
  P.force = {Vec3(1e-7, 2e-7, 3e-7), Vec3(-1, 0, 1e-20), Vec3(0.1, 0.2, 0.3)};
  const std::string path = testing::TempDir() + "/snapshot.vtu";
  io::write_particles_vtu(path, P, {12, 3}); // a shorter list: the third has no contact counted
  const DecodedVtu vtu(read_bytes(path));

  EXPECT_EQ(vtu.file.at("type"), "UnstructuredGrid");
  EXPECT_EQ(vtu.file.at("byte_order"), "LittleEndian");
  EXPECT_EQ(vtu.file.at("header_type"), "UInt64");
  EXPECT_EQ(vtu.piece.at("NumberOfPoints"), "3");
  EXPECT_EQ(vtu.piece.at("NumberOfCells"), "3");
  EXPECT_EQ(vtu.tail, "\n</AppendedData>\n</VTKFile>\n");
  ASSERT_EQ(vtu.arrays.size(), 10u);

  auto check = [&](const std::string &name, const std::string &section, const std::string &type,
                   int components, int width) -> const DecodedArray &
  {
    const DecodedArray &a = vtu.arrays.at(name);
    EXPECT_EQ(a.section, section) << name;
    EXPECT_EQ(a.type, type) << name;
    EXPECT_EQ(a.components, components) << name;
    EXPECT_EQ(a.header_bytes, std::uint64_t(3 * components * width)) << name;
    return a;
  };
  auto check_vectors =
      [&](const std::string &name, const std::string &section, const std::vector<Vec3> &expected)
  {
    const DecodedArray &a = check(name, section, "Float64", 3, 8);
    ASSERT_EQ(a.reals.size(), 9u) << name;
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(a.reals[3 * i + k], expected[i][k]) << name << " of particle " << i;
  };
  check_vectors("position", "Points", P.position);
  check_vectors("velocity", "PointData", P.velocity);
  check_vectors("spin", "PointData", P.spin);
  check_vectors("force", "PointData", P.force);
  EXPECT_EQ(check("radius", "PointData", "Float64", 1, 8).reals, P.radius);
  EXPECT_EQ(check("contacts", "PointData", "UInt32", 1, 4).integers,
            std::vector<std::int64_t>({12, 3, 0}));
  EXPECT_EQ(check("material", "PointData", "UInt8", 1, 1).integers,
            std::vector<std::int64_t>({1, 0, 2}));
  EXPECT_EQ(check("connectivity", "Cells", "Int64", 1, 8).integers,
            std::vector<std::int64_t>({0, 1, 2}));
  EXPECT_EQ(check("offsets", "Cells", "Int64", 1, 8).integers,
            std::vector<std::int64_t>({1, 2, 3}));
  EXPECT_EQ(check("types", "Cells", "UInt8", 1, 1).integers,
            std::vector<std::int64_t>({1, 1, 1})); // VTK_VERTEX
  std::remove(path.c_str());
}

TEST(Vtu, CollectionListsSnapshotsWithTheirTimes)
{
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
