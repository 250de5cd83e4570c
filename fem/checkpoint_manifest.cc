#include "checkpoint_manifest.h"

#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fe2dem::fem
{
  namespace fs = std::filesystem;

  namespace
  {
    const std::string manifest_name = "manifest.txt";
    // 2: the FE² points' adaptive state and the damage law's healed phase joined the states
    const std::string format_line = "fe2dem checkpoint 2";

    struct FileRecord
    {
      std::string name;
      std::uintmax_t size = 0;
      unsigned long crc = 0;
    };

    unsigned long crc_of(const fs::path &path)
    {
      std::ifstream in(path, std::ios::binary);
      std::vector<char> buffer(1 << 20);
      unsigned long crc = crc32(0L, Z_NULL, 0);
      while (in)
      {
        in.read(buffer.data(), std::streamsize(buffer.size()));
        crc = crc32(crc, reinterpret_cast<const Bytef *>(buffer.data()), uInt(in.gcount()));
      }
      return crc;
    }

    unsigned long crc_of_text(const std::string &text)
    {
      return crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef *>(text.data()),
                   uInt(text.size()));
    }

    std::string restart_fix()
    {
      return "; restart from an intact checkpoint of this job (an earlier OUTPUT/checkpoint), or "
             "run without Output/Restart from";
    }
  } // namespace

  void write_checkpoint_manifest(const std::string &directory, const JobIdentity &job)
  {
    std::vector<FileRecord> files;
    for (const auto &entry : fs::directory_iterator(directory))
      if (entry.is_regular_file() && entry.path().filename() != manifest_name)
        files.push_back({entry.path().filename().string(), entry.file_size(), crc_of(entry)});
    std::sort(files.begin(), files.end(),
              [](const FileRecord &a, const FileRecord &b) { return a.name < b.name; });

    std::ostringstream text;
    text << format_line << '\n';
    for (const auto &[key, value] : job)
      text << "job " << key << " = " << value << '\n';
    for (const auto &f : files)
      text << "file " << f.name << ' ' << f.size << ' ' << std::hex << f.crc << std::dec << '\n';
    std::ofstream out(directory + "/" + manifest_name);
    out << text.str() << "manifest " << std::hex << crc_of_text(text.str()) << '\n';
    out.close();
    if (!out)
      throw std::runtime_error("cannot write the checkpoint manifest in '" + directory + "'");
  }

  void verify_checkpoint(const std::string &directory, const JobIdentity &job)
  {
    std::ifstream in(directory + "/" + manifest_name);
    if (!in)
      throw std::runtime_error(
          "Output/Restart from: '" + directory +
          "' is not a complete checkpoint (no manifest.txt, which a checkpoint writes last)" +
          restart_fix());
    // The manifest's last line is the CRC of the lines before it.
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    std::string text;
    for (std::size_t i = 0; i + 1 < lines.size(); ++i)
      text += lines[i] + '\n';
    std::ostringstream seal;
    seal << "manifest " << std::hex << crc_of_text(text);
    if (lines.size() < 2 || lines.back() != seal.str())
      throw std::runtime_error("Output/Restart from: '" + directory +
                               "/manifest.txt' is damaged (its CRC-32 differs from the one "
                               "written)" +
                               restart_fix());
    if (lines.front() != format_line)
      throw std::runtime_error("Output/Restart from: '" + directory +
                               "/manifest.txt' is not a checkpoint manifest of this version" +
                               restart_fix());
    lines.pop_back();
    JobIdentity written;
    std::vector<FileRecord> files;
    for (std::size_t i = 1; i < lines.size(); ++i)
    {
      const std::string &line = lines[i];
      std::istringstream fields(line);
      std::string kind;
      fields >> kind;
      if (kind == "job")
      {
        const auto equals = line.find(" = ");
        if (equals == std::string::npos)
          throw std::runtime_error("Output/Restart from: '" + directory +
                                   "/manifest.txt' is damaged" + restart_fix());
        written.emplace_back(line.substr(4, equals - 4), line.substr(equals + 3));
      }
      else if (kind == "file")
      {
        FileRecord f;
        fields >> f.name >> f.size >> std::hex >> f.crc;
        if (!fields)
          throw std::runtime_error("Output/Restart from: '" + directory +
                                   "/manifest.txt' is damaged" + restart_fix());
        files.push_back(f);
      }
      else
        throw std::runtime_error("Output/Restart from: '" + directory +
                                 "/manifest.txt' is damaged" + restart_fix());
    }

    for (const auto &[key, value] : job)
    {
      const auto it = std::find_if(written.begin(), written.end(),
                                   [&](const auto &w) { return w.first == key; });
      const std::string there = it == written.end() ? "(absent)" : it->second;
      if (there != value)
        throw std::runtime_error("Output/Restart from: the checkpoint '" + directory +
                                 "' belongs to another job: " + key + " is " + there +
                                 " there and " + value +
                                 " here; restart with the parameters of the run that wrote "
                                 "it, or run without Output/Restart from");
    }
    if (files.empty())
      throw std::runtime_error("Output/Restart from: '" + directory +
                               "/manifest.txt' lists no files" + restart_fix());
    for (const auto &f : files)
    {
      const fs::path path = fs::path(directory) / f.name;
      std::error_code error;
      const auto size = fs::file_size(path, error);
      if (error)
        throw std::runtime_error("Output/Restart from: the checkpoint file '" + path.string() +
                                 "' is missing" + restart_fix());
      if (size != f.size)
        throw std::runtime_error("Output/Restart from: the checkpoint file '" + path.string() +
                                 "' is damaged (" + std::to_string(size) + " bytes, " +
                                 std::to_string(f.size) + " written)" + restart_fix());
      if (crc_of(path) != f.crc)
        throw std::runtime_error("Output/Restart from: the checkpoint file '" + path.string() +
                                 "' is damaged (its CRC-32 differs from the one written)" +
                                 restart_fix());
    }
  }

  std::string resolve_checkpoint(const std::string &directory, const JobIdentity &job)
  {
    if (!fs::exists(directory))
      for (const std::string &candidate : {directory + ".tmp", directory + ".old"})
        if (fs::exists(candidate + "/" + manifest_name))
        {
          try
          {
            verify_checkpoint(candidate, job);
            return candidate;
          }
          catch (const std::runtime_error &)
          {
          }
        }
    // A run killed while writing its first checkpoint leaves only DIR.tmp, without a manifest.
    if (!fs::exists(directory) && !fs::exists(directory + ".old") &&
        fs::exists(directory + ".tmp") && !fs::exists(directory + ".tmp/" + manifest_name))
      throw std::runtime_error("Output/Restart from: '" + directory +
                               ".tmp' is the incomplete first checkpoint of a run killed while "
                               "writing it, and there is no earlier one; nothing to restart "
                               "from: run without Output/Restart from");
    if (!fs::exists(directory))
      throw std::runtime_error("Output/Restart from: no checkpoint in '" + directory +
                               "' (expected the directory OUTPUT/checkpoint written by an "
                               "earlier run)");
    verify_checkpoint(directory, job);
    return directory;
  }
} // namespace fe2dem::fem
