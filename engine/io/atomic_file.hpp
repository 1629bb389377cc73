#pragma once
#include <functional>
#include <string>

namespace vesph {

// Writes `path` so that no partial file is ever visible under that name: `write` fills a
// temporary file beside it, which is then renamed over `path`. Only a regular file (or an
// absent path) is replaced so: a character device or a FIFO (/dev/stdout, /dev/null, a pipe)
// is written directly, "-" is the standard output, a symbolic link's final target is what
// gets replaced (the link stays), and anything else (a directory, a block device, a socket)
// is refused with a WriteError naming the path.
void write_atomically(const std::string& path, const std::function<void(const std::string& file)>& write);

// Text to `path` as above; "-" goes through the process's standard output, and a stream is
// appended to rather than truncated.
void write_text_atomically(const std::string& path, const std::string& text);

// Whether `path` is written in place (a stream or "-"), where a caller's "wrote PATH" message
// would land in the output itself.
[[nodiscard]] bool written_in_place(const std::string& path);

}  // namespace vesph
