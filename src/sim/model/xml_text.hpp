#pragma once
// The bytes of an XML file checked before TinyXML reads them.
//
// TinyXML 2.6.2 (Debian's libtinyxml, which urdfdom parses with too) steps over a UTF-8 character
// by the length its first byte announces, also past the end of the text: a file that ends inside
// a multi-byte character makes it read beyond its buffer (found by fuzz/urdf_fuzzer.cpp; valgrind
// shows the read in TiXmlBase::ReadText). It also stops at the first NUL byte and silently drops
// the rest of the file. Text that passes xml_text_problem has neither.

#include <string>
#include <string_view>

namespace aerowrench::sim {

// "" when `text` is UTF-8 (ASCII included, a byte-order mark allowed) without a NUL byte; else
// where and what, e.g. "line 14, byte 784 of the file: byte 0xE1 does not begin a valid UTF-8
// character: save the file as UTF-8" or "line 3, byte 40 of the file: a NUL byte: an XML file is
// text" (bytes counted from 1).
std::string xml_text_problem(std::string_view text);

}  // namespace aerowrench::sim
