// A track: the keys of one animated property of one node, and what they mean between keys.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rotkey/anim_curve.hpp"
#include "rotkey/quat.hpp"
#include "rotkey/representation.hpp"

namespace rotkey {

enum class Path { kRotation, kTranslation, kScale, kWeights };

// A stored quaternion further than this from unit length is reported as non-unit (float32
// rounding of a unit quaternion stays within 1e-6; the glTF validator allows 5e-4).
constexpr double kUnitQuaternionSlack = 5e-4;

// How the keys are meant to be played between them.
enum class Interpolation {
  kStep,         // hold each key until the next
  kLinear,       // linear in the track's own representation (interpolateInRepresentation);
                 // for translation, scale and weights, plain linear
  kSlerp,        // short-path slerp (glTF LINEAR for rotations)
  kBezier,       // the quaternion Bézier spline (bezierControls)
  kSquad,        // Shoemake's squad (squadControls)
  kNlerp,        // normalised linear on the short path
  kCubicSpline,  // glTF CUBICSPLINE: Hermite on components with the stored tangents
  kEulerCurves,  // rotations only: Track::euler_curves, each angle its own curve (FBX)
};

struct Track {
  std::string target;     // node name; may be empty when only `node` is known
  int node = -1;          // node index, when the track came from (or goes to) a glTF node
  std::string animation;  // the clip; tracks with equal names form one glTF animation
  // Where the track was read from in a glTF asset (animation and channel index), so writing
  // the asset back keeps each channel in its animation with its extras; -1 otherwise.
  int source_animation = -1;
  int source_channel = -1;
  Path path = Path::kRotation;
  Interpolation interpolation = Interpolation::kSlerp;
  std::vector<double> times;  // seconds, strictly increasing, finite, >= 0

  // Rotation tracks. `format` is how the keys were written; `rotations` has the keys as unit
  // quaternions, signs as written; for every representation but the quaternion, `parameters`
  // keeps them as written too (radians), parameterCount(format) numbers per key. Quaternion
  // tracks leave `parameters` empty: the rotations are the keys (and 10 million of them are
  // 320 MB in double).
  RotationFormat format;
  std::vector<double> parameters;
  std::vector<Quat> rotations;

  // Other paths: `width` numbers per key (3 for translation and scale, the morph target count
  // for weights).
  int width = 0;
  std::vector<double> values;

  // kCubicSpline: the tangents of each key, in the units of the value per second. Rotation
  // tangents are quaternions (not unit); other paths use `width` numbers per key.
  std::vector<Quat> rotation_in_tangents, rotation_out_tangents;
  std::vector<double> in_tangents, out_tangents;

  // kEulerCurves: the curves themselves; `times` holds every angle's key times and `rotations`
  // the curve there (`parameters` stays empty, `format` is the curves' Euler convention).
  std::shared_ptr<const EulerCurves> euler_curves;

  // How the keys were stored, for inspect: "VEC4 FLOAT", "VEC4 SHORT normalized", "JSON euler
  // ZXY"; and how many rotation keys were not unit length (|1 - |q|| > kUnitQuaternionSlack).
  std::string storage;
  int non_unit_keys = 0;

  size_t keyCount() const { return times.size(); }
  // Numbers per key of this path's values: 4 for rotations, `width` otherwise.
  int valueWidth() const { return path == Path::kRotation ? 4 : width; }
};

// What a clip file holds: tracks, plus (from glTF) the asset they belong to.
struct Clip {
  std::vector<Track> tracks;
};

// A track with the same identity (target, node, animation, path, origin) and no keys.
Track emptyLike(const Track& track);

const char* pathName(Path path);
const char* interpolationName(Interpolation interpolation);

}  // namespace rotkey
