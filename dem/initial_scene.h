#pragma once
// What a scene must satisfy at its start, before any step: every particle inside its box and
// narrower than it, and (unless overlaps are allowed, e.g. for a dense packing from a file) no
// particle overlapping another or a wall. A violation would start the run with forces the user
// did not describe (a particle shot out of a wall) or a stress over the wrong volume.
#include "system.h"

namespace fe2dem::dem
{
  /// Throws std::invalid_argument naming the first offending particle (and partner), by how
  /// much, and the fix.
  void check_initial_scene(const System &system, bool allow_overlaps);
} // namespace fe2dem::dem
