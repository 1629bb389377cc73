#include "engine/io/hdf5_reader.hpp"

#include <hdf5.h>

#include <stdexcept>
#include <vector>

namespace vesph {

std::vector<double> read_hdf5_doubles(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  std::vector<double> out;
  // Each link on the way must exist before H5Lexists may be asked about the next.
  bool ok = !dataset.empty() && dataset.front() == '/';
  for (std::size_t slash = dataset.find('/', 1); ok; slash = dataset.find('/', slash + 1)) {
    ok = H5Lexists(f, dataset.substr(0, slash).c_str(), H5P_DEFAULT) > 0;
    if (slash == std::string::npos) break;
  }
  if (ok) {
    const hid_t set = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    ok = n >= 0 && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0;
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Fclose(f);
  if (!ok) throw std::runtime_error(file + " has no readable dataset " + dataset);
  return out;
}

namespace {
struct Verification {
  std::string failed;  // the first dataset that did not read back
};

// The visiting API changed in HDF5 1.12 (H5Ovisit3, H5O_info2_t); Debian 12 ships 1.10.
#if H5_VERSION_GE(1, 12, 0)
using ObjectInfo = H5O_info2_t;
#else
using ObjectInfo = H5O_info_t;
#endif

herr_t read_dataset(hid_t file, const char* name, const ObjectInfo* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto& v = *static_cast<Verification*>(data);
  bool ok = false;
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set >= 0) {
    const hid_t stored = H5Dget_type(set), space = H5Dget_space(set);
    const hid_t type = stored >= 0 ? H5Tget_native_type(stored, H5T_DIR_ASCEND) : -1;
    const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    if (type >= 0 && n >= 0) {
      std::vector<unsigned char> buffer(static_cast<std::size_t>(n) * H5Tget_size(type) + 1);
      ok = n == 0 || H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) >= 0;
    }
    if (type >= 0) H5Tclose(type);
    if (stored >= 0) H5Tclose(stored);
    if (space >= 0) H5Sclose(space);
    H5Dclose(set);
  }
  if (ok) return 0;
  v.failed = name;
  return 1;  // stops the visit
}
}  // namespace

void verify_hdf5_file(const std::string& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file + " as HDF5 (missing, truncated or damaged)");
  Verification v;
#if H5_VERSION_GE(1, 12, 0)
  const herr_t visited = H5Ovisit3(f, H5_INDEX_NAME, H5_ITER_NATIVE, read_dataset, &v, H5O_INFO_BASIC);
#else
  const herr_t visited = H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, read_dataset, &v, H5O_INFO_BASIC);
#endif
  H5Fclose(f);
  if (!v.failed.empty())
    throw std::runtime_error(file + ": dataset /" + v.failed + " does not read back (its checksum fails, or it is truncated)");
  if (visited < 0) throw std::runtime_error(file + ": its structure does not read back (damaged metadata)");
}

}  // namespace vesph
