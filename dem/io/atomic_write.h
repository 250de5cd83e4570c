#pragma once
// Files are written under a temporary name and renamed into place, so a crash or a full disk
// never leaves a truncated file under the final name.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace fe2dem::dem::io
{
  /// Calls write(tmp_path) and then renames tmp_path to path.
  template <class Write>
  void write_atomically(const std::string &path, Write &&write)
  {
    const std::string tmp = path + ".tmp";
    write(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
} // namespace fe2dem::dem::io
