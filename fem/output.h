#pragma once
// Output records of a macro run: the PVD time series of the VTU fields and the force-displacement
// curve (CSV). Both are kept in memory (so a checkpoint can store them and a restart continues
// them exactly) and rewritten whole, atomically, by rank 0 after every step.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace fe2dem::fem
{
  /// Writes @p content to @p path through a temporary file and a rename.
  void write_file_atomically(const std::string &path, const std::string &content);

  class PvdLog
  {
  public:
    void add(double time, const std::string &pvtu_file) { entries.emplace_back(time, pvtu_file); }
    void write(const std::string &path) const;
    void save(std::ostream &out) const;
    void load(std::istream &in);

  private:
    std::vector<std::pair<double, std::string>> entries;
  };

  class CurveLog
  {
  public:
    void set_header(const std::vector<std::string> &columns) { header = columns; }
    void add(const std::vector<double> &row) { rows.push_back(row); }
    void write(const std::string &path) const;
    const std::vector<std::vector<double>> &get_rows() const { return rows; }
    void save(std::ostream &out) const;
    void load(std::istream &in);

  private:
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
  };
} // namespace fe2dem::fem
