#include "vtu_writer.h"

#include "atomic_write.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <stdexcept>

namespace fe2dem::dem::io
{
  namespace
  {
    // The arrays are copied to the file as they lie in memory.
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                  "snapshots declare byte_order=\"LittleEndian\"");
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 array is its doubles in a row");

    /// One DataArray: how it is declared and the bytes of its block (owned by the caller).
    struct Array
    {
      const char *type, *name;
      int components;
      const char *data;
      std::uint64_t bytes;
    };

    template <class T>
    Array array(const char *type, const char *name, const std::vector<T> &v, int components = 1)
    {
      return {type, name, components, reinterpret_cast<const char *>(v.data()),
              v.size() * sizeof(T)};
    }
  } // namespace

  // Raw appended data rather than inline base64: the arrays go to the file as they lie in
  // memory, without an encoding pass and without base64's third more bytes; ParaView reads both.
  void write_particles_vtu(const std::string &path, const Particles &P,
                           const std::vector<std::uint32_t> &contacts)
  {
    const std::size_t n = P.size();
    std::vector<std::uint32_t> contact_count(n, 0); // the list may be shorter: none counted yet
    std::copy_n(contacts.begin(), std::min(n, contacts.size()), contact_count.begin());
    std::vector<std::int64_t> connectivity(n), offsets(n);
    std::iota(connectivity.begin(), connectivity.end(), 0);
    std::iota(offsets.begin(), offsets.end(), 1);
    const std::vector<std::uint8_t> types(n, 1); // VTK_VERTEX
    write_stream_atomically(
        path,
        [&](std::ostream &out)
        {
          // Each block is a UInt64 byte count and the bytes (VTK's file version 1.0 for UInt64
          // headers); `offset` counts from the '_'.
          std::vector<Array> blocks;
          std::uint64_t offset = 0;
          auto declare = [&](const Array &a)
          {
            out << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name
                << "\" NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\""
                << offset << "\"/>\n";
            offset += sizeof a.bytes + a.bytes;
            blocks.push_back(a);
          };
          out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                 "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
                 "<Piece NumberOfPoints=\""
              << n << "\" NumberOfCells=\"" << n << "\">\n<PointData Scalars=\"radius\">\n";
          declare(array("Float64", "radius", P.radius));
          declare(array("UInt32", "contacts", contact_count));
          declare(array("UInt8", "material", P.material));
          declare(array("Float64", "velocity", P.velocity, 3));
          declare(array("Float64", "spin", P.spin, 3));
          declare(array("Float64", "force", P.force, 3));
          out << "</PointData>\n<Points>\n";
          declare(array("Float64", "position", P.position, 3));
          out << "</Points>\n<Cells>\n";
          declare(array("Int64", "connectivity", connectivity));
          declare(array("Int64", "offsets", offsets));
          declare(array("UInt8", "types", types));
          out << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
          for (const Array &a : blocks)
          {
            out.write(reinterpret_cast<const char *>(&a.bytes), sizeof a.bytes);
            out.write(a.data, std::streamsize(a.bytes));
          }
          out << "\n</AppendedData>\n</VTKFile>\n";
        },
        std::ios::binary);
  }

  void PvdCollection::add(double time, const std::string &file)
  {
    entries_.emplace_back(time, file);
    write_stream_atomically(
        path_,
        [&](std::ostream &out)
        {
          out << std::setprecision(12)
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                 "<Collection>\n";
          for (const auto &[t, f] : entries_)
            out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
          out << "</Collection>\n</VTKFile>\n";
        });
  }
} // namespace fe2dem::dem::io
