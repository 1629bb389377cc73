#pragma once
// Reads a double dataset back from an HDF5 file (C API kept out of the header).
#include <string>
#include <vector>

namespace vesph {

// The dataset flattened row-major; std::runtime_error naming the file and the
// dataset when either is missing or unreadable.
std::vector<double> read_hdf5_doubles(const std::string& file, const std::string& dataset);

// The dataset's dimensions; empty when the file has no such dataset (std::runtime_error
// when the file does not open).
std::vector<std::size_t> hdf5_dataset_shape(const std::string& file, const std::string& dataset);

// The names of a group's members, in name order; empty when the file has no such group.
std::vector<std::string> hdf5_group_members(const std::string& file, const std::string& group);

// Reads every dataset of the file, so that HDF5 verifies every checksum it holds (the
// metadata's and each chunk's Fletcher-32, see Hdf5Writer); std::runtime_error naming the
// file and the first dataset that does not read back, or the file when it does not open.
void verify_hdf5_file(const std::string& file);

}  // namespace vesph
