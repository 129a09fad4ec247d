// HDF5 files through the HDF5 C API (The HDF Group, "HDF5 User's Guide", chapters 5 Datasets,
// 6 Datatypes (variable-length strings), 8 Attributes): each dataset a contiguous simple
// dataspace written in one H5Dwrite; groups created by the link-creation property
// H5Pset_create_intermediate_group.
#include "quell/io/hdf5_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <set>

#include "quell/base/error.hpp"
#include "quell/io/atomic_file.hpp"

namespace quell {
namespace {

namespace fs = std::filesystem;

// An HDF5 identifier closed by `close` when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const fs::path& file, std::string_view what)
      : id_(id), close_(close) {
    require<FileError>(id >= 0, "{}: cannot write the HDF5 file ({} failed)", file.string(), what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close_(id_); }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const fs::path& file, std::string_view what) {
  require<FileError>(status >= 0, "{}: cannot write the HDF5 file ({} failed)", file.string(),
                     what);
}

// Writes `values` (in memory as `memory_type`) as the dataset `path` of `dims` stored as
// `file_type`.
void write_dataset(hid_t file, const fs::path& name, const std::string& path,
                   const std::vector<hsize_t>& dims, hid_t file_type, hid_t memory_type,
                   const void* values) {
  const Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, name,
                     "H5Screate_simple " + path);
  const Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, name, "H5Pcreate");
  check(H5Pset_create_intermediate_group(links.get(), 1), name, "H5Pset_create_intermediate_group");
  const Handle dataset(
      H5Dcreate2(file, path.c_str(), file_type, space.get(), links.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, name, "H5Dcreate2 " + path);
  const bool empty = std::any_of(dims.begin(), dims.end(), [](hsize_t d) { return d == 0; });
  if (!empty)
    check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values), name,
          "H5Dwrite " + path);
}

// `type` (a copy of H5T_C_S1) made a variable-length UTF-8 string.
void make_utf8_strings(const Handle& type, const fs::path& name) {
  check(H5Tset_size(type.get(), H5T_VARIABLE), name, "H5Tset_size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), name, "H5Tset_cset");
}

void write_attributes(hid_t file, const fs::path& name, const Hdf5Contents& c) {
  const Handle scalar(H5Screate(H5S_SCALAR), H5Sclose, name, "H5Screate");
  const Handle text(H5Tcopy(H5T_C_S1), H5Tclose, name, "H5Tcopy");
  make_utf8_strings(text, name);
  for (const auto& [key, value] : c.text_attributes) {
    const Handle a(
        H5Acreate2(file, key.c_str(), text.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
        name, "H5Acreate2 " + key);
    const char* data = value.c_str();
    check(H5Awrite(a.get(), text.get(), &data), name, "H5Awrite " + key);
  }
  for (const auto& [key, value] : c.integer_attributes) {
    const Handle a(
        H5Acreate2(file, key.c_str(), H5T_STD_I64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose, name, "H5Acreate2 " + key);
    check(H5Awrite(a.get(), H5T_NATIVE_INT64, &value), name, "H5Awrite " + key);
  }
}

void check_contents(const fs::path& name, const Hdf5Contents& c) {
  std::set<std::string> paths;
  const auto unique = [&](const std::string& path) {
    require(paths.insert(path).second, "{}: the dataset {} is given twice", name.string(), path);
  };
  const auto fill = [&](const std::string& path, const std::vector<std::size_t>& dims,
                        std::size_t values) {
    unique(path);
    std::size_t size = 1;
    for (const std::size_t n : dims) size *= n;
    require(dims.empty() || size == values, "{}: dataset {}: {} values for dimensions of {} values",
            name.string(), path, values, size);
  };
  for (const Hdf5Doubles& d : c.doubles) fill(d.path, d.dims, d.values.size());
  for (const Hdf5Integers& d : c.integers) unique(d.path);
  for (const Hdf5Strings& d : c.strings) fill(d.path, d.dims, d.values.size());
}

// The dataset's dimensions: `dims`, or 1-D of `size` when it is empty.
std::vector<hsize_t> shape(const std::vector<std::size_t>& dims, std::size_t size) {
  return dims.empty() ? std::vector<hsize_t>{size} : std::vector<hsize_t>(dims.begin(), dims.end());
}

void write_contents(const fs::path& temporary, const fs::path& name, const Hdf5Contents& c) {
  const Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                    name, "H5Fcreate");
  write_attributes(file.get(), name, c);
  for (const Hdf5Doubles& d : c.doubles) {
    write_dataset(file.get(), name, d.path, shape(d.dims, d.values.size()), H5T_IEEE_F64LE,
                  H5T_NATIVE_DOUBLE, d.values.data());
  }
  for (const Hdf5Integers& d : c.integers)
    write_dataset(file.get(), name, d.path, {d.values.size()}, H5T_STD_I64LE, H5T_NATIVE_INT64,
                  d.values.data());
  const Handle text(H5Tcopy(H5T_C_S1), H5Tclose, name, "H5Tcopy");
  make_utf8_strings(text, name);
  for (const Hdf5Strings& d : c.strings) {
    std::vector<const char*> data;
    for (const std::string& s : d.values) data.push_back(s.c_str());
    write_dataset(file.get(), name, d.path, shape(d.dims, d.values.size()), text.get(), text.get(),
                  data.data());
  }
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), name, "H5Fflush");
}

}  // namespace

void write_hdf5(const fs::path& path, const Hdf5Contents& contents) {
  check_contents(path, contents);
  // HDF5 prints its error stack to stderr by default; here the failure is the FileError (the
  // earlier printer restored after)
  H5E_auto2_t printer = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &printer, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    write_atomically(path,
                     [&](const fs::path& temporary) { write_contents(temporary, path, contents); });
  } catch (...) {
    H5Eset_auto2(H5E_DEFAULT, printer, data);
    throw;
  }
  H5Eset_auto2(H5E_DEFAULT, printer, data);
}

}  // namespace quell
