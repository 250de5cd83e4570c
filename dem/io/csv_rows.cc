#include "csv_rows.h"

#include "atomic_write.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace fe2dem::dem::io
{
  void drop_rows_after_step(const std::string &path, std::uint64_t step, std::size_t column)
  {
    std::ifstream in(path);
    if (!in)
      return;
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::string kept;
    for (std::size_t pos = 0, end; (end = text.find('\n', pos)) != std::string::npos; pos = end + 1)
    {
      const std::string row = text.substr(pos, end + 1 - pos);
      std::size_t field = 0; // where column `column` starts
      for (std::size_t c = 0; c < column && field != std::string::npos; ++c)
      {
        const std::size_t comma = row.find(',', field);
        field = comma == std::string::npos ? comma : comma + 1;
      }
      if (pos > 0 &&
          (field == std::string::npos || std::strtoull(row.c_str() + field, nullptr, 10) > step))
        break;
      kept += row;
    }
    if (kept.size() != text.size())
      write_stream_atomically(path, [&](std::ostream &out) { out << kept; });
  }
} // namespace fe2dem::dem::io
