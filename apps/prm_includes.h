// `include` lines of .prm files, resolved relative to the file that contains them.
//
// deal.II's ParameterHandler opens an included file relative to the working directory, so an
// included file cannot include a neighbour of its own (examples/fe2/rve.prm includes
// ../curves/material.prm, wherever the job that includes it sits). The commands therefore
// expand the includes themselves, recursively, and keep where each line came from, so that
// deal.II's "Line <n> of file <...>" in an error names the real file and line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fe2dem::apps
{
  struct ExpandedPrm
  {
    std::string text;
    /// origins[k]: the file and line of line k + 1 of text
    std::vector<std::pair<std::string, unsigned int>> origins;
  };

  /// The text of @p file with every `include NAME` (or `INCLUDE`) line replaced by the text of
  /// NAME, found relative to the folder of the file that names it. Throws std::runtime_error
  /// naming the file and line of an include that cannot be opened, or that includes itself.
  ExpandedPrm expand_includes(const std::string &file);

  /// @p message with deal.II's "Line <n> of file <...>" pointing into the expanded text
  /// replaced by the original file and line.
  std::string locate(const ExpandedPrm &prm, const std::string &message);
} // namespace fe2dem::apps
