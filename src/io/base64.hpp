// Inside src/io: base64 for data: URIs (RFC 4648, with padding).
#pragma once

#include <string>
#include <string_view>

namespace rotkey::io {

std::string base64Encode(const std::string& bytes);

// How many bytes `text` decodes to, or -1 when it is not base64; then *bad_at is the offset of
// the first character that breaks it (text.size() when the length is wrong). Padding with '='
// may be left out, as some writers do.
long long base64DecodedSize(std::string_view text, size_t* bad_at);

}  // namespace rotkey::io
