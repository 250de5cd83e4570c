#include "hdf5_file.h"

#include <hdf5.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fe2dem::dem::io
{
  namespace
  {
    [[noreturn]] void fail(const std::string &path, const std::string &what)
    {
      throw std::runtime_error("HDF5 file '" + path + "': " + what);
    }

    struct Silence
    {
      Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
    };
    const Silence silence;

    /// HDF5 identifies open files by name, also in memory: each memory file gets its own.
    std::string memory_name()
    {
      static std::atomic<unsigned long> count{0};
      return "fe2dem_memory_image_" + std::to_string(count++);
    }

    template <class T>
    void write_dataset(hid_t file, const std::string &path, const std::string &name,
                       const std::vector<T> &data, std::size_t width, hid_t type)
    {
      if (width == 0 || data.size() % width != 0)
        fail(path, "dataset '" + name + "' has a size that is not a multiple of its width");
      const hsize_t dims[2] = {data.size() / width, width};
      const hid_t space = H5Screate_simple(width == 1 ? 1 : 2, dims, nullptr);
      const hid_t set =
          H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      const herr_t ok =
          set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      if (set >= 0)
        H5Dclose(set);
      H5Sclose(space);
      if (ok < 0)
        fail(path, "cannot write dataset '" + name + "'");
    }

    template <class T>
    std::vector<T> read_dataset(hid_t file, const std::string &path, const std::string &name,
                                hid_t type)
    {
      const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
      if (set < 0)
        fail(path, "dataset '" + name + "' is missing (not a fe2dem file, or corrupt)");
      const hid_t space = H5Dget_space(set);
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      std::vector<T> data(n > 0 ? std::size_t(n) : 0);
      const herr_t ok = n == 0 ? 0 : H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      H5Sclose(space);
      H5Dclose(set);
      if (ok < 0 || n < 0)
        fail(path, "cannot read dataset '" + name + "' (corrupt file?)");
      return data;
    }
  } // namespace

  Hdf5File::Hdf5File(const std::string &path, Mode mode)
      : path_(path)
  {
    id_ = mode == Mode::read ? H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)
                             : H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0)
      fail(path, mode == Mode::read ? "cannot be opened (missing, or not an HDF5 file)"
                                    : "cannot be created (does the directory exist?)");
  }

  Hdf5File Hdf5File::in_memory()
  {
    Hdf5File f;
    f.path_ = "<memory buffer>";
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    // no backing store: the file never touches the disk
    H5Pset_fapl_core(fapl, 1 << 16, 0);
    f.id_ = H5Fcreate(memory_name().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (f.id_ < 0)
      fail(f.path_, "cannot be created in memory");
    return f;
  }

  Hdf5File::Hdf5File(const std::vector<char> &image)
      : path_("<memory buffer>")
  {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 16, 0);
    // HDF5 copies the bytes (no callbacks), so `image` may go away after opening
    const herr_t ok =
        image.empty() ? -1 : H5Pset_file_image(fapl, (void *)image.data(), image.size());
    if (ok >= 0)
      id_ = H5Fopen(memory_name().c_str(), H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
    if (id_ < 0)
      fail(path_, "is not an HDF5 file image (" + std::to_string(image.size()) +
                      " bytes: empty, truncated or foreign data)");
  }

  Hdf5File::Hdf5File(Hdf5File &&other) noexcept
      : path_(std::move(other.path_))
      , id_(other.id_)
  {
    other.id_ = -1;
  }

  std::vector<char> Hdf5File::image() const
  {
    const hid_t id = hid_t(id_);
    const ssize_t n = H5Fflush(id, H5F_SCOPE_LOCAL) < 0 ? -1 : H5Fget_file_image(id, nullptr, 0);
    std::vector<char> bytes(n > 0 ? std::size_t(n) : 0);
    if (n <= 0 || H5Fget_file_image(id, bytes.data(), bytes.size()) != n)
      fail(path_, "cannot make its file image");
    return bytes;
  }

  Hdf5File::~Hdf5File()
  {
    if (id_ >= 0)
      H5Fclose(hid_t(id_));
  }

  void Hdf5File::create_group(const std::string &name)
  {
    const hid_t g = H5Gcreate2(hid_t(id_), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
      fail(path_, "cannot create group '" + name + "'");
    H5Gclose(g);
  }

  bool Hdf5File::exists(const std::string &name) const
  {
    return H5Lexists(hid_t(id_), name.c_str(), H5P_DEFAULT) > 0;
  }

  void Hdf5File::write(const std::string &name, const std::vector<double> &data, std::size_t width)
  {
    write_dataset(hid_t(id_), path_, name, data, width, H5T_NATIVE_DOUBLE);
  }
  void Hdf5File::write(const std::string &name, const std::vector<std::uint64_t> &data,
                       std::size_t width)
  {
    write_dataset(hid_t(id_), path_, name, data, width, H5T_NATIVE_UINT64);
  }
  std::vector<double> Hdf5File::read_doubles(const std::string &name) const
  {
    return read_dataset<double>(hid_t(id_), path_, name, H5T_NATIVE_DOUBLE);
  }
  std::vector<std::uint64_t> Hdf5File::read_uints(const std::string &name) const
  {
    return read_dataset<std::uint64_t>(hid_t(id_), path_, name, H5T_NATIVE_UINT64);
  }

  namespace
  {
    /// "object/attribute" -> the object ("." for the root) and the attribute's own name.
    std::pair<std::string, std::string> attribute_location(const std::string &name)
    {
      const std::size_t slash = name.rfind('/');
      if (slash == std::string::npos)
        return {".", name};
      return {name.substr(0, slash), name.substr(slash + 1)};
    }
    hid_t create_attribute(hid_t file, const std::string &name, hid_t type, hid_t space)
    {
      const auto [object, attribute] = attribute_location(name);
      return H5Acreate_by_name(file, object.c_str(), attribute.c_str(), type, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    }
    hid_t open_attribute(hid_t file, const std::string &name)
    {
      const auto [object, attribute] = attribute_location(name);
      return H5Aopen_by_name(file, object.c_str(), attribute.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    }
  } // namespace

  void Hdf5File::write_attribute(const std::string &name, double value)
  {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = create_attribute(hid_t(id_), name, H5T_NATIVE_DOUBLE, space);
    const herr_t ok = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
    if (a >= 0)
      H5Aclose(a);
    H5Sclose(space);
    if (ok < 0)
      fail(path_, "cannot write attribute '" + name + "'");
  }

  double Hdf5File::read_attribute(const std::string &name) const
  {
    double value = 0;
    const hid_t a = open_attribute(hid_t(id_), name);
    if (a < 0)
      fail(path_, "attribute '" + name + "' is missing (not a fe2dem file, or corrupt)");
    const herr_t ok = H5Aread(a, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(a);
    if (ok < 0)
      fail(path_, "cannot read attribute '" + name + "'");
    return value;
  }

  void Hdf5File::write_attribute(const std::string &name, const std::string &value)
  {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = create_attribute(hid_t(id_), name, type, space);
    const herr_t ok = a < 0 ? -1 : H5Awrite(a, type, value.c_str());
    if (a >= 0)
      H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    if (ok < 0)
      fail(path_, "cannot write attribute '" + name + "'");
  }

  std::vector<double> Hdf5File::read_finite_doubles(const std::string &name) const
  {
    std::vector<double> v = read_doubles(name);
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]))
        throw std::runtime_error("'" + path_ + "': dataset '" + name + "' holds " +
                                 (std::isnan(v[k]) ? "NaN" : "an infinite value") + " at entry " +
                                 std::to_string(k) + " (a damaged file?); it cannot be used");
    return v;
  }

  double Hdf5File::read_finite_attribute(const std::string &name) const
  {
    const double v = read_attribute(name);
    if (!std::isfinite(v))
      throw std::runtime_error("'" + path_ + "': attribute '" + name +
                               "' is not a finite number (a damaged file?); it cannot be used");
    return v;
  }

  bool Hdf5File::has_attribute(const std::string &name) const
  {
    const auto [object, attribute] = attribute_location(name);
    return H5Aexists_by_name(hid_t(id_), object.c_str(), attribute.c_str(), H5P_DEFAULT) > 0;
  }

  std::string Hdf5File::read_string_attribute(const std::string &name) const
  {
    const hid_t a = open_attribute(hid_t(id_), name);
    if (a < 0)
      fail(path_, "attribute '" + name + "' is missing (not a fe2dem file, or corrupt)");
    const hid_t type = H5Aget_type(a);
    std::string value(H5Tget_size(type), '\0');
    const hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, value.size());
    const herr_t ok = H5Aread(a, mem, value.data());
    H5Tclose(mem);
    H5Tclose(type);
    H5Aclose(a);
    if (ok < 0)
      fail(path_, "cannot read attribute '" + name + "'");
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  }
} // namespace fe2dem::dem::io
