#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "rotkey/io/bvh.hpp"
#include "rotkey/number_format.hpp"
#include "utf8.hpp"

namespace rotkey::io {
namespace {

// Whitespace-separated tokens as views into the text, with the line of each: no allocation
// per token, no iostreams (mocap files reach tens of megabytes).
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  // The next token on any line; empty at the end of the text.
  std::string_view next() {
    skipSpace(true);
    return take();
  }
  // The next token if it is on the current line; empty otherwise (the line is not left).
  std::string_view nextOnLine() {
    skipSpace(false);
    if (pos_ < text_.size() && (text_[pos_] == '\n' || text_[pos_] == '\r')) return {};
    return take();
  }
  // Moves past the end of the current line.
  void endLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  bool atEnd() {
    skipSpace(true);
    return pos_ >= text_.size();
  }
  size_t line() const { return line_; }
  size_t tokenLine() const { return token_line_; }
  size_t bytesLeft() const { return text_.size() - std::min(pos_, text_.size()); }

 private:
  void skipSpace(bool across_lines) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        if (!across_lines) return;
        ++line_;
      } else if (c == '\r') {
        if (!across_lines) return;
      } else if (c != ' ' && c != '\t' && c != '\f' && c != '\v') {
        return;
      }
      ++pos_;
    }
  }
  std::string_view take() {
    const size_t start = pos_;
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
      ++pos_;
    }
    token_line_ = line_;
    return text_.substr(start, pos_ - start);
  }

  std::string_view text_;
  size_t pos_ = 0;
  size_t line_ = 1;
  size_t token_line_ = 1;
};

std::string lineOf(size_t line) { return "line " + std::to_string(line); }

bool parseNumber(std::string_view token, double* out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);  // from_chars refuses a plus
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), *out);
  return error == std::errc() && end == token.data() + token.size() && std::isfinite(*out);
}

class Parser {
 public:
  Parser(std::string_view text, const BvhReadOptions& options, Warnings* warnings)
      : lexer_(text), options_(options), warnings_(warnings) {}

  Result<BvhClip> parse() {
    std::string_view token = lexer_.next();
    if (token != "HIERARCHY") return fail(lexer_.tokenLine(), "expected HIERARCHY at the start of a BVH file" + got(token));
    token = lexer_.next();
    if (token != "ROOT") return fail(lexer_.tokenLine(), "expected ROOT" + got(token));
    while (token == "ROOT") {
      if (Status s = joint(-1); !s.ok()) return s;
      token = lexer_.next();
    }
    if (token != "MOTION") return fail(lexer_.tokenLine(), token.empty() ? "no MOTION section" : "expected MOTION or ROOT" + got(token));
    nameEndSites();
    if (Status s = motion(); !s.ok()) return s;
    return std::move(clip_);
  }

 private:
  Lexer lexer_;
  const BvhReadOptions& options_;
  Warnings* warnings_;
  BvhClip clip_;
  std::unordered_map<std::string, size_t> joint_lines_;  // each joint's name: the line it is on

  static std::string got(std::string_view token) {
    return token.empty() ? ", got the end of the file" : ", got \"" + std::string(token) + "\"";
  }
  static Status fail(size_t line, const std::string& message) { return invalidInput(lineOf(line), message); }

  Status readVector(double* out) {
    for (int n = 0; n < 3; ++n) {
      const std::string_view token = lexer_.next();
      if (!parseNumber(token, &out[n])) return fail(lexer_.tokenLine(), "OFFSET needs 3 numbers" + got(token));
    }
    return Status::success();
  }

