#pragma once
// A continued run appends to the CSV curve of the run it continues. A run killed after the
// state it is continued from wrote rows beyond it (or half a row), and a branch resumed from a
// state saved mid-run finds the rest of that run's rows: both are dropped first, so that the
// continued curve is the one an uninterrupted run writes.
#include <cstdint>
#include <string>

namespace fe2dem::dem::io
{
  /// Keeps the header and the complete rows whose integer column `column` (0-based; the step)
  /// is <= step, rewriting the file atomically if anything is dropped. A missing file is left.
  void drop_rows_after_step(const std::string &path, std::uint64_t step, std::size_t column);
} // namespace fe2dem::dem::io
