#pragma once
// The complete dynamic state of a System in one HDF5 file, from which a run continues
// bit-identically. Written atomically (temporary file + rename): a crash never leaves a
// half-written state under the final name.
#include "../system.h"

#include <string>

namespace fe2dem::dem::io
{
  void save_state(const std::string &path, const SystemState &state);

  /// Throws std::runtime_error naming the file and what is wrong (missing, corrupt, other format).
  SystemState load_state(const std::string &path);

  class Hdf5File;
  /// The same, in (from) an open file, e.g. one in memory or one that also holds other data.
  void write_state(Hdf5File &file, const SystemState &state);
  SystemState read_state(const Hdf5File &file);
} // namespace fe2dem::dem::io
