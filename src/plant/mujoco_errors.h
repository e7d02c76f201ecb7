// MuJoCo 2.2.2 reports fatal errors through mju_user_error and warnings through mju_user_warning;
// its defaults print "Press Enter to exit", exit the process and write MUJOCO_LOG.TXT in the working
// directory (shared/DEPENDENCIES.md, trap 4). InstallMujocoErrorHandlers() replaces both, process-wide
// and once: an error throws MujocoError (caught at the plant's boundary and turned into a fault or an
// InputError), a warning is kept as this thread's last warning. Every user of MuJoCo in autopath (the
// plant, the renderer) calls it before its first MuJoCo call. This header does not include mujoco.h.
#pragma once

#include <stdexcept>
#include <string>

namespace autopath::plant {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void InstallMujocoErrorHandlers();

// The last warning MuJoCo raised on this thread (empty if none), and clearing it.
std::string LastMujocoWarning();
void ClearMujocoWarning();

}  // namespace autopath::plant
