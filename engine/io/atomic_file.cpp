#include "engine/io/atomic_file.hpp"

#include "engine/io/write_error.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vesph {
namespace {

namespace fs = std::filesystem;

// Whether a path lies under /proc: its links are the kernel's (/dev/stdout is
// /proc/self/fd/1), naming an open descriptor rather than a file to replace.
bool under_proc(const fs::path& p) {
  auto it = p.begin();
  return p.is_absolute() && ++it != p.end() && *it == "proc";
}

// What writing `path` means: written in place (a stream), replaced atomically (a regular file
// or an absent path, after its symbolic links), or refused.
struct OutputTarget {
  enum class Kind { stream, replace } kind;
  fs::path file;  // what is written (in place) or replaced
};

OutputTarget output_target(const std::string& path) {
  fs::path p(path);
  constexpr int kMaxLinks = 40;  // as the kernel's ELOOP limit
  for (int hops = 0;; ++hops) {
    if (hops == kMaxLinks) throw WriteError(path, ELOOP, "following its symbolic links");
    if (under_proc(p)) return {OutputTarget::Kind::stream, path};
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) break;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) throw WriteError(path, ec.value(), "reading its symbolic link");
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  if (fs::is_character_file(status) || fs::is_fifo(status)) return {OutputTarget::Kind::stream, p};
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw WriteError(path, 0,
                     fs::is_directory(status) ? "it is a directory"
                                              : "it is neither a regular file nor a stream; refusing to replace it");
  return {OutputTarget::Kind::replace, p};
}

}  // namespace

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const OutputTarget out = output_target(path == "-" ? "/dev/stdout" : path);
  if (out.kind == OutputTarget::Kind::stream) {
    // A stream, not a file to replace: written in place, as a shell's redirection would.
    try {
      errno = 0;
      write(out.file.string());
    } catch (const WriteError& e) {
      throw WriteError(path, e.error_number(), e.detail());
    }
    return;
  }
  const fs::path& target = out.file;
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw WriteError(path, ec.value(), "creating its directory");
  const std::string temporary = target.string() + ".partial-" + std::to_string(::getpid());
  try {
    errno = 0;
    write(temporary);
    fs::rename(temporary, target, ec);
    if (ec) throw WriteError(path, ec.value(), "renaming the finished file into place");
  } catch (const WriteError& e) {
    fs::remove(temporary, ec);
    // Name the file the caller asked for, not its temporary.
    throw WriteError(path, e.error_number(), e.detail());
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& file) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw WriteError(path, errno);
  });
}

}  // namespace vesph
