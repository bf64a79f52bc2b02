#include "rotkey/track.hpp"

namespace rotkey {

Track emptyLike(const Track& track) {
  Track out;
  out.target = track.target;
  out.node = track.node;
  out.animation = track.animation;
  out.source_animation = track.source_animation;
  out.source_channel = track.source_channel;
  out.path = track.path;
  out.interpolation = track.interpolation;
  out.format = track.format;
  out.width = track.width;
  out.storage = track.storage;
  out.euler_curves = track.euler_curves;
  return out;
}

const char* pathName(Path path) {
  switch (path) {
    case Path::kRotation: return "rotation";
    case Path::kTranslation: return "translation";
    case Path::kScale: return "scale";
    case Path::kWeights: return "weights";
  }
  return "";
}

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::kStep: return "step";
    case Interpolation::kLinear: return "linear";
    case Interpolation::kSlerp: return "slerp";
    case Interpolation::kBezier: return "bezier";
    case Interpolation::kSquad: return "squad";
    case Interpolation::kNlerp: return "nlerp";
    case Interpolation::kCubicSpline: return "cubicspline";
    case Interpolation::kEulerCurves: return "euler-curves";
  }
  return "";
}

}  // namespace rotkey
