#pragma once
// Reads a double dataset back from an HDF5 file (C API kept out of the header).
#include <string>
#include <vector>

namespace vesph {

// The dataset flattened row-major; std::runtime_error naming the file and the
// dataset when either is missing or unreadable.
std::vector<double> read_hdf5_doubles(const std::string& file, const std::string& dataset);

}  // namespace vesph
