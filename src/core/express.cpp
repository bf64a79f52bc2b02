#include "rotkey/express.hpp"

#include <algorithm>
#include <limits>

namespace rotkey {
namespace {

bool carriesOver(const Track& in, const RotationFormat& format, OutputKind kind) {
  const bool slerp_like_format = in.format.representation == Representation::kQuaternion ||
                                 in.format.representation == Representation::kMatrix;
  switch (in.interpolation) {
    case Interpolation::kStep:
    case Interpolation::kSlerp: return true;
    case Interpolation::kNlerp:
    case Interpolation::kBezier:
    case Interpolation::kSquad: return kind == OutputKind::kKeyframes;
    case Interpolation::kLinear:
      return slerp_like_format || (kind == OutputKind::kKeyframes && format == in.format);
    case Interpolation::kCubicSpline: return format.representation == Representation::kQuaternion;
    // The JSON keyframe format keeps the curves in their own convention (euler-curves).
    case Interpolation::kEulerCurves: return kind == OutputKind::kKeyframes && format == in.format;
  }
  return false;
}

}  // namespace

ExpressedTrack expressTrack(const Track& input, const RotationFormat& requested, OutputKind kind,
                            double tolerance_rad) {
  ExpressedTrack result;
  result.track = input;
  result.min_gimbal_distance_rad = std::numeric_limits<double>::infinity();
  if (input.path != Path::kRotation) return result;

  RotationFormat format = requested;
  if (kind == OutputKind::kGltf) format = RotationFormat{Representation::kQuaternion, {}};
  Track& out = result.track;
  out.format = format;

  if (!carriesOver(input, format, kind)) {
    const RotationCurve curve(input);
    CurveSampler sampler(curve);
    SlerpKeys keys = refineToSlerp(sampler, tolerance_rad);
    result.keys_inserted = true;
    result.inserted = keys.keys_inserted;
    result.max_error_rad = keys.max_error_rad;
    out.interpolation = Interpolation::kSlerp;
    out.times = std::move(keys.times);
    out.rotations = std::move(keys.rotations);
  } else if (input.interpolation == Interpolation::kLinear &&
             (input.format.representation == Representation::kQuaternion ||
              input.format.representation == Representation::kMatrix) &&
             !(format == input.format)) {
    out.interpolation = Interpolation::kSlerp;  // what linear meant for these representations
  }

  const bool keep_as_written =
      format == input.format && !result.keys_inserted &&
      (format.representation != Representation::kQuaternion ||
       input.interpolation == Interpolation::kCubicSpline);
  if (keep_as_written) return result;
  if (format.representation == Representation::kQuaternion) {
    out.parameters.clear();
    // Hermite on components: a key's sign cannot change without changing the curve.
    if (out.interpolation != Interpolation::kCubicSpline) result.sign_flips_fixed = makeSignsContinuous(out.rotations);
    return result;
  }

  const int width = parameterCount(format.representation);
  out.parameters.assign(out.rotations.size() * width, 0.0);
  for (size_t k = 0; k < out.rotations.size(); ++k) {
    const double* previous = k == 0 ? nullptr : &out.parameters[(k - 1) * width];
    const double gimbal = parametersFromQuat(format, out.rotations[k], previous, &out.parameters[k * width]);
    result.min_gimbal_distance_rad = std::min(result.min_gimbal_distance_rad, gimbal);
  }
  return result;
}

}  // namespace rotkey