  // After ROOT/JOINT: the name, then the braced body.
  Status joint(int parent) {
    const std::string_view name = lexer_.nextOnLine();
    if (name.empty()) return fail(lexer_.line(), "a joint needs a name");
    // Names become glTF nodes and JSON targets, whose text is UTF-8; a file from an older
    // tool may be Latin-1.
    if (!isUtf8(name)) {
      return fail(lexer_.tokenLine(), "joint name \"" + escapeNonUtf8(name) + "\" is not UTF-8, which glTF and JSON need (re-encode the file, e.g. iconv -f latin1 -t utf-8)");
    }
    // Tracks target joints by name (JSON output, --into): two joints of one name would be one.
    if (auto [first, added] = joint_lines_.emplace(name, lexer_.tokenLine()); !added) {
      return fail(lexer_.tokenLine(), "joint name \"" + std::string(name) + "\" is used again (first on line " + std::to_string(first->second) + "); tracks name their joint");
    }
    const size_t index = clip_.joints.size();
    BvhJoint j;
    j.name = std::string(name);
    j.parent = parent;
    clip_.joints.push_back(j);
    const size_t opened = lexer_.tokenLine();
    std::string_view token = lexer_.next();
    if (token != "{") return fail(lexer_.tokenLine(), "expected { after joint \"" + std::string(name) + "\"" + got(token));
    for (;;) {
      token = lexer_.next();
      if (token.empty()) return fail(lexer_.line(), "unbalanced braces: joint \"" + std::string(name) + "\" opened on line " + std::to_string(opened) + " is never closed");
      if (token == "}") return Status::success();
      if (token == "MOTION") {
        return fail(lexer_.tokenLine(), "unbalanced braces: MOTION inside joint \"" + std::string(name) + "\" (opened on line " + std::to_string(opened) + ")");
      }
      if (token == "OFFSET") {
        if (Status s = readVector(clip_.joints[index].offset); !s.ok()) return s;
      } else if (token == "CHANNELS") {
        if (Status s = channels(index); !s.ok()) return s;
      } else if (token == "JOINT") {
        if (Status s = joint(static_cast<int>(index)); !s.ok()) return s;
      } else if (token == "End") {
        if (Status s = endSite(index); !s.ok()) return s;
      } else {
        return fail(lexer_.tokenLine(), "unexpected \"" + std::string(token) + "\" in joint \"" + std::string(name) + "\"");
      }
    }
  }

  Status endSite(size_t parent) {
    std::string_view token = lexer_.next();
    if (token != "Site") return fail(lexer_.tokenLine(), "expected \"End Site\"" + got(token));
    BvhJoint site;
    site.parent = static_cast<int>(parent);
    site.end_site = true;
    token = lexer_.next();
    if (token != "{") return fail(lexer_.tokenLine(), "expected { after End Site" + got(token));
    for (;;) {
      token = lexer_.next();
      if (token == "}") break;
      if (token == "OFFSET") {
        if (Status s = readVector(site.offset); !s.ok()) return s;
      } else {
        return fail(lexer_.tokenLine(), token.empty() ? "unbalanced braces: an End Site is never closed" : "unexpected \"" + std::string(token) + "\" in an End Site");
      }
    }
    clip_.joints.push_back(site);
    return Status::success();
  }

  // An End Site is named after its joint, PARENT_End, or PARENT_End2, 3, ... where a joint (or
  // another End Site) has that name: names become glTF nodes and JSON targets, and must differ.
  void nameEndSites() {
    std::unordered_set<std::string> taken;
    for (const BvhJoint& j : clip_.joints) {
      if (!j.end_site) taken.insert(j.name);
    }
    for (BvhJoint& site : clip_.joints) {
      if (!site.end_site) continue;
      const std::string base = clip_.joints[site.parent].name + "_End";
      site.name = base;
      for (int n = 2; taken.count(site.name); ++n) site.name = base + std::to_string(n);
      taken.insert(site.name);
    }
  }

