// UTF-8 as RFC 3629 defines it (io/utf8.hpp), which a BVH file's names must be to become glTF
// and JSON text: each kind of ill-formed sequence, and each edge of the well-formed ranges.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/utf8.hpp"

namespace rotkey::io {
namespace {

TEST(Utf8, WellFormedTextPassesWhateverItsLengths) {
  for (const std::string& text : std::vector<std::string>{"", "Hips", "\xC3\xA9paule" /* épaule */, "\xE2\x82\xAC" /* € */, "\xF0\x9F\x98\x80" /* U+1F600 */,
                                 "\xC2\x80", "\xDF\xBF", "\xE0\xA0\x80", "\xED\x9F\xBF" /* U+D7FF */, "\xEE\x80\x80" /* U+E000 */,
                                 "\xF0\x90\x80\x80", "\xF4\x8F\xBF\xBF" /* U+10FFFF */, std::string("a\0b", 3)}) {
    EXPECT_TRUE(isUtf8(text)) << escapeNonUtf8(text);
    EXPECT_EQ(escapeNonUtf8(text), text);
  }
}

TEST(Utf8, EachKindOfIllFormedSequenceIsRefused) {
  const std::pair<std::string, std::string> cases[] = {
      {"Ch\xE9st", "Ch\\xE9st"},                    // Latin-1 é: a lead byte without its continuation
      {"\x80", "\\x80"},                            // a stray continuation byte
      {"\xC0\xAF", "\\xC0\\xAF"},                   // overlong '/' (C0 and C1 never appear)
      {"\xE0\x9F\xBF", "\\xE0\\x9F\\xBF"},          // overlong three-byte form
      {"\xF0\x8F\xBF\xBF", "\\xF0\\x8F\\xBF\\xBF"},  // overlong four-byte form
      {"\xED\xA0\x80", "\\xED\\xA0\\x80"},          // a surrogate, U+D800
      {"\xF4\x90\x80\x80", "\\xF4\\x90\\x80\\x80"},  // past U+10FFFF
      {"\xF5\x80\x80\x80", "\\xF5\\x80\\x80\\x80"},  // a lead byte past F4
      {"ab\xE2\x82", "ab\\xE2\\x82"},               // cut at the end
      {"\xE2\x82" "a", "\\xE2\\x82a"},              // cut by an ASCII byte
      {"\xFF", "\\xFF"},
  };
  for (const auto& [text, escaped] : cases) {
    EXPECT_FALSE(isUtf8(text)) << escaped;
    EXPECT_EQ(escapeNonUtf8(text), escaped);
  }
}

TEST(Utf8, ASequenceCutByTheEndOfTheViewIsRefusedWhateverFollowsInMemory) {
  const std::string text = "a\xE2\x82\xAC";  // "a€", viewed without the €'s last byte
  EXPECT_TRUE(isUtf8(text));
  EXPECT_FALSE(isUtf8(std::string_view(text).substr(0, 3)));
  EXPECT_EQ(escapeNonUtf8(std::string_view(text).substr(0, 3)), "a\\xE2\\x82");
}

}  // namespace
}  // namespace rotkey::io
