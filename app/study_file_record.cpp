#include "app/study_file_record.hpp"

#include <zlib.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/io/atomic_file.hpp"

namespace vesph::cli {
namespace fs = std::filesystem;

std::string file_crc32(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t done = 0; done < bytes.size();) {  // zlib takes uInt lengths
    const std::size_t piece = std::min<std::size_t>(bytes.size() - done, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + done), static_cast<uInt>(piece));
    done += piece;
  }
  char text[16];
  std::snprintf(text, sizeof text, "%08lx", static_cast<unsigned long>(crc));
  return text;
}

void note_study_file(const std::string& out_dir, const std::string& study_file) {
  const fs::path record = fs::path(out_dir) / "study_file.json";
  const std::string crc = file_crc32(study_file), path = fs::absolute(study_file).string();
  nlohmann::json j = {{"study_file", path}, {"crc32", crc}, {"earlier_crc32", nlohmann::json::array()}};
  if (fs::exists(record)) {
    std::ifstream in(record);
    const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
    if (!old.is_discarded() && old.is_object() && old.value("crc32", "") == crc) return;
    if (!old.is_discarded() && old.is_object()) {
      j["earlier_crc32"] = old.value("earlier_crc32", nlohmann::json::array());
      j["earlier_crc32"].push_back(old.value("crc32", "?"));
      std::fprintf(stderr,
                   "vesph: %s was started from a study file with CRC-32 %s (%s); %s has %s: the runs whose scene is "
                   "unchanged are kept, any other is refused (recorded in %s)\n",
                   out_dir.c_str(), old.value("crc32", "?").c_str(), old.value("study_file", "?").c_str(), path.c_str(),
                   crc.c_str(), record.c_str());
    }
  }
  fs::create_directories(out_dir);
  write_text_atomically(record.string(), j.dump(2) + "\n");
}

}  // namespace vesph::cli
