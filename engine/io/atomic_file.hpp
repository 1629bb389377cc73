#pragma once
#include <functional>
#include <string>

namespace vesph {

// Writes `path` so that no partial file is ever visible under that name: `write`
// fills a temporary file beside it, which is then renamed over `path`.
void write_atomically(const std::string& path, const std::function<void(const std::string& temporary)>& write);

void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace vesph
