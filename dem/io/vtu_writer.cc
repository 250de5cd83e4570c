#include "vtu_writer.h"

#include "atomic_write.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace fe2dem::dem::io
{
  namespace
  {
    void write_vectors(std::ostream &out, const char *name, const std::vector<Vec3> &v)
    {
      out << "<DataArray type=\"Float64\" Name=\"" << name
          << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const Vec3 &x : v)
        out << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
      out << "</DataArray>\n";
    }
  } // namespace

  void write_particles_vtu(const std::string &path, const Particles &P,
                           const std::vector<std::uint32_t> &contacts)
  {
    write_atomically(
        path,
        [&](const std::string &tmp)
        {
          std::ofstream out(tmp);
          if (!out)
            throw std::runtime_error("cannot write '" + tmp + "'");
          const std::size_t n = P.size();
          out << std::setprecision(10)
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
                 "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
              << n << "\" NumberOfCells=\"" << n << "\">\n<PointData Scalars=\"radius\">\n";
          out << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
          for (double a : P.radius)
            out << a << '\n';
          out << "</DataArray>\n<DataArray type=\"UInt32\" Name=\"contacts\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            out << (i < contacts.size() ? contacts[i] : 0) << '\n';
          out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"material\" format=\"ascii\">\n";
          for (std::uint8_t m : P.material)
            out << int(m) << '\n';
          out << "</DataArray>\n";
          write_vectors(out, "velocity", P.velocity);
          write_vectors(out, "spin", P.spin);
          write_vectors(out, "force", P.force);
          out << "</PointData>\n<Points>\n";
          write_vectors(out, "position", P.position);
          out << "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" "
                 "format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            out << i << '\n';
          out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            out << i + 1 << '\n';
          out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
          for (std::size_t i = 0; i < n; ++i)
            out << "1\n"; // VTK_VERTEX
          out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
        });
  }

  void PvdCollection::add(double time, const std::string &file)
  {
    entries_.emplace_back(time, file);
    write_atomically(
        path_,
        [&](const std::string &tmp)
        {
          std::ofstream out(tmp);
          if (!out)
            throw std::runtime_error("cannot write '" + tmp + "'");
          out << std::setprecision(12)
              << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                 "<Collection>\n";
          for (const auto &[t, f] : entries_)
            out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
          out << "</Collection>\n</VTKFile>\n";
        });
  }
} // namespace fe2dem::dem::io
