#pragma once
// One writer per output directory: an exclusive flock(2) on DIR/.vesph.lock, held for
// the lifetime of the object. The kernel drops it with its holder, so a run killed with
// kill -9 leaves nothing that blocks its resume.
#include <string>

namespace vesph {

class DirectoryLock {
 public:
  // Creates the directory if needed; throws std::runtime_error naming it when another
  // process (or another lock in this one) holds it.
  explicit DirectoryLock(const std::string& directory);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace vesph
