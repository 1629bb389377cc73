#pragma once
// Reading back HDF5 output in tests (C API, double datasets).
#include <hdf5.h>

#include <string>
#include <vector>

namespace vesph::test {

inline std::vector<hsize_t> dataset_shape(hid_t file, const char* path) {
  if (H5Lexists(file, path, H5P_DEFAULT) <= 0) return {};
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

inline std::vector<double> read_doubles(hid_t file, const std::string& path) {
  const auto shape = dataset_shape(file, path.c_str());
  if (shape.empty()) return {};
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  std::vector<double> out(n);
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(set);
  return out;
}

// Names of the members of a group.
inline std::vector<std::string> group_members(hid_t file, const std::string& path) {
  std::vector<std::string> names;
  const hid_t g = H5Gopen2(file, path.c_str(), H5P_DEFAULT);
  if (g < 0) return names;
  H5G_info_t info;
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    names.emplace_back(name);
  }
  H5Gclose(g);
  return names;
}

}  // namespace vesph::test
