#include "engine/io/atomic_file.hpp"

#include "engine/io/write_error.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vesph {

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  if (ec) throw WriteError(path, ec.value(), "creating its directory");
  const std::string temporary = path + ".partial-" + std::to_string(::getpid());
  try {
    errno = 0;
    write(temporary);
    std::filesystem::rename(temporary, target, ec);
    if (ec) throw WriteError(path, ec.value(), "renaming the finished file into place");
  } catch (const WriteError& e) {
    std::filesystem::remove(temporary, ec);
    // Name the file the caller asked for, not its temporary.
    throw WriteError(path, e.error_number(), e.detail());
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw WriteError(path, errno);
  });
}

}  // namespace vesph
