#include "particles_csv.h"

#include "atomic_write.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fe2dem::dem::io
{
  namespace
  {
    std::vector<std::string> split(const std::string &line)
    {
      std::vector<std::string> out;
      std::stringstream s(line);
      std::string item;
      while (std::getline(s, item, ','))
      {
        const auto b = item.find_first_not_of(" \t\r");
        const auto e = item.find_last_not_of(" \t\r");
        out.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
      }
      return out;
    }
  } // namespace

  Particles read_particles_csv(const std::string &path, const std::vector<double> &densities)
  {
    std::ifstream in(path);
    if (!in)
      throw std::runtime_error("particle file '" + path + "' cannot be opened");
    std::string line;
    if (!std::getline(in, line))
      throw std::runtime_error("particle file '" + path + "' is empty");
    const auto header = split(line);
    std::map<std::string, std::size_t> column;
    for (std::size_t c = 0; c < header.size(); ++c)
      column[header[c]] = c;
    for (const char *required : {"x", "y", "z", "radius"})
      if (!column.count(required))
        throw std::runtime_error("particle file '" + path + "': the header has no column '" +
                                 required +
                                 "' (needed: x, y, z, radius; optional: vx, vy, vz, "
                                 "wx, wy, wz)");
    const bool has_v = column.count("vx") && column.count("vy") && column.count("vz");
    const bool has_w = column.count("wx") && column.count("wy") && column.count("wz");
    const bool has_material = column.count("material") != 0;

    Particles P;
    std::size_t line_no = 1;
    while (std::getline(in, line))
    {
      ++line_no;
      if (line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      const auto f = split(line);
      auto value = [&](const char *name)
      {
        const std::size_t c = column.at(name);
        double v;
        try
        {
          std::size_t used = 0;
          v = c < f.size() ? std::stod(f[c], &used) : NAN;
          if (used != f[c].size())
            v = NAN;
        }
        catch (const std::exception &)
        {
          v = NAN;
        }
        if (!std::isfinite(v))
          throw std::runtime_error("particle file '" + path + "', line " + std::to_string(line_no) +
                                   ": column '" + name + "' is not a number");
        return v;
      };
      const Vec3 x(value("x"), value("y"), value("z"));
      const double a = value("radius");
      if (!(a > 0))
        throw std::runtime_error("particle file '" + path + "', line " + std::to_string(line_no) +
                                 ": radius must be > 0");
      const Vec3 v = has_v ? Vec3(value("vx"), value("vy"), value("vz")) : Vec3::Zero();
      const Vec3 w = has_w ? Vec3(value("wx"), value("wy"), value("wz")) : Vec3::Zero();
      const double m = has_material ? value("material") : 0.0;
      if (m < 0 || m >= double(densities.size()) || m != std::floor(m))
        throw std::runtime_error("particle file '" + path + "', line " + std::to_string(line_no) +
                                 ": material " + std::to_string(m) + " is not one of the " +
                                 std::to_string(densities.size()) +
                                 " materials of the scene (0-based; see Particles/Density)");
      P.add(x, a, densities[std::size_t(m)], v, w, std::uint8_t(m));
    }
    if (P.size() == 0)
      throw std::runtime_error("particle file '" + path + "' has no particles");
    return P;
  }

  void write_particles_csv(const std::string &path, const Particles &P)
  {
    write_stream_atomically(path,
                            [&](std::ostream &out)
                            {
                              out << "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,material\n"
                                  << std::setprecision(17);
                              for (std::size_t i = 0; i < P.size(); ++i)
                              {
                                out << i;
                                for (const Vec3 *v : {&P.position[i], &P.velocity[i], &P.spin[i]})
                                  out << ',' << (*v)[0] << ',' << (*v)[1] << ',' << (*v)[2];
                                out << ',' << P.radius[i] << ',' << int(P.material[i]) << '\n';
                              }
                            });
  }
} // namespace fe2dem::dem::io
