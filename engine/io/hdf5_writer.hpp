#pragma once
// Thin RAII writer over the HDF5 C API, so that hdf5.h stays out of every header.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vesph {

class Hdf5Writer {
 public:
  explicit Hdf5Writer(const std::string& path);  // creates (truncates) the file
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  void group(const std::string& path);
  // Row-major array of doubles with the given shape. Every dataset gets a `units`
  // attribute: `units` when given, else the table's for the path's last component
  // (engine/io/quantity_units.hpp).
  void dataset(const std::string& path, const std::vector<double>& data, const std::vector<std::size_t>& shape,
               const std::string& units = "");
  void dataset(const std::string& path, const std::vector<std::uint8_t>& data);
  void string_dataset(const std::string& path, const std::string& text);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  // Closes the file, throwing when what HDF5 still buffered cannot be written (a full disk
  // often shows only here). A writer not finished closes in its destructor, unchecked.
  void finish();

 private:
  std::int64_t file_;
};

}  // namespace vesph
