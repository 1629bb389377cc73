#include "engine/io/hdf5_reader.hpp"

#include <hdf5.h>

#include <stdexcept>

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

}  // namespace vesph
