// The JSON keyframe format, version 1 (docs/format.md, docs/keyframes.schema.json).
#pragma once

#include <string>

#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

// Deeper JSON is refused before parsing (a hostile file can nest 200,000 levels); the format
// itself needs 5 (root, tracks, track, values, matrix row).
constexpr int kMaxJsonDepth = 64;

// Parses and validates the whole document. Errors name the JSON pointer of the offending
// value ("/tracks/3/values/7") or the line and column of a syntax error. Angles are converted
// to radians, quaternions normalised, matrices replaced by their nearest rotation.
Result<Clip> readKeyframesJson(const std::string& text, Warnings* warnings);

enum class AngleUnit { kRadians, kDegrees };

struct JsonWriteOptions {
  AngleUnit unit = AngleUnit::kRadians;
  bool quaternion_wxyz = false;  // default xyzw, as glTF
};

// Writes the tracks in their own format (track.format, parameters as stored); deterministic,
// numbers locale-independent.
std::string writeKeyframesJson(const Clip& clip, const JsonWriteOptions& options);

// Text of a representation for the `rotation` field: "quaternion", "euler", "fixed", ...
std::string representationName(const RotationFormat& format);

}  // namespace rotkey::io
