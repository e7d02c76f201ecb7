#include "common/format.h"

#include <cstdio>

namespace autopath {

std::string FormatFigure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace autopath
