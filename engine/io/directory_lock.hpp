#pragma once
// One writer per output directory: an flock(2) on DIR/.vesph.lock (or another lock file
// in DIR), held for the lifetime of the object. The kernel drops it with its holder, so a
// run killed with kill -9 leaves nothing that blocks its resume.
//
// A study run as a whole holds its directory's lock exclusively. Runs of one study started
// one by one (`vesph run STUDY --only-run`, a Slurm array task) hold it shared, so that they
// may run side by side but never beside a whole-study process, and each holds its own run
// directory's lock exclusively, so that a duplicate task refuses that run.
#include <functional>
#include <stdexcept>
#include <string>

namespace vesph {

// Another process (or another lock in this one) holds the lock in a conflicting mode.
class DirectoryHeld : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class LockMode { exclusive, shared };

class DirectoryLock {
 public:
  // Creates the directory if needed; throws DirectoryHeld naming it when another
  // process (or another lock in this one) holds the lock in a conflicting mode. With
  // `keep_waiting`, waits instead (polling twice a second) for as long as it returns true,
  // and throws only when it stops waiting.
  explicit DirectoryLock(const std::string& directory, LockMode mode = LockMode::exclusive,
                         const std::string& file_name = ".vesph.lock",
                         const std::function<bool()>& keep_waiting = nullptr);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace vesph
