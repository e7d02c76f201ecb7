#include "control/controller.h"

#include <stdexcept>

namespace autopath::control {

void Controller::Reset(const ControllerContext& context) {
  if (context.scenario == nullptr || context.map == nullptr) {
    throw std::invalid_argument("Controller::Reset: the context needs a scenario and a map");
  }
  DoReset(context);
}

}  // namespace autopath::control
