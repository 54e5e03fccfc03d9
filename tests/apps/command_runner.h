#pragma once
/// What the end-to-end tests of apps/ share: a fresh scratch directory, and running a
/// shell command with its exit status and its whole output.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace rled::testing {

/// An empty directory `name` under $RLED_TEST_TMPDIR (default /tmp), made anew.
inline std::filesystem::path TempDir(const std::string& name) {
  const char* base = std::getenv("RLED_TEST_TMPDIR");
  std::filesystem::path dir = std::filesystem::path(base ? base : "/tmp") / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `command` through the shell; returns its exit status (-1 if it did not exit,
/// e.g. killed by a signal) and fills `output` with its stdout and stderr.
inline int RunCommand(const std::string& command, std::string* output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string text;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  const int status = pclose(pipe);
  *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace rled::testing
