#include "engine/io/hdf5_writer.hpp"

#include "engine/io/quantity_units.hpp"
#include "engine/io/write_error.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

namespace vesph {
namespace {
// The file being written, for the messages (one writer at a time per thread).
thread_local std::string current_file;
void check(herr_t status, const std::string& what) {
  if (status < 0) throw WriteError(current_file, errno, "HDF5 could not " + what);
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw WriteError(current_file, errno, "HDF5 could not " + what);
  return id;
}
}  // namespace

namespace {
// A file whose close failed (a full disk) stays in HDF5's table half closed, and the
// library's exit handler, closing it once more, crashes the process (HDF5 1.10,
// H5F__close_cb), turning a reported write error into a segmentation fault. Every file this
// program opens it closes itself, or reports why it could not, so the handler has nothing
// left to do and is not installed; H5dont_atexit must precede every other HDF5 call, hence
// a static initialiser.
[[maybe_unused]] const bool kNoHdf5ExitHandler = (H5dont_atexit(), true);

// HDF5 prints its whole error stack (45 lines for a full disk) unless told not to; the
// exception's message, which write_atomically completes with the file and errno, says it.
hid_t create_quietly(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  current_file = path;
  errno = 0;
  // File format 1.10 or later: its superblock, object headers and B-trees carry Jenkins
  // checksums that the library verifies on every read; the datasets' Fletcher-32 (below)
  // covers their data, so no byte of the file can change unnoticed.
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(access, H5F_LIBVER_V110, H5F_LIBVER_LATEST);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  return checked(file, "create " + path);
}

// Creation properties that give a dataset a Fletcher-32 checksum per chunk, which HDF5
// verifies when the data are read. A checksum needs chunked storage; a chunk spans whole
// rows, up to about 1 MiB. A dataset with no elements has nothing to check.
class ChecksummedLayout {
 public:
  ChecksummedLayout(const std::vector<hsize_t>& dims, std::size_t element_bytes) : list_(H5Pcreate(H5P_DATASET_CREATE)) {
    hsize_t elements = 1, row = 1;
    for (std::size_t d = 0; d < dims.size(); ++d) {
      elements *= dims[d];
      if (d > 0) row *= dims[d];
    }
    if (list_ < 0) throw WriteError(current_file, errno, "HDF5 could not create a dataset property list");
    if (elements == 0 || dims.empty()) return;
    constexpr hsize_t kChunkBytes = 1 << 20;
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::clamp<hsize_t>(kChunkBytes / std::max<hsize_t>(1, row * element_bytes), 1, dims[0]);
    if (H5Pset_chunk(list_, static_cast<int>(chunk.size()), chunk.data()) < 0 || H5Pset_fletcher32(list_) < 0) {
      H5Pclose(list_);  // the destructor does not run for a constructor that throws
      throw WriteError(current_file, errno, "HDF5 could not set a chunked, Fletcher-32 checksummed layout");
    }
  }
  ~ChecksummedLayout() { H5Pclose(list_); }
  ChecksummedLayout(const ChecksummedLayout&) = delete;
  ChecksummedLayout& operator=(const ChecksummedLayout&) = delete;
  [[nodiscard]] hid_t id() const { return list_; }

 private:
  hid_t list_;
};
}  // namespace

Hdf5Writer::Hdf5Writer(const std::string& path) : file_(create_quietly(path)) {}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(file_);
}

void Hdf5Writer::finish() {
  const hid_t file = file_;
  file_ = -1;
  check(H5Fclose(file), "close the file (its buffered data could not be written)");
}

void Hdf5Writer::group(const std::string& path) {
  check(H5Gclose(checked(H5Gcreate2(file_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + path)),
        "close group");
}

namespace {
std::string last_component(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

void Hdf5Writer::dataset(const std::string& path, const std::vector<double>& data,
                         const std::vector<std::size_t>& shape, const std::string& units) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  const hid_t space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace");
  const ChecksummedLayout layout(dims, sizeof(double));
  const hid_t set = checked(H5Dcreate2(file_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, layout.id(), H5P_DEFAULT),
                            "create dataset " + path);
  if (!data.empty()) check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + path);
  H5Dclose(set);
  H5Sclose(space);
  attribute(path, "units", units.empty() ? units_of(last_component(path)) : units);
}

void Hdf5Writer::dataset(const std::string& path, const std::vector<std::uint8_t>& data) {
  const hsize_t dims[1] = {data.size()};
  const hid_t space = checked(H5Screate_simple(1, dims, nullptr), "dataspace");
  const ChecksummedLayout layout({dims[0]}, 1);
  const hid_t set = checked(H5Dcreate2(file_, path.c_str(), H5T_STD_U8LE, space, H5P_DEFAULT, layout.id(), H5P_DEFAULT),
                            "create dataset " + path);
  if (!data.empty()) check(H5Dwrite(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + path);
  H5Dclose(set);
  H5Sclose(space);
  attribute(path, "units", units_of(last_component(path)));
}

void Hdf5Writer::string_dataset(const std::string& path, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size() + 1);
  // One string in a one-element array: a scalar dataset cannot be chunked, so could not be checksummed.
  const hsize_t dims[1] = {1};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const ChecksummedLayout layout({1}, text.size() + 1);
  const hid_t set = checked(H5Dcreate2(file_, path.c_str(), type, space, H5P_DEFAULT, layout.id(), H5P_DEFAULT),
                            "create dataset " + path);
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()), "write " + path);
  H5Dclose(set);
  H5Sclose(space);
  H5Tclose(type);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = checked(H5Acreate_by_name(file_, object.c_str(), name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                               H5P_DEFAULT, H5P_DEFAULT),
                             "create attribute " + name);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
  H5Aclose(attr);
  H5Sclose(space);
}

void Hdf5Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = checked(
      H5Acreate_by_name(file_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      "create attribute " + name);
  check(H5Awrite(attr, type, value.c_str()), "write attribute " + name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace vesph
