// Run and study files are HDF5 with checksums on the metadata (format 1.10) and a
// Fletcher-32 per data chunk. Every single-byte change of a written file is either
// refused by verify_hdf5_file or leaves everything the file holds reading back the same
// (a byte HDF5 never reads, such as the padding between objects).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/io/hdf5_reader.hpp"
#include "engine/io/hdf5_writer.hpp"

namespace vesph {
namespace {

namespace fs = std::filesystem;

std::vector<double> ramp(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 1.0 + 0.001 * static_cast<double>(i);
  return v;
}

void write_sample(const std::string& path) {
  Hdf5Writer h5(path);
  h5.attribute("/", "format", "checksum-test");
  h5.group("/time_series");
  h5.dataset("/time_series/time", ramp(64), {64});
  h5.dataset("/time_series/map", ramp(96), {8, 12});
  h5.dataset("/bytes", std::vector<std::uint8_t>(40, 7));
  h5.group("/input");
  h5.string_dataset("/input/scene", "{\"dx\": 0.1}");
  h5.finish();
}

std::string file_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool verifies(const std::string& path) {
  try {
    verify_hdf5_file(path);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

TEST(Hdf5Checksum, AnIntactFileVerifies) {
  const fs::path f = fs::temp_directory_path() / ("vesph_h5sum_" + std::to_string(::getpid()) + ".h5");
  write_sample(f.string());
  EXPECT_NO_THROW(verify_hdf5_file(f.string()));
  EXPECT_EQ(read_hdf5_doubles(f.string(), "/time_series/map"), ramp(96));
  fs::remove(f);
}

TEST(Hdf5Checksum, AFlippedDataBitIsRefusedNamingTheDataset) {
  const fs::path f = fs::temp_directory_path() / ("vesph_h5flip_" + std::to_string(::getpid()) + ".h5");
  write_sample(f.string());
  std::string bytes = file_bytes(f);
  // The 41st value of /time_series/time, 1.040, appears once, as stored little-endian.
  const double target = ramp(64)[40];
  const std::string pattern(reinterpret_cast<const char*>(&target), sizeof target);
  const auto at = bytes.find(pattern);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 2] ^= 0x10;  // a low mantissa bit: the value changes by about 1e-13
  std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
  try {
    verify_hdf5_file(f.string());
    ADD_FAILURE() << "a flipped data bit verified";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/time_series/time"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  fs::remove(f);
}

TEST(Hdf5Checksum, EveryByteChangeIsRefusedOrReadsBackTheSame) {
  const fs::path f = fs::temp_directory_path() / ("vesph_h5all_" + std::to_string(::getpid()) + ".h5");
  write_sample(f.string());
  const std::string intact = file_bytes(f);
  std::size_t refused = 0, harmless = 0;
  for (std::size_t k = 0; k < intact.size(); ++k) {
    std::string bytes = intact;
    bytes[k] = static_cast<char>(bytes[k] ^ 0x5a);
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    if (!verifies(f.string())) {
      ++refused;
      continue;
    }
    // Accepted: then what it holds must be what was written.
    EXPECT_EQ(read_hdf5_doubles(f.string(), "/time_series/time"), ramp(64)) << "byte " << k;
    EXPECT_EQ(read_hdf5_doubles(f.string(), "/time_series/map"), ramp(96)) << "byte " << k;
    EXPECT_EQ(read_hdf5_doubles(f.string(), "/bytes"), std::vector<double>(40, 7.0)) << "byte " << k;
    ++harmless;
  }
  // The changes that read back the same are unused bytes, a small part of the file.
  EXPECT_GT(refused, intact.size() / 2);
  std::printf("%zu-byte file: %zu changes refused, %zu harmless\n", intact.size(), refused, harmless);
  fs::remove(f);
}

}  // namespace
}  // namespace vesph
