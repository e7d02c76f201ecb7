// Figures in messages: "1" and "0.25", not std::to_string's "1.000000" (printf's %g: six significant
// digits, no trailing zeros).
#pragma once

#include <string>

namespace autopath {

std::string FormatFigure(double v);

}  // namespace autopath
