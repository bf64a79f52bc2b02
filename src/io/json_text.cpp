#include "json_text.hpp"

#include <nlohmann/json.hpp>
#include <unordered_map>
#include <vector>

#include "rotkey/io/json.hpp"

namespace rotkey::io {

std::string lineAndColumn(std::string_view text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t n = 0; n < offset && n < text.size(); ++n) {
    if (text[n] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Status checkJsonDepth(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (size_t n = 0; n < text.size(); ++n) {
    const char c = text[n];
    if (in_string) {
      if (c == '\\') ++n;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        return invalidInput(lineAndColumn(text, n),
                            "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return Status::success();
}

namespace {

// A pointer token (RFC 6901): "~" and "/" escaped.
std::string pointerToken(const std::string& key) {
  std::string out;
  for (const char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

}  // namespace

Status checkNoNulByte(std::string_view text) {
  const size_t at = text.find('\0');
  if (at == std::string_view::npos) return Status::success();
  return invalidInput(lineAndColumn(text, at), "not valid JSON: a NUL byte (JSON text holds none; a parser would stop reading here)");
}

Status checkUniqueKeys(std::string_view text) {
  struct Frame {
    bool object = false;
    bool expect_key = false;
    size_t index = 0;                                  // in an array: the element's
    std::string key;                                   // in an object: the member's
    std::unordered_map<std::string, size_t> offsets;  // in an object: where each key is
  };
  std::vector<Frame> frames;
  for (size_t n = 0; n < text.size(); ++n) {
    const char c = text[n];
    if (c == '"') {
      const size_t begin = n;
      bool escaped = false;
      for (++n; n < text.size() && text[n] != '"'; ++n) {
        if (text[n] == '\\') ++n, escaped = true;
      }
      if (frames.empty() || !frames.back().object || !frames.back().expect_key) continue;
      Frame& frame = frames.back();
      frame.expect_key = false;
      const std::string_view token = text.substr(begin, n + 1 - begin);
      // The text parsed, so the token is a JSON string; if it somehow is not, its raw bytes
      // still tell keys apart.
      const nlohmann::json decoded = escaped ? nlohmann::json::parse(token, nullptr, false) : nlohmann::json();
      frame.key = decoded.is_string() ? decoded.get<std::string>() : std::string(token.substr(1, token.size() - 2));
      auto [first, inserted] = frame.offsets.emplace(frame.key, begin);
      if (inserted) continue;
      std::string pointer;
      for (const Frame& f : frames) pointer += "/" + (f.object ? pointerToken(f.key) : std::to_string(f.index));
      return invalidInput(pointer, "the key \"" + frame.key + "\" is given twice (" + lineAndColumn(text, first->second) +
                                       " and " + lineAndColumn(text, begin) + "): JSON keys must be unique");
    }
    if (c == '{' || c == '[') {
      frames.emplace_back().object = c == '{';
      frames.back().expect_key = c == '{';
    } else if ((c == '}' || c == ']') && !frames.empty()) {
      frames.pop_back();
    } else if (c == ',' && !frames.empty()) {
      if (frames.back().object) frames.back().expect_key = true;
      else ++frames.back().index;
    }
  }
  return Status::success();
}

}  // namespace rotkey::io
