#include "point_list.h"

#include <sstream>
#include <stdexcept>

namespace fe2dem::fem
{
  std::vector<std::vector<double>> parse_point_list(const std::string &text,
                                                    const unsigned int count,
                                                    const unsigned int dim, const std::string &what)
  {
    std::string syntax;
    for (unsigned int p = 1; p <= count; ++p)
    {
      const std::string n = std::to_string(p);
      syntax += (p > 1 ? "; x" : "x") + n + ", y" + n + (dim == 3 ? ", z" + n : "");
    }
    const std::string error = what + ": '" + text + "' should read '" + syntax + "'";
    std::vector<std::vector<double>> points;
    std::stringstream entries(text);
    for (std::string entry; std::getline(entries, entry, ';');)
    {
      std::vector<double> point;
      std::stringstream coordinates(entry);
      for (std::string c; std::getline(coordinates, c, ',');)
      {
        std::size_t end = 0;
        try
        {
          point.push_back(std::stod(c, &end));
        }
        catch (const std::exception &)
        {
          throw std::runtime_error(error);
        }
        if (c.find_first_not_of(" \t", end) != std::string::npos)
          throw std::runtime_error(error);
      }
      if (point.size() != dim)
        throw std::runtime_error(error);
      points.push_back(point);
    }
    if (points.size() != count)
      throw std::runtime_error(error);
    return points;
  }
} // namespace fe2dem::fem
