// Text placed in XML or HTML (the MuJoCo scene's names, the review page): the five markup characters
// as entities. The apostrophe is the numeric &#39;, which both XML and HTML read.
#pragma once

#include <string>
#include <string_view>

namespace autopath {

inline std::string EscapeMarkup(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace autopath
