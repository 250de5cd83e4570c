#include "prm_includes.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fe2dem::apps
{
  namespace
  {
    namespace fs = std::filesystem;

    // NAME if @p line is an include line (a comment after '#' ignored), else "".
    std::string included_name(const std::string &line)
    {
      std::istringstream in(line.substr(0, line.find('#')));
      std::string word, name;
      in >> word;
      if (word != "include" && word != "INCLUDE")
        return "";
      std::getline(in >> std::ws, name);
      return name.substr(0, name.find_last_not_of(" \t\r") + 1);
    }

    void expand(const fs::path &file, const std::vector<fs::path> &including, ExpandedPrm &out)
    {
      std::ifstream in(file);
      if (!in)
        throw std::runtime_error("cannot open the parameter file '" + file.string() + "'");
      unsigned int number = 0;
      for (std::string line; std::getline(in, line);)
      {
        ++number;
        const std::string name = included_name(line);
        if (name.empty())
        {
          out.text += line + "\n";
          out.origins.emplace_back(file.string(), number);
          continue;
        }
        const fs::path target = (file.parent_path() / name).lexically_normal();
        const std::string where = file.string() + ", line " + std::to_string(number) + ": ";
        if (!fs::is_regular_file(target))
          throw std::runtime_error(where + "include '" + name + "': there is no file '" +
                                   target.string() +
                                   "' (included files are found relative to the file "
                                   "that includes them)");
        for (const fs::path &f : including)
          if (fs::equivalent(f, target))
            throw std::runtime_error(where + "include '" + name + "' includes itself");
        std::vector<fs::path> chain = including;
        chain.push_back(target);
        expand(target, chain, out);
      }
    }
  } // namespace

  ExpandedPrm expand_includes(const std::string &file)
  {
    ExpandedPrm out;
    const fs::path path(file);
    if (!fs::is_regular_file(path))
      throw std::runtime_error("cannot open the parameter file '" + file + "'");
    expand(path, {path}, out);
    return out;
  }

  std::string locate(const ExpandedPrm &prm, const std::string &message)
  {
    static const std::regex line(R"(Line <(\d+)> of file <[^>]*>)");
    std::string result;
    auto begin = message.cbegin();
    for (std::smatch m; std::regex_search(begin, message.cend(), m, line); begin = m[0].second)
    {
      result.append(begin, m[0].first);
      const std::size_t k = std::stoul(m[1].str());
      result += k >= 1 && k <= prm.origins.size()
                    ? "Line <" + std::to_string(prm.origins[k - 1].second) + "> of file <" +
                          prm.origins[k - 1].first + ">"
                    : m[0].str();
    }
    result.append(begin, message.cend());
    return result;
  }
} // namespace fe2dem::apps
