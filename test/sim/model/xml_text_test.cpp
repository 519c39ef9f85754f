// Tests of xml_text_problem: ASCII and well-formed UTF-8 (two-, three- and four-byte characters,
// a byte-order mark) pass; a character cut off by the end of the file, a stray continuation
// byte, an overlong form, a UTF-16 surrogate, a Latin-1 byte and a NUL are each reported with
// their line and byte (from 1). The first problem in the file is the one reported.

#include "sim/model/xml_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aerowrench::sim {
namespace {

using namespace std::string_literals;

TEST(XmlText, AsciiAndWellFormedUtf8Pass) {
  EXPECT_EQ(xml_text_problem(""), "");
  EXPECT_EQ(xml_text_problem("<robot name=\"r\"/>\n"), "");
  // U+00B0 (2 bytes), U+00B5, U+2013 (3 bytes), U+1F681 (4 bytes), behind a byte-order mark.
  EXPECT_EQ(xml_text_problem(
                "\xEF\xBB\xBF<!-- 90\xC2\xB0, 5 \xC2\xB5m \xE2\x80\x93 \xF0\x9F\x9A\x81 -->"),
            "");
}

TEST(XmlText, ACharacterCutOffByTheEndOfTheFileIsNamed) {
  // The shape of fuzz/urdf_fuzzer.cpp's finding: the last byte announces three.
  EXPECT_EQ(xml_text_problem("<robot name=\"r\">\n  inerti\xE1"),
            "line 2, byte 26 of the file: byte 0xE1 does not begin a valid UTF-8 character: save "
            "the file as UTF-8");
  EXPECT_EQ(xml_text_problem("ab\xF0\x9F\x9A"),
            "line 1, byte 3 of the file: byte 0xF0 does not begin a valid UTF-8 character: save "
            "the file as UTF-8");
}

TEST(XmlText, MalformedSequencesAreNamedAtTheirFirstByte) {
  const std::string tail = " does not begin a valid UTF-8 character: save the file as UTF-8";
  EXPECT_EQ(xml_text_problem("a\n\x80z"), "line 2, byte 3 of the file: byte 0x80" + tail);
  EXPECT_EQ(xml_text_problem("a\xC0\xAF"), "line 1, byte 2 of the file: byte 0xC0" + tail);
  EXPECT_EQ(xml_text_problem("\n\n\xED\xA0\x80"), "line 3, byte 3 of the file: byte 0xED" + tail);
  EXPECT_EQ(xml_text_problem("90\xB0 C"), "line 1, byte 3 of the file: byte 0xB0" + tail);
  EXPECT_EQ(xml_text_problem("\xFF"), "line 1, byte 1 of the file: byte 0xFF" + tail);
}

TEST(XmlText, ANulByteIsNamed) {
  EXPECT_EQ(xml_text_problem("<robot/>\n\0<link/>"s),
            "line 2, byte 10 of the file: a NUL byte: an XML file is text");
}

TEST(XmlText, TheFirstProblemIsReported) {
  EXPECT_EQ(xml_text_problem("a\0b\xE1"s),
            "line 1, byte 2 of the file: a NUL byte: an XML file is text");
  EXPECT_EQ(xml_text_problem("a\xE1\0"s),
            "line 1, byte 2 of the file: byte 0xE1 does not begin a valid UTF-8 character: save "
            "the file as UTF-8");
}

}  // namespace
}  // namespace aerowrench::sim
