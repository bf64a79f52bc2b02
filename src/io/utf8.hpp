// Inside src/io: UTF-8 (RFC 3629), which the text of glTF and of JSON must be. Every reader
// but BVH's gets it checked by its JSON parser; a BVH file's names are bytes.
#pragma once

#include <string>
#include <string_view>

namespace rotkey::io {

// Whether `text` is well-formed UTF-8: no stray continuation bytes, cut sequences, overlong
// forms, surrogates or code points past U+10FFFF.
bool isUtf8(std::string_view text);

// `text` with each byte that is not part of a well-formed sequence written as \xHH, for
// messages.
std::string escapeNonUtf8(std::string_view text);

}  // namespace rotkey::io
