#pragma once
// Runs the vesph binary (VESPH_BINARY, set by CMake) as a child process, optionally with
// its stderr in a file, and returns its exit code (−1 if it did not exit normally).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace vesph::test {

inline int run_vesph(const std::vector<std::string>& args, const std::string& stderr_file = "") {
  const pid_t child = fork();
  if (child == 0) {
    if (!stderr_file.empty()) ::dup2(::open(stderr_file.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644), 2);
    std::vector<char*> argv{const_cast<char*>(VESPH_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(VESPH_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace vesph::test
