#pragma once
// Files are written under a temporary name and renamed into place, so a kill, a crash or a full
// disk never leaves a truncated file under the final name: the old file stays until the new one
// is complete.
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fe2dem::dem::io
{
  /// Calls write(tmp_path) and then renames tmp_path to path; if write throws, the temporary
  /// file is removed and path left as it was.
  template <class Write>
  void write_atomically(const std::string &path, Write &&write)
  {
    const std::string tmp = path + ".tmp";
    try
    {
      write(tmp);
    }
    catch (...)
    {
      std::remove(tmp.c_str());
      throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }

  /// The same for a stream that write(std::ostream &) fills. A stream that failed on the way (a
  /// full disk, an I/O error) is refused before the rename.
  template <class Write>
  void write_stream_atomically(const std::string &path, Write &&write,
                               std::ios::openmode mode = std::ios::out)
  {
    write_atomically(path,
                     [&](const std::string &tmp)
                     {
                       std::ofstream out(tmp, mode);
                       if (!out)
                         throw std::runtime_error("cannot write '" + tmp +
                                                  "' (does the folder exist, is it writable?)");
                       write(out);
                       out.close();
                       if (!out)
                         throw std::runtime_error("writing '" + path +
                                                  "' failed (a full disk?); "
                                                  "the file is left as it was");
                     });
  }
} // namespace fe2dem::dem::io
