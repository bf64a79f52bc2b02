#include "base64.hpp"

namespace rotkey::io {

std::string base64Encode(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t n = 0;
  for (; n + 2 < bytes.size(); n += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[n]) << 16) | (static_cast<unsigned char>(bytes[n + 1]) << 8) |
                       static_cast<unsigned char>(bytes[n + 2]);
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (n < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[n]) << 16;
    if (n + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[n + 1]) << 8;
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += n + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

long long base64DecodedSize(std::string_view text, size_t* bad_at) {
  size_t length = text.size();
  size_t padding = 0;
  while (length > 0 && padding < 2 && text[length - 1] == '=') --length, ++padding;
  for (size_t n = 0; n < length; ++n) {
    const char c = text[n];
    const bool in_alphabet = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
    if (!in_alphabet) {
      *bad_at = n;
      return -1;
    }
  }
  // Groups of 4 characters hold 3 bytes; a last group of 2 or 3 characters holds 1 or 2.
  const size_t rest = length % 4;
  if (rest == 1 || (padding > 0 && (length + padding) % 4 != 0)) {
    *bad_at = text.size();
    return -1;
  }
  return static_cast<long long>(length / 4 * 3 + (rest == 0 ? 0 : rest - 1));
}

}  // namespace rotkey::io
