#include "map/xml_text.h"

#include <algorithm>
#include <utility>

#include "common/input_error.h"

namespace autopath::map {

XmlText::XmlText(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
  }
  const pugi::xml_parse_result parsed = doc_.load_buffer(text.data(), text.size());
  if (!parsed) throw InputError(file_, LineOfOffset(parsed.offset), "xml", std::string("broken XML: ") + parsed.description());
}

int XmlText::LineOfOffset(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
}

int XmlText::LineOf(const pugi::xml_node& node) const { return node ? LineOfOffset(node.offset_debug()) : 0; }

void XmlText::Fail(const pugi::xml_node& node, const std::string& element, const std::string& message) const {
  throw InputError(file_, LineOf(node), element, message);
}

}  // namespace autopath::map
