// An XML text parsed with pugixml, with what the map file loaders need to report a problem at its
// file and line (InputError): the line of any node, and one error for text that is not XML. Shared by
// the map file formats that are XML (Lanelet2's OSM, CommonRoad); parses text only, no file I/O.
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace autopath::map {

class XmlText {
 public:
  // Parses `text`; throws InputError (`file`, the line where parsing stopped, key "xml") when it is not
  // well-formed XML. `file` names the text in errors only. The text must outlive this object.
  XmlText(std::string_view text, std::string file);
  XmlText(const XmlText&) = delete;
  XmlText& operator=(const XmlText&) = delete;

  const pugi::xml_document& document() const { return doc_; }
  const std::string& file() const { return file_; }

  // The 1-based line of `node` in the text (0 for a null node).
  int LineOf(const pugi::xml_node& node) const;
  int LineOfOffset(std::ptrdiff_t offset) const;

  // Throws InputError at `node`'s line, naming `element`.
  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& element, const std::string& message) const;

 private:
  std::string_view text_;
  std::string file_;
  std::vector<std::ptrdiff_t> newlines_;
  pugi::xml_document doc_;
};

}  // namespace autopath::map
