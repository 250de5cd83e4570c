#pragma once
// A minimal RAII layer over the HDF5 C API: one file, named datasets of doubles or unsigned
// integers (flat, with a row width) and scalar attributes. Errors throw with the file and the
// object named, instead of HDF5 printing its stack. A file may also live in memory (HDF5's core
// driver), so that a byte buffer (e.g. an MPI message) carries exactly the file format.
#include <cstdint>
#include <string>
#include <vector>

namespace fe2dem::dem::io
{
  class Hdf5File
  {
  public:
    enum class Mode
    {
      read,
      create
    };
    Hdf5File(const std::string &path, Mode mode);
    /// A new, empty file in memory; image() returns its bytes.
    static Hdf5File in_memory();
    /// Opens (read only) a file image made by image(); throws if the bytes are not an HDF5 file.
    explicit Hdf5File(const std::vector<char> &image);
    ~Hdf5File();
    Hdf5File(const Hdf5File &) = delete;
    Hdf5File &operator=(const Hdf5File &) = delete;

    void create_group(const std::string &name);
    bool exists(const std::string &name) const;

    /// data.size() must be a multiple of width; stored as (size/width) x width.
    void write(const std::string &name, const std::vector<double> &data, std::size_t width = 1);
    void write(const std::string &name, const std::vector<std::uint64_t> &data,
               std::size_t width = 1);
    std::vector<double> read_doubles(const std::string &name) const;
    std::vector<std::uint64_t> read_uints(const std::string &name) const;
    /// read_doubles and read_attribute for the numbers a run continues from: a NaN or an
    /// infinity (a damaged file) is refused naming the file, the object and the entry.
    std::vector<double> read_finite_doubles(const std::string &name) const;
    double read_finite_attribute(const std::string &name) const;

    /// Attributes of the root, or of a group or dataset: name = "object/attribute".
    void write_attribute(const std::string &name, double value);
    double read_attribute(const std::string &name) const;
    void write_attribute(const std::string &name, const std::string &value);
    std::string read_string_attribute(const std::string &name) const;
    bool has_attribute(const std::string &name) const;

    /// The file's bytes as they would be on disk (flushes first).
    std::vector<char> image() const;

    const std::string &path() const { return path_; }

    Hdf5File(Hdf5File &&other) noexcept;

  private:
    Hdf5File() = default;
    std::string path_;
    long long id_ = -1;
  };
} // namespace fe2dem::dem::io
