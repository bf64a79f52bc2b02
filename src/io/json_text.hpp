// Inside src/io: checks on JSON text shared by the keyframe and glTF readers.
#pragma once

#include <string>
#include <string_view>

#include "rotkey/status.hpp"

namespace rotkey::io {

// "line L, column C" (1-based) of a byte offset, for syntax errors.
std::string lineAndColumn(std::string_view text, size_t offset);

// Refuses nesting deeper than kMaxJsonDepth (io/json.hpp) in one pass, before parsing, so a
// hostile file cannot exhaust the stack or memory of the parser.
Status checkJsonDepth(std::string_view text);

// Refuses a NUL byte anywhere: JSON allows none (not even inside a string, where control
// characters are escaped), and nlohmann's parser takes one for the end of the text, reading
// "11\0{...}" as 11 with the rest unseen. Cost: one pass.
Status checkNoNulByte(std::string_view text);

// Refuses an object that gives one key twice: a parser keeps only one of them, silently (glTF
// 2.0 §3.2 and RFC 8259 §4 ask for unique names). Call it on text that parsed; the error names
// the key's JSON pointer and both places. Cost: one pass, a set of keys per open object.
Status checkUniqueKeys(std::string_view text);

}  // namespace rotkey::io