  Status channels(size_t index) {
    std::string_view token = lexer_.next();
    double count = 0;
    if (!parseNumber(token, &count) || count < 0 || count > 6 || count != std::floor(count)) {
      return fail(lexer_.tokenLine(), "CHANNELS needs a count from 0 to 6" + got(token));
    }
    BvhJoint& j = clip_.joints[index];
    if (!j.channels.empty()) return fail(lexer_.tokenLine(), "joint \"" + j.name + "\" has a second CHANNELS line");
    j.first_channel = clip_.channel_count;
    for (int n = 0; n < static_cast<int>(count); ++n) {
      token = lexer_.next();
      BvhChannel c;
      if (token == "Xposition") c = BvhChannel::kXposition;
      else if (token == "Yposition") c = BvhChannel::kYposition;
      else if (token == "Zposition") c = BvhChannel::kZposition;
      else if (token == "Xrotation") c = BvhChannel::kXrotation;
      else if (token == "Yrotation") c = BvhChannel::kYrotation;
      else if (token == "Zrotation") c = BvhChannel::kZrotation;
      else return fail(lexer_.tokenLine(), "unknown channel \"" + std::string(token) + "\" (use Xposition Yposition Zposition Xrotation Yrotation Zrotation)");
      for (BvhChannel existing : j.channels) {
        if (existing == c) return fail(lexer_.tokenLine(), "joint \"" + j.name + "\" lists channel " + std::string(token) + " twice");
      }
      j.channels.push_back(c);
    }
    clip_.channel_count += j.channels.size();
    return Status::success();
  }

  Status motion() {
    std::string_view token = lexer_.next();
    const size_t frames_line = lexer_.tokenLine();
    std::string_view value;
    if (token == "Frames:") {
      value = lexer_.next();
    } else if (token.substr(0, 7) == "Frames:") {
      value = token.substr(7);
    } else {
      return fail(lexer_.tokenLine(), "expected \"Frames:\" after MOTION" + got(token));
    }
    double declared = 0;
    if (!parseNumber(value, &declared) || declared < 0 || declared != std::floor(declared)) {
      return fail(frames_line, "Frames: " + std::string(value) + " is not a frame count");
    }
    token = lexer_.next();
    std::string_view time_token;
    if (token == "Frame") {
      token = lexer_.next();
      if (token == "Time:") time_token = lexer_.next();
      else if (token.substr(0, 5) == "Time:") time_token = token.substr(5);
      else return fail(lexer_.tokenLine(), "expected \"Frame Time:\"" + got(token));
    } else {
      return fail(lexer_.tokenLine(), "expected \"Frame Time:\"" + got(token));
    }
    if (!parseNumber(time_token, &clip_.frame_time) || !(clip_.frame_time > 0)) {
      return fail(lexer_.tokenLine(), "Frame Time must be a positive number of seconds" + got(time_token));
    }
    lexer_.endLine();
    const size_t width = clip_.channel_count;
    // Reserve only what the text could hold (each number takes at least 2 characters), so a
    // lying header cannot make us allocate.
    if (width > 0) clip_.motion.reserve(static_cast<size_t>(std::min<double>(declared * static_cast<double>(width), lexer_.bytesLeft() / 2.0)));
    size_t frames = 0;
    while (!lexer_.atEnd()) {
      const size_t line = lexer_.line();
      size_t numbers = 0;
      for (std::string_view t = lexer_.nextOnLine(); !t.empty(); t = lexer_.nextOnLine()) {
        double v = 0;
        if (!parseNumber(t, &v)) return fail(line, "\"" + std::string(t) + "\" is not a number");
        clip_.motion.push_back(v);
        ++numbers;
      }
      if (numbers != width) {
        return fail(line, "frame " + std::to_string(frames) + " has " + std::to_string(numbers) + " numbers, the hierarchy has " + std::to_string(width) + " channels");
      }
      ++frames;
    }
    // Compared as doubles and quoted as written: a header count past size_t (1e70) must not
    // be converted to one.
    if (static_cast<double>(frames) != declared) {
      const std::string message = "the header says Frames: " + std::string(value) + " but the file has " + std::to_string(frames) + " frame lines";
      if (options_.strict) return fail(frames_line, message);
      warnings_->push_back(lineOf(frames_line) + ": " + message + "; using the " + std::to_string(frames) + " present");
    }
    if (frames == 0) return fail(frames_line, "the clip has no frames");
    clip_.frames = frames;
    return Status::success();
  }
};

}  // namespace

Result<BvhClip> readBvh(std::string_view text, const BvhReadOptions& options, Warnings* warnings) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";  // editors on Windows write one
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) text.remove_prefix(kByteOrderMark.size());
  return Parser(text, options, warnings).parse();
}

}  // namespace rotkey::io
