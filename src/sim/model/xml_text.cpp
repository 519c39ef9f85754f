#include "sim/model/xml_text.hpp"

#include <utf8.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>

namespace aerowrench::sim {

namespace {

std::string where(std::string_view text, std::size_t offset) {
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  return "line " + std::to_string(line) + ", byte " + std::to_string(offset + 1) + " of the file";
}

}  // namespace

std::string xml_text_problem(std::string_view text) {
  const std::size_t nul = text.find('\0');
  const std::size_t invalid =
      static_cast<std::size_t>(utf8::find_invalid(text.begin(), text.end()) - text.begin());
  if (nul < invalid) return where(text, nul) + ": a NUL byte: an XML file is text";
  if (invalid == text.size()) return "";
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[invalid]));
  return where(text, invalid) + ": byte " + byte +
         " does not begin a valid UTF-8 character: save the file as UTF-8";
}

}  // namespace aerowrench::sim
