// Runs the autopath program as a user would, from the source tree, and returns its exit code and
// everything it printed (stdout and stderr together). Tests that use it define AUTOPATH_BINARY.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace autopath::testing {

struct Outcome {
  int code = -1;
  std::string output;
};

inline Outcome RunAutopath(const std::string& args) {
  const std::string cmd = std::string("cd ") + AUTOPATH_SOURCE_DIR + " && " + AUTOPATH_BINARY + " " + args + " 2>&1";
  Outcome o;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return o;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) o.output += buf.data();
  const int status = ::pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

}  // namespace autopath::testing
