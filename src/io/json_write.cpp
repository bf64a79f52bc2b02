#include <cstdio>

#include "rotkey/anim_curve.hpp"
#include "rotkey/io/json.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::io {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned char>(c));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

void appendArray(std::string& out, const double* values, int count) {
  out += '[';
  for (int n = 0; n < count; ++n) {
    if (n > 0) out += ", ";
    out += formatNumberRounded(values[n]);
  }
  out += ']';
}

bool hasAngles(Representation r) {
  return r == Representation::kEuler || r == Representation::kHeadingPitchRoll ||
         r == Representation::kAxisAngle || r == Representation::kRotationVector;
}

// One key's numbers as written: units converted, quaternion order applied, matrices as rows.
void appendRotationKey(std::string& out, const Track& track, const double* p,
                       const JsonWriteOptions& options) {
  const Representation r = track.format.representation;
  const double to_unit = options.unit == AngleUnit::kDegrees ? 180.0 / kPi : 1.0;
  switch (r) {
    case Representation::kQuaternion: {
      const double xyzw[4] = {p[1], p[2], p[3], p[0]};
      appendArray(out, options.quaternion_wxyz ? p : xyzw, 4);
      return;
    }
    case Representation::kMatrix:
      out += '[';
      for (int row = 0; row < 3; ++row) {
        if (row > 0) out += ", ";
        appendArray(out, p + 3 * row, 3);
      }
      out += ']';
      return;
    case Representation::kAxisAngle: {
      const double v[4] = {p[0], p[1], p[2], p[3] * to_unit};
      appendArray(out, v, 4);
      return;
    }
    default: {
      const double v[3] = {p[0] * to_unit, p[1] * to_unit, p[2] * to_unit};
      appendArray(out, v, 3);
      return;
    }
  }
}

void appendQuatArray(std::string& out, const Quat& q, const JsonWriteOptions& options) {
  const double wxyz[4] = {q.w, q.x, q.y, q.z};
  const double xyzw[4] = {q.x, q.y, q.z, q.w};
  appendArray(out, options.quaternion_wxyz ? wxyz : xyzw, 4);
}

// One angle curve of an euler-curves track: its keys, how each goes on, and the Bézier
// controls' offsets where a segment is cubic; angles in the output unit.
void appendCurve(std::string& out, const AnimCurve& curve, const JsonWriteOptions& options) {
  const double to_unit = options.unit == AngleUnit::kDegrees ? 180.0 / kPi : 1.0;
  // A curve without keys holds its default: one key says the same.
  const std::vector<CurveKey> held = {CurveKey{0.0, curve.default_value, CurveSegment::kConstant}};
  const std::vector<CurveKey>& keys = curve.keys.empty() ? held : curve.keys;
  const auto list = [&](const auto& each) {
    for (size_t k = 0; k < keys.size(); ++k) {
      if (k > 0) out += ", ";
      each(keys[k]);
    }
  };
  out += "{\n          \"times\": [";
  list([&](const CurveKey& k) { out += formatNumber(k.time); });
  out += "],\n          \"values\": [";
  list([&](const CurveKey& k) { out += formatNumberRounded(k.value * to_unit); });
  bool same = true, cubic = false;
  for (size_t k = 0; k < keys.size(); ++k) {
    same = same && keys[k].to_next == keys[0].to_next;
    cubic = cubic || (keys[k].to_next == CurveSegment::kCubic && k + 1 < keys.size());
  }
  out += "],\n          \"segments\": ";
  if (same) {
    out += quoted(curveSegmentName(keys[0].to_next));
  } else {
    out += '[';
    list([&](const CurveKey& k) { out += quoted(curveSegmentName(k.to_next)); });
    out += ']';
  }
  if (cubic) {
    out += ",\n          \"tangents\": [";
    list([&](const CurveKey& k) {
      out += '[' + formatNumber(k.left_dx) + ", " + formatNumberRounded(k.left_dy * to_unit) + ", " + formatNumber(k.right_dx) + ", " +
             formatNumberRounded(k.right_dy * to_unit) + ']';
    });
    out += ']';
  }
  out += "\n        }";
}

