// One child process with a wall-clock limit: a case of a suite, `sbatch`. The child gets its own
// process group, stdout and stderr go to files, and past the limit the whole group is killed with
// SIGKILL (a hung case must not hold its slot, nor leave its render threads behind).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace autopath::suite {

struct ProcessResult {
  bool started = false;     // false: the program could not be started (see error)
  int exit_code = -1;       // when it exited
  int signal = 0;           // when a signal ended it (SIGKILL on a timeout too)
  bool timed_out = false;
  double wall_s = 0.0;
  std::string error;        // why it could not be started
  bool Ok() const { return started && signal == 0 && !timed_out; }
  std::string Describe() const;  // "exit 1", "killed by signal 9 (Killed)", "timed out after 600 s"
};

// Runs `program` (a path, or a name looked up in PATH) with `args`, stdout and stderr to the given
// files (created or truncated), waiting at most `limit_s`. `while_waiting`, when set, is called about
// every 200 ms (the Slurm backend counts its finished tasks there). Never throws for the child's
// failure (output files that cannot be opened leave it not started); throws std::runtime_error only
// if waitpid fails.
ProcessResult RunProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file,
                         double limit_s, const std::function<void()>& while_waiting = {});

}  // namespace autopath::suite
