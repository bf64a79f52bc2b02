#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "json_text.hpp"
#include "rotkey/anim_curve.hpp"
#include "rotkey/io/json.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/rotation.hpp"

namespace rotkey::io {
namespace {

using nlohmann::json;

std::string typeName(const json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  if (value.is_boolean()) return "a boolean";
  return "null";
}

std::string child(const std::string& pointer, const std::string& key) {
  return pointer + "/" + key;
}
std::string child(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

class TrackReader {
 public:
  TrackReader(const json& track, std::string pointer, std::optional<double> file_fps)
      : track_(track), pointer_(std::move(pointer)), file_fps_(file_fps) {}

  Result<Track> read() {
    if (!track_.is_object()) return fail(pointer_, "a track must be an object, got " + typeName(track_));
    static const std::set<std::string> kKnown = {
        "target", "path", "rotation", "order", "unit", "frame", "layout", "times", "fps",
        "values", "interpolation", "animation", "in_tangents", "out_tangents", "curves", "pre_rotation", "post_rotation"};
    for (const auto& item : track_.items()) {
      if (!kKnown.count(item.key())) return fail(child(pointer_, item.key()), "unknown key \"" + item.key() + "\"");
    }
    if (!readTarget() || !readPath() || !readAnimation() || !readFormat() || !readInterpolation()) return error_;
    if (out_.interpolation != Interpolation::kEulerCurves) {
      for (const char* key : {"curves", "pre_rotation", "post_rotation"}) {
        if (find(key) != nullptr) return fail(child(pointer_, key), std::string(key) + " is only for interpolation \"euler-curves\"");
      }
    }
    if (out_.interpolation == Interpolation::kEulerCurves ? !readCurves() : !(readTimes() && readValues() && readTangents())) return error_;
    out_.storage = out_.path == Path::kRotation ? "JSON " + representationName(out_.format) +
                       (out_.format.representation == Representation::kEuler ? " " + toString(out_.format.euler.sequence) : "")
                   : "JSON";
    return std::move(out_);
  }

  // The largest Euler angle of a track that gave no "unit", read as radians; 0 otherwise.
  double largestUnitlessAngle() const { return largest_unitless_angle_; }

 private:
  const json& track_;
  std::string pointer_;
  std::optional<double> file_fps_;
  Track out_;
  Status error_;
  double angle_scale_ = 1.0;  // degrees to radians when unit is "deg"
  bool unit_given_ = false;
  double largest_unitless_angle_ = 0;
  bool quaternion_wxyz_ = false;
  bool matrix_column_major_ = false;

  Status fail(const std::string& where, const std::string& message) {
    error_ = invalidInput(where, message);
    return error_;
  }
  bool failed(const std::string& where, const std::string& message) {
    fail(where, message);
    return false;
  }

  const json* find(const char* key) const {
    auto it = track_.find(key);
    return it == track_.end() ? nullptr : &*it;
  }

  bool readString(const char* key, std::string* out) {
    const json* value = find(key);
    if (value == nullptr) return true;
    if (!value->is_string()) {
      return failed(child(pointer_, key), std::string(key) + " must be a string, got " + typeName(*value));
    }
    *out = value->get<std::string>();
    return true;
  }

  bool readTarget() {
    const json* target = find("target");
    if (target == nullptr) return failed(pointer_, "missing \"target\" (a node name)");
    if (target->is_string()) {
      out_.target = target->get<std::string>();
      if (out_.target.empty()) return failed(child(pointer_, "target"), "target is an empty string");
      return true;
    }
    if (target->is_number_unsigned() || (target->is_number_integer() && target->get<int64_t>() >= 0)) {
      const uint64_t index = target->get<uint64_t>();
      if (index > 0x7fffffff) return failed(child(pointer_, "target"), "node index too large");
      out_.node = static_cast<int>(index);
      return true;
    }
    return failed(child(pointer_, "target"),
                  "target must be a node name or a node index >= 0, got " + typeName(*target));
  }

  bool readPath() {
    std::string path = "rotation";
    if (!readString("path", &path)) return false;
    if (path == "rotation") out_.path = Path::kRotation;
    else if (path == "translation") out_.path = Path::kTranslation;
    else if (path == "scale") out_.path = Path::kScale;
    else if (path == "weights") out_.path = Path::kWeights;
    else return failed(child(pointer_, "path"), "unknown path \"" + path + "\" (use rotation, translation, scale or weights)");
    return true;
  }

  bool readAnimation() { return readString("animation", &out_.animation); }

  bool readFormat() {
    std::string rotation, order, unit, frame, layout;
    if (!readString("rotation", &rotation) || !readString("order", &order) ||
        !readString("unit", &unit) || !readString("frame", &frame) || !readString("layout", &layout)) {
      return false;
    }
    if (out_.path != Path::kRotation) {
      for (const char* key : {"rotation", "order", "unit", "frame", "layout"}) {
        if (find(key) != nullptr) {
          return failed(child(pointer_, key), std::string(key) + " is only for rotation tracks, this is a " + pathName(out_.path) + " track");
        }
      }
      return true;
    }
    if (find("rotation") == nullptr) {
      return failed(pointer_, "missing \"rotation\" (quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector)");
    }
    if (!unit.empty()) {
      unit_given_ = true;
      if (unit == "deg") angle_scale_ = kPi / 180.0;
      else if (unit != "rad") return failed(child(pointer_, "unit"), "unknown unit \"" + unit + "\" (use deg or rad)");
    }
    RotationFormat& format = out_.format;
    const bool euler_like = rotation == "euler" || rotation == "fixed";
    if (rotation == "quaternion") format.representation = Representation::kQuaternion;
    else if (rotation == "matrix") format.representation = Representation::kMatrix;
    else if (euler_like) format.representation = Representation::kEuler;
    else if (rotation == "heading-pitch-roll") format.representation = Representation::kHeadingPitchRoll;
    else if (rotation == "axis-angle") format.representation = Representation::kAxisAngle;
    else if (rotation == "rotation-vector") format.representation = Representation::kRotationVector;
    else return failed(child(pointer_, "rotation"), "unknown rotation \"" + rotation + "\" (use quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector)");

    if (!frame.empty() && rotation != "euler") {
      return failed(child(pointer_, "frame"), "frame is only for rotation \"euler\"");
    }
    if (!layout.empty()) {
      if (rotation != "matrix") return failed(child(pointer_, "layout"), "layout is only for rotation \"matrix\"");
      if (layout == "column-major") matrix_column_major_ = true;
      else if (layout != "row-major") return failed(child(pointer_, "layout"), "unknown layout \"" + layout + "\" (use row-major or column-major)");
    }
    if (euler_like) {
      if (order.empty()) return failed(pointer_, "missing \"order\" for " + rotation + " angles (one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)");
      const auto sequence = axisSequenceFromString(order);
      if (!sequence) return failed(child(pointer_, "order"), "unknown axis order \"" + order + "\" (use one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)");
      EulerFrame euler_frame = rotation == "fixed" ? EulerFrame::kExtrinsic : EulerFrame::kIntrinsic;
      if (frame == "extrinsic") euler_frame = EulerFrame::kExtrinsic;
      else if (!frame.empty() && frame != "intrinsic") return failed(child(pointer_, "frame"), "unknown frame \"" + frame + "\" (use intrinsic or extrinsic)");
      format.euler = {*sequence, euler_frame};
    } else if (rotation == "quaternion") {
      if (order == "wxyz") quaternion_wxyz_ = true;
      else if (!order.empty() && order != "xyzw") return failed(child(pointer_, "order"), "unknown quaternion order \"" + order + "\" (use xyzw or wxyz)");
    } else if (!order.empty()) {
      return failed(child(pointer_, "order"), "order is not used by rotation \"" + rotation + "\"");
    }
    return true;
  }

  bool readInterpolation() {
    std::string name;
    if (!readString("interpolation", &name)) return false;
    const bool rotation = out_.path == Path::kRotation;
    if (name.empty()) {
      out_.interpolation = rotation ? Interpolation::kSlerp : Interpolation::kLinear;
      return true;
    }
    static const std::map<std::string, Interpolation> kByName = {
        {"step", Interpolation::kStep},       {"linear", Interpolation::kLinear},
        {"slerp", Interpolation::kSlerp},     {"bezier", Interpolation::kBezier},
        {"squad", Interpolation::kSquad},     {"nlerp", Interpolation::kNlerp},
        {"cubicspline", Interpolation::kCubicSpline}, {"euler-curves", Interpolation::kEulerCurves}};
    auto it = kByName.find(name);
    if (it == kByName.end()) {
      return failed(child(pointer_, "interpolation"), "unknown interpolation \"" + name + "\" (use step, linear, slerp, bezier, squad, nlerp, cubicspline or euler-curves)");
    }
    out_.interpolation = it->second;
    if (!rotation && it->second != Interpolation::kStep && it->second != Interpolation::kLinear &&
        it->second != Interpolation::kCubicSpline) {
      return failed(child(pointer_, "interpolation"), "interpolation \"" + name + "\" is for rotations; a " + pathName(out_.path) + " track takes step, linear or cubicspline");
    }
    if (it->second == Interpolation::kCubicSpline && rotation &&
        out_.format.representation != Representation::kQuaternion) {
      return failed(child(pointer_, "interpolation"), "cubicspline tangents are only defined for quaternion rotations");
    }
    if (it->second == Interpolation::kEulerCurves && out_.format.representation != Representation::kEuler) {
      return failed(child(pointer_, "interpolation"), "euler-curves are angle curves: the track's rotation must be euler or fixed");
    }
    return true;
  }

  bool readFps(const json& value, const std::string& where, double* fps) {
    if (!value.is_number()) return failed(where, "fps must be a number, got " + typeName(value));
    *fps = value.get<double>();
    if (!std::isfinite(*fps) || *fps <= 0) return failed(where, "fps must be a positive number, got " + formatNumber(*fps));
    return true;
  }

  bool readTimes() {
    const json* times = find("times");
    const json* fps = find("fps");
    if (times != nullptr && fps != nullptr) return failed(pointer_, "give either \"times\" or \"fps\", not both");
    if (times == nullptr) {
      double rate = 0;
      if (fps != nullptr) {
        if (!readFps(*fps, child(pointer_, "fps"), &rate)) return false;
      } else if (file_fps_) {
        rate = *file_fps_;
      } else {
        return failed(pointer_, "missing \"times\" (or \"fps\" here or at the top level)");
      }
      const json* values = find("values");
      const size_t count = values != nullptr && values->is_array() ? values->size() : 0;
      out_.times.resize(count);
      // From the integer index, never by accumulation (STYLE, habit 5).
      for (size_t k = 0; k < count; ++k) out_.times[k] = static_cast<double>(k) / rate;
      return true;
    }
    return readTimeArray(*times, child(pointer_, "times"), &out_.times);
  }

  // Key times: a non-empty array of finite numbers >= 0, strictly increasing.
  bool readTimeArray(const json& times, const std::string& where, std::vector<double>* out) {
    if (!times.is_array()) return failed(where, "times must be an array, got " + typeName(times));
    if (times.empty()) return failed(where, "times is empty; a track needs at least one key");
    out->reserve(times.size());
    for (size_t k = 0; k < times.size(); ++k) {
      const json& t = times[k];
      const std::string at = child(where, k);
      if (!t.is_number()) return failed(at, "time must be a number, got " + typeName(t));
      const double value = t.get<double>();
      if (!std::isfinite(value)) return failed(at, "time is not finite");
      if (value < 0) return failed(at, "time " + formatNumber(value) + " is negative");
      if (k > 0 && !(value > out->back())) {
        return failed(at, "times must increase strictly: " + formatNumber(value) + " follows " + formatNumber(out->back()));
      }
      out->push_back(value);
    }
    return true;
  }

  bool readNumbers(const json& value, const std::string& where, size_t count, double* out,
                   const char* what) {
    if (!value.is_array()) return failed(where, std::string(what) + " must be an array of " + std::to_string(count) + " numbers, got " + typeName(value));
    if (value.size() != count) return failed(where, std::string(what) + " must have " + std::to_string(count) + " numbers, got " + std::to_string(value.size()));
    for (size_t n = 0; n < count; ++n) {
      const json& number = value[n];
      if (!number.is_number()) return failed(child(where, n), "expected a number, got " + typeName(number));
      out[n] = number.get<double>();
      if (!std::isfinite(out[n])) return failed(child(where, n), "number is not finite");
    }
    return true;
  }

  // A matrix value: nested 3x3 or 4x4 rows, or flat 9 or 16 numbers in `layout`.
  bool readMatrix(const json& value, const std::string& where, Quat* q) {
    double m[16];
    size_t size = 0;
    if (value.is_array() && !value.empty() && value[0].is_array()) {
      size = value.size();
      if (size != 3 && size != 4) return failed(where, "matrix must have 3 or 4 rows, got " + std::to_string(size));
      for (size_t r = 0; r < size; ++r) {
        if (!readNumbers(value[r], child(where, r), size, m + r * size, "matrix row")) return false;
      }
    } else {
      if (!value.is_array() || (value.size() != 9 && value.size() != 16)) {
        return failed(where, "matrix must be 3 or 4 nested rows or 9 or 16 numbers, got " +
                                 (value.is_array() ? std::to_string(value.size()) + " numbers" : typeName(value)));
      }
      size = value.size() == 9 ? 3 : 4;
      if (!readNumbers(value, where, value.size(), m, "matrix")) return false;
      if (matrix_column_major_) {
        double t[16];
        for (size_t r = 0; r < size; ++r)
          for (size_t c = 0; c < size; ++c) t[r * size + c] = m[c * size + r];
        std::copy(t, t + size * size, m);
      }
    }
    Result<Quat> result = identityQuat();
    if (size == 3) {
      result = quatFromMatrix(Mat3{{{m[0], m[1], m[2]}, {m[3], m[4], m[5]}, {m[6], m[7], m[8]}}});
    } else {
      Mat4 h{};
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) h[r][c] = m[r * 4 + c];
      result = quatFromHomogeneous(h);
    }
    if (!result.ok()) return failed(where, result.status().message);
    *q = result.value();
    return true;
  }

  // One rotation key: fills the quaternion and the parameters in the track's representation.
  bool readRotation(const json& value, const std::string& where, Quat* q, double* p) {
    const Representation rep = out_.format.representation;
    switch (rep) {
      case Representation::kQuaternion: {
        double c[4];
        if (!readNumbers(value, where, 4, c, "quaternion")) return false;
        const Quat raw = quaternion_wxyz_ ? Quat(c[0], c[1], c[2], c[3]) : Quat(c[3], c[0], c[1], c[2]);
        if (quatLength(raw) < 1e-12) return failed(where, "quaternion has zero length");
        if (std::fabs(quatLength(raw) - 1.0) > kUnitQuaternionSlack) ++out_.non_unit_keys;
        *q = quatNormalize(raw);
        (void)p;  // quaternion tracks keep no parameters (track.hpp)
        return true;
      }
      case Representation::kMatrix: {
        if (!readMatrix(value, where, q)) return false;
        const Mat3 r = matrixFromQuat(*q);
        for (int row = 0; row < 3; ++row)
          for (int col = 0; col < 3; ++col) p[3 * row + col] = r[row][col];
        return true;
      }
      case Representation::kEuler:
      case Representation::kHeadingPitchRoll: {
        if (!readNumbers(value, where, 3, p, "angles")) return false;
        for (int n = 0; n < 3; ++n) p[n] *= angle_scale_;
        if (!unit_given_) largest_unitless_angle_ = std::max({largest_unitless_angle_, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
        *q = quatFromParameters(out_.format, p);
        return true;
      }
      case Representation::kAxisAngle: {
        if (!readNumbers(value, where, 4, p, "axis-angle")) return false;
        p[3] *= angle_scale_;
        const Vec3 axis(p[0], p[1], p[2]);
        const double length = glm::length(axis);
        if (length < 1e-12) {
          if (p[3] != 0) return failed(where, "axis-angle has a zero axis with a non-zero angle");
          p[0] = 1, p[1] = 0, p[2] = 0;  // the identity; any axis will do
        } else {
          p[0] /= length, p[1] /= length, p[2] /= length;
        }
        *q = quatFromParameters(out_.format, p);
        return true;
      }
      case Representation::kRotationVector: {
        if (!readNumbers(value, where, 3, p, "rotation vector")) return false;
        for (int n = 0; n < 3; ++n) p[n] *= angle_scale_;
        *q = quatFromParameters(out_.format, p);
        return true;
      }
    }
    return true;
  }

  bool readValues() {
    const json* values = find("values");
    const std::string where = child(pointer_, "values");
    if (values == nullptr) return failed(pointer_, "missing \"values\"");
    if (!values->is_array()) return failed(where, "values must be an array, got " + typeName(*values));
    if (values->empty()) return failed(where, "values is empty; a track needs at least one key");
    if (values->size() != out_.times.size()) {
      return failed(where, "has " + std::to_string(values->size()) + " values for " + std::to_string(out_.times.size()) + " times");
    }
    const size_t n = values->size();
    if (out_.path == Path::kRotation) {
      const bool quaternion = out_.format.representation == Representation::kQuaternion;
      const int width = quaternion ? 0 : parameterCount(out_.format.representation);
      out_.rotations.resize(n);
      out_.parameters.resize(n * width);
      double ignored[4];
      for (size_t k = 0; k < n; ++k) {
        if (!readRotation((*values)[k], child(where, k), &out_.rotations[k], quaternion ? ignored : &out_.parameters[k * width])) return false;
      }
      return true;
    }
    if (out_.path == Path::kWeights) {
      if (!(*values)[0].is_array() || (*values)[0].empty()) {
        return failed(child(where, 0), "weights must be a non-empty array of numbers");
      }
      out_.width = static_cast<int>((*values)[0].size());
    } else {
      out_.width = 3;
    }
    out_.values.resize(n * out_.width);
    for (size_t k = 0; k < n; ++k) {
      if (!readNumbers((*values)[k], child(where, k), out_.width, &out_.values[k * out_.width], pathName(out_.path))) return false;
    }
    return true;
  }

  // interpolation "euler-curves": three angle curves with keys of their own, and the fixed
  // rotations around them. The track's keys are where any curve has one.
  bool readCurves() {
    for (const char* key : {"times", "fps", "values", "in_tangents", "out_tangents"}) {
      if (find(key) != nullptr) return failed(child(pointer_, key), std::string(key) + " is not used by interpolation \"euler-curves\": each curve has its own keys");
    }
    const json* curves = find("curves");
    const std::string where = child(pointer_, "curves");
    if (curves == nullptr) return failed(pointer_, "missing \"curves\" (three angle curves, in the order of the axes) for interpolation \"euler-curves\"");
    if (!curves->is_array() || curves->size() != 3) {
      return failed(where, "curves must be an array of three angle curves, in the order of the axes, got " +
                               (curves->is_array() ? std::to_string(curves->size()) + " items" : typeName(*curves)));
    }
    auto e = std::make_shared<EulerCurves>();
    e->euler = out_.format.euler;
    for (size_t a = 0; a < 3; ++a) {
      if (!readCurve((*curves)[a], child(where, a), &e->angles[a])) return false;
    }
    if (!readFixedRotation("pre_rotation", &e->pre) || !readFixedRotation("post_rotation", &e->post)) return false;
    out_.times = eulerCurvesKeyTimes(*e);
    out_.rotations.reserve(out_.times.size());
    for (double t : out_.times) out_.rotations.push_back(evaluateEulerCurves(*e, t));
    out_.euler_curves = std::move(e);
    return true;
  }

  // One angle curve: {"times", "values", "segments", "tangents"}, angles and tangent heights in
  // the track's unit.
  bool readCurve(const json& value, const std::string& where, AnimCurve* curve) {
    if (!value.is_object()) return failed(where, "an angle curve must be an object with times, values and segments, got " + typeName(value));
    for (const auto& item : value.items()) {
      if (item.key() != "times" && item.key() != "values" && item.key() != "segments" && item.key() != "tangents") {
        return failed(child(where, item.key()), "unknown key \"" + item.key() + "\" (an angle curve has times, values, segments and tangents)");
      }
    }
    const auto member = [&](const char* key) -> const json* {
      auto it = value.find(key);
      return it == value.end() ? nullptr : &*it;
    };
    const json* times = member("times");
    const json* values = member("values");
    const json* segments = member("segments");
    if (times == nullptr || values == nullptr || segments == nullptr) {
      return failed(where, std::string("missing \"") + (times == nullptr ? "times" : values == nullptr ? "values" : "segments") + "\" in an angle curve");
    }
    std::vector<double> key_times;
    if (!readTimeArray(*times, child(where, "times"), &key_times)) return false;
    const size_t n = key_times.size();
    std::vector<double> angles(n);
    if (!readNumbers(*values, child(where, "values"), n, angles.data(), "values (one angle per time)")) return false;
    if (!segments->is_string() && !(segments->is_array() && segments->size() == n)) {
      return failed(child(where, "segments"), "segments must be a name or an array with one name per key (" + std::to_string(n) + ")");
    }
    curve->keys.resize(n);
    bool cubic = false;
    for (size_t k = 0; k < n; ++k) {
      CurveKey& key = curve->keys[k];
      key.time = key_times[k];
      key.value = angles[k] * angle_scale_;
      if (!unit_given_) largest_unitless_angle_ = std::max(largest_unitless_angle_, std::fabs(key.value));
      const json& name = segments->is_string() ? *segments : (*segments)[k];
      const std::string at = segments->is_string() ? child(where, "segments") : child(child(where, "segments"), k);
      const std::optional<CurveSegment> segment = name.is_string() ? curveSegmentFromName(name.get<std::string>()) : std::nullopt;
      if (!segment) return failed(at, "a segment is constant, constant-next, linear or cubic, got " + (name.is_string() ? "\"" + name.get<std::string>() + "\"" : typeName(name)));
      key.to_next = *segment;
      cubic = cubic || (*segment == CurveSegment::kCubic && k + 1 < n);
    }
    const json* tangents = member("tangents");
    if (tangents == nullptr) {
      if (cubic) return failed(where, "missing \"tangents\" ([in dt, in angle, out dt, out angle] per key) for cubic segments");
      return true;
    }
    const std::string at = child(where, "tangents");
    if (!tangents->is_array() || tangents->size() != n) return failed(at, "tangents must be an array with one [in dt, in angle, out dt, out angle] per key (" + std::to_string(n) + ")");
    for (size_t k = 0; k < n; ++k) {
      double t[4];
      if (!readNumbers((*tangents)[k], child(at, k), 4, t, "tangent")) return false;
      if (t[0] < 0 || t[2] < 0) return failed(child(at, k), "a tangent's time offset must be >= 0 (in dt, out dt), got " + formatNumber(std::min(t[0], t[2])));
      CurveKey& key = curve->keys[k];
      key.left_dx = t[0];
      key.left_dy = t[1] * angle_scale_;
      key.right_dx = t[2];
      key.right_dy = t[3] * angle_scale_;
    }
    return true;
  }

  // A fixed rotation around the curves, a quaternion [x, y, z, w] (normalised); the identity
  // when absent.
  bool readFixedRotation(const char* key, Quat* q) {
    const json* value = find(key);
    if (value == nullptr) return true;
    double c[4];
    if (!readNumbers(*value, child(pointer_, key), 4, c, key)) return false;
    const Quat raw(c[3], c[0], c[1], c[2]);
    if (quatLength(raw) < 1e-12) return failed(child(pointer_, key), std::string(key) + " has zero length");
    *q = quatNormalize(raw);
    return true;
  }

  bool readTangents() {
    const bool cubic = out_.interpolation == Interpolation::kCubicSpline;
    for (const char* key : {"in_tangents", "out_tangents"}) {
      const json* tangents = find(key);
      const std::string where = child(pointer_, key);
      if (!cubic) {
        if (tangents != nullptr) return failed(where, std::string(key) + " is only for interpolation \"cubicspline\"");
        continue;
      }
      if (tangents == nullptr) return failed(pointer_, std::string("missing \"") + key + "\" for interpolation \"cubicspline\"");
      if (!tangents->is_array() || tangents->size() != out_.times.size()) {
        return failed(where, std::string(key) + " must be an array with one tangent per key (" + std::to_string(out_.times.size()) + ")");
      }
      const bool in = key[0] == 'i';
      const size_t width = out_.path == Path::kRotation ? 4 : static_cast<size_t>(out_.width);
      std::vector<double> numbers(width);
      for (size_t k = 0; k < tangents->size(); ++k) {
        if (!readNumbers((*tangents)[k], child(where, k), width, numbers.data(), "tangent")) return false;
        if (out_.path == Path::kRotation) {
          const Quat t = quaternion_wxyz_ ? Quat(numbers[0], numbers[1], numbers[2], numbers[3])
                                          : Quat(numbers[3], numbers[0], numbers[1], numbers[2]);
          (in ? out_.rotation_in_tangents : out_.rotation_out_tangents).push_back(t);
        } else {
          auto& target = in ? out_.in_tangents : out_.out_tangents;
          target.insert(target.end(), numbers.begin(), numbers.end());
        }
      }
    }
    return true;
  }
};

std::string trackKey(const Track& track) {
  return track.animation + '\x1f' + (track.target.empty() ? "#" + std::to_string(track.node) : track.target) +
         '\x1f' + pathName(track.path);
}

}  // namespace

Result<Clip> readKeyframesJson(const std::string& text, Warnings* warnings) {
  if (Status nul = checkNoNulByte(text); !nul.ok()) return nul;
  if (Status depth = checkJsonDepth(text); !depth.ok()) return depth;
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // nlohmann says "[json.exception.parse_error.101] parse error at line 1, column 2: ...";
    // keep the reason, give the place in our own words.
    const size_t colon = what.find(": ", what.find("column"));
    const std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) return invalidInput("line 1", "the file is empty, expected a JSON object");
    return invalidInput(lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1), "not valid JSON: " + reason);
  } catch (const json::exception& e) {
    // Number overflow ("1e999") carries no position; find the literal it quotes.
    std::string what = e.what();
    const size_t bracket = what.find("] ");
    const std::string reason = bracket == std::string::npos ? what : what.substr(bracket + 2);
    const size_t quote = reason.find('\'');
    size_t at = std::string::npos;
    if (quote != std::string::npos) {
      const size_t end = reason.find('\'', quote + 1);
      at = text.find(reason.substr(quote + 1, end == std::string::npos ? std::string::npos : end - quote - 1));
    }
    return invalidInput(at == std::string::npos ? "" : lineAndColumn(text, at), "not valid JSON: " + reason);
  }
  if (Status unique = checkUniqueKeys(text); !unique.ok()) return unique;
  if (!document.is_object()) return invalidInput("/", "expected a JSON object with \"version\" and \"tracks\", got " + typeName(document));
  for (const auto& item : document.items()) {
    if (item.key() != "version" && item.key() != "tracks" && item.key() != "fps") {
      return invalidInput("/" + item.key(), "unknown key \"" + item.key() + "\"");
    }
  }
  auto version = document.find("version");
  if (version == document.end()) return invalidInput("/", "missing \"version\" (this reader understands version 1)");
  if (!version->is_number_integer() || version->get<int64_t>() != 1) {
    return invalidInput("/version", "unsupported version " + version->dump() + " (this reader understands version 1)");
  }
  std::optional<double> file_fps;
  if (auto fps = document.find("fps"); fps != document.end()) {
    if (!fps->is_number() || !std::isfinite(fps->get<double>()) || fps->get<double>() <= 0) {
      return invalidInput("/fps", "fps must be a positive number");
    }
    file_fps = fps->get<double>();
  }
  auto tracks = document.find("tracks");
  if (tracks == document.end()) return invalidInput("/", "missing \"tracks\"");
  if (!tracks->is_array()) return invalidInput("/tracks", "tracks must be an array, got " + typeName(*tracks));
  Clip clip;
  std::map<std::string, size_t> seen;
  for (size_t n = 0; n < tracks->size(); ++n) {
    const std::string pointer = "/tracks/" + std::to_string(n);
    TrackReader reader((*tracks)[n], pointer, file_fps);
    Result<Track> track = reader.read();
    if (!track.ok()) return track.status();
    // Degrees given without "unit" read as radians: an animation package's 90 becomes 14 turns.
    if (warnings && reader.largestUnitlessAngle() > 2 * kPi) {
      warnings->push_back(pointer + ": angles reach " + formatNumberShort(reader.largestUnitlessAngle()) +
                          " with no \"unit\" and are read as radians; if they are degrees, say \"unit\": \"deg\"");
    }
    auto [it, inserted] = seen.emplace(trackKey(track.value()), n);
    if (!inserted) {
      return invalidInput(pointer, std::string("a second ") + pathName(track.value().path) + " track for the same target in the same animation (first at /tracks/" + std::to_string(it->second) + ")");
    }
    clip.tracks.push_back(std::move(track).value());
  }
  return clip;
}

}  // namespace rotkey::io
