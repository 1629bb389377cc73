#include "engine/io/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace vesph {

DirectoryLock::DirectoryLock(const std::string& directory, LockMode mode, const std::string& file_name,
                             const std::function<bool()>& keep_waiting) {
  std::filesystem::create_directories(directory);
  const std::string file = (std::filesystem::path(directory) / file_name).string();
  fd_ = ::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open the lock file " + file + ": " + std::strerror(errno));
  const int operation = (mode == LockMode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  while (::flock(fd_, operation) != 0) {
    const int error = errno;
    if (error == EWOULDBLOCK && keep_waiting && keep_waiting()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      continue;
    }
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw DirectoryHeld("another vesph process is writing to " + directory + " (it holds " + file +
                               "); wait for it to finish, or use another --out");
    throw std::runtime_error("cannot lock " + file + ": " + std::strerror(error));
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace vesph