// The rest of an euler-curves track: the fixed rotations (where not the identity) and the curves.
void appendEulerCurves(std::string& out, const EulerCurves& curves, const JsonWriteOptions& options) {
  const auto fixed = [&](const char* key, const Quat& q) {
    if (q == identityQuat()) return;
    const double xyzw[4] = {q.x, q.y, q.z, q.w};
    out += std::string(",\n      \"") + key + "\": ";
    appendArray(out, xyzw, 4);
  };
  fixed("pre_rotation", curves.pre);
  fixed("post_rotation", curves.post);
  out += ",\n      \"curves\": [";
  for (int a = 0; a < 3; ++a) {
    out += a > 0 ? ",\n        " : "\n        ";
    appendCurve(out, curves.angles[a], options);
  }
  out += "\n      ]";
}

void appendTrack(std::string& out, const Track& track, const JsonWriteOptions& options) {
  out += "    {\n      \"target\": ";
  out += track.target.empty() ? std::to_string(track.node) : quoted(track.target);
  if (!track.animation.empty()) out += ",\n      \"animation\": " + quoted(track.animation);
  if (track.path != Path::kRotation) out += ",\n      \"path\": " + quoted(pathName(track.path));
  if (track.path == Path::kRotation) {
    const Representation r = track.format.representation;
    out += ",\n      \"rotation\": " + quoted(representationName(track.format));
    if (r == Representation::kEuler) out += ",\n      \"order\": " + quoted(toString(track.format.euler.sequence));
    if (r == Representation::kQuaternion) out += std::string(",\n      \"order\": ") + (options.quaternion_wxyz ? "\"wxyz\"" : "\"xyzw\"");
    if (hasAngles(r)) out += std::string(",\n      \"unit\": ") + (options.unit == AngleUnit::kDegrees ? "\"deg\"" : "\"rad\"");
  }
  out += ",\n      \"interpolation\": " + quoted(interpolationName(track.interpolation));
  if (track.interpolation == Interpolation::kEulerCurves && track.euler_curves) {
    appendEulerCurves(out, *track.euler_curves, options);
    out += "\n    }";
    return;
  }
  out += ",\n      \"times\": [";
  for (size_t k = 0; k < track.times.size(); ++k) {
    if (k > 0) out += ", ";
    out += formatNumber(track.times[k]);
  }
  out += "],\n      \"values\": [";
  const int width = track.path == Path::kRotation ? parameterCount(track.format.representation) : track.width;
  for (size_t k = 0; k < track.keyCount(); ++k) {
    out += k > 0 ? ",\n        " : "\n        ";
    if (track.path == Path::kRotation) {
      if (track.format.representation == Representation::kQuaternion) {
        appendQuatArray(out, track.rotations[k], options);
      } else {
        appendRotationKey(out, track, &track.parameters[k * width], options);
      }
    } else {
      appendArray(out, &track.values[k * width], width);
    }
  }
  out += "\n      ]";
  if (track.interpolation == Interpolation::kCubicSpline) {
    for (const bool in : {true, false}) {
      out += in ? ",\n      \"in_tangents\": [" : ",\n      \"out_tangents\": [";
      for (size_t k = 0; k < track.keyCount(); ++k) {
        out += k > 0 ? ",\n        " : "\n        ";
        if (track.path == Path::kRotation) {
          appendQuatArray(out, (in ? track.rotation_in_tangents : track.rotation_out_tangents)[k], options);
        } else {
          appendArray(out, &(in ? track.in_tangents : track.out_tangents)[k * width], width);
        }
      }
      out += "\n      ]";
    }
  }
  out += "\n    }";
}

}  // namespace

std::string representationName(const RotationFormat& format) {
  switch (format.representation) {
    case Representation::kQuaternion: return "quaternion";
    case Representation::kMatrix: return "matrix";
    case Representation::kEuler:
      return format.euler.frame == EulerFrame::kExtrinsic ? "fixed" : "euler";
    case Representation::kHeadingPitchRoll: return "heading-pitch-roll";
    case Representation::kAxisAngle: return "axis-angle";
    case Representation::kRotationVector: return "rotation-vector";
  }
  return "";
}

std::string writeKeyframesJson(const Clip& clip, const JsonWriteOptions& options) {
  std::string out = "{\n  \"version\": 1,\n  \"tracks\": [";
  for (size_t n = 0; n < clip.tracks.size(); ++n) {
    out += n > 0 ? ",\n" : "\n";
    appendTrack(out, clip.tracks[n], options);
  }
  out += clip.tracks.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace rotkey::io
