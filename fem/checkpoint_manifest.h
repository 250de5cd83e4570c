// What a checkpoint is and how it is verified before anything reads it.
//
// A checkpoint directory holds deal.II's files of the forest and the data attached to its cells
// (mesh, mesh.info, mesh_fixed.data, mesh_variable.data), state.txt and, written last,
// manifest.txt: the job it belongs to (named values: dimension, degree, the Mesh parameters, the
// boundary conditions' ids and kinds, the material) and the size and CRC-32 (zlib) of every
// other file. A restart reads the manifest first, refuses a checkpoint of another job naming the
// value that differs, and a damaged one naming the file, before deal.II or p4est see it.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fe2dem::fem
{
  /// Named values that identify a job; a restart needs them all equal.
  using JobIdentity = std::vector<std::pair<std::string, std::string>>;

  /// Writes DIR/manifest.txt for the files now in DIR (call when every other file is complete).
  void write_checkpoint_manifest(const std::string &directory, const JobIdentity &job);

  /// Throws std::runtime_error naming the cause and the fix if DIR is not a complete, undamaged
  /// checkpoint of @p job.
  void verify_checkpoint(const std::string &directory, const JobIdentity &job);

  /// The verified checkpoint to restart from: DIR; or, where a kill during the swap of a new
  /// checkpoint for the old one left no DIR, DIR.tmp if it is complete (the newer), else DIR.old.
  /// Throws as verify_checkpoint() does, or naming a run killed during its first checkpoint.
  std::string resolve_checkpoint(const std::string &directory, const JobIdentity &job);
} // namespace fe2dem::fem
