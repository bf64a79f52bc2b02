#include "rotkey/io/gltf.hpp"
#include "rotkey/io/xyzw.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::io {

Result<GltfKeys> encodeGltfKeys(const Track& track) {
  GltfKeys keys;
  keys.times.resize(track.times.size());
  for (size_t k = 0; k < keys.times.size(); ++k) {
    keys.times[k] = static_cast<float>(track.times[k]);
    if (k > 0 && !(keys.times[k] > keys.times[k - 1])) {
      return invalidInput("", "\"" + track.target + "\" " + pathName(track.path) + ": times " + formatNumber(track.times[k - 1]) + " and " +
                                  formatNumber(track.times[k]) + " are the same in glTF's float32");
    }
  }
  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  if (track.path == Path::kRotation) {
    keys.values.resize(track.keyCount() * 4 * (cubic ? 3 : 1));
    float* p = keys.values.data();
    for (size_t k = 0; k < track.keyCount(); ++k) {
      if (cubic) {
        xyzwFromQuat(track.rotation_in_tangents[k], p), p += 4;
        xyzwFromQuat(track.rotations[k], p), p += 4;
        xyzwFromQuat(track.rotation_out_tangents[k], p), p += 4;
      } else {
        xyzwFromQuat(quatNormalize(track.rotations[k]), p), p += 4;
      }
    }
    return keys;
  }
  const size_t w = static_cast<size_t>(track.width);
  keys.values.reserve(track.keyCount() * w * (cubic ? 3 : 1));
  for (size_t k = 0; k < track.keyCount(); ++k) {
    if (cubic) for (size_t c = 0; c < w; ++c) keys.values.push_back(static_cast<float>(track.in_tangents[k * w + c]));
    for (size_t c = 0; c < w; ++c) keys.values.push_back(static_cast<float>(track.values[k * w + c]));
    if (cubic) for (size_t c = 0; c < w; ++c) keys.values.push_back(static_cast<float>(track.out_tangents[k * w + c]));
  }
  return keys;
}

}  // namespace rotkey::io
