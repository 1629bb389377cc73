#include "engine/io/hdf5_reader.hpp"

#include <hdf5.h>

#include <stdexcept>
#include <vector>

namespace vesph {

namespace {

hid_t open_for_reading(const std::string& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  return f;
}

// Whether the absolute path names a link in f: each link on the way must exist before
// H5Lexists may be asked about the next.
bool link_exists(hid_t f, const std::string& path) {
  bool ok = !path.empty() && path.front() == '/';
  for (std::size_t slash = path.find('/', 1); ok; slash = path.find('/', slash + 1)) {
    ok = H5Lexists(f, path.substr(0, slash).c_str(), H5P_DEFAULT) > 0;
    if (slash == std::string::npos) break;
  }
  return ok;
}

}  // namespace

std::vector<std::size_t> hdf5_dataset_shape(const std::string& file, const std::string& dataset) {
  const hid_t f = open_for_reading(file);
  std::vector<std::size_t> shape;
  if (link_exists(f, dataset)) {
    const hid_t set = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    const hid_t space = set >= 0 ? H5Dget_space(set) : -1;
    const int rank = space >= 0 ? H5Sget_simple_extent_ndims(space) : -1;
    if (rank >= 0) {
      std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
      H5Sget_simple_extent_dims(space, dims.data(), nullptr);
      shape.assign(dims.begin(), dims.end());
    }
    if (space >= 0) H5Sclose(space);
    if (set >= 0) H5Dclose(set);
  }
  H5Fclose(f);
  return shape;
}

std::vector<std::string> hdf5_group_members(const std::string& file, const std::string& group) {
  const hid_t f = open_for_reading(file);
  std::vector<std::string> names;
  if (link_exists(f, group)) {
    const hid_t g = H5Gopen2(f, group.c_str(), H5P_DEFAULT);
    H5G_info_t info;
    if (g >= 0 && H5Gget_info(g, &info) >= 0)
      for (hsize_t k = 0; k < info.nlinks; ++k) {
        const ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
        std::string name(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
        if (n > 0) H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size() + 1, H5P_DEFAULT);
        names.push_back(std::move(name));
      }
    if (g >= 0) H5Gclose(g);
  }
  H5Fclose(f);
  return names;
}

std::vector<double> read_hdf5_doubles(const std::string& file, const std::string& dataset) {
  const hid_t f = open_for_reading(file);
  std::vector<double> out;
  bool ok = link_exists(f, dataset);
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
