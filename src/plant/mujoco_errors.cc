#include "plant/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <mutex>

namespace autopath::plant {
namespace {

thread_local std::string last_warning;

// MuJoCo's C engine is built with unwind tables (Debian's x86-64 default), so an exception can leave
// an mj_* call; the plant never lets one out of a control tick.
void ThrowError(const char* message) { throw MujocoError(std::string("MuJoCo error: ") + message); }

void KeepWarning(const char* message) { last_warning = message; }

}  // namespace

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowError;
    mju_user_warning = KeepWarning;
  });
}

std::string LastMujocoWarning() { return last_warning; }
void ClearMujocoWarning() { last_warning.clear(); }

}  // namespace autopath::plant
