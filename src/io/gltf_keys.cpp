#include <cstring>

#include "rotkey/interpolate.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/io/xyzw.hpp"
#include "rotkey/number_format.hpp"

namespace rotkey::io {

Result<std::shared_ptr<const std::vector<float>>> encodeGltfTimes(const std::vector<double>& seconds, const std::string& name) {
  auto floats = std::make_shared<std::vector<float>>(seconds.size());
  std::vector<float>& times = *floats;
  for (size_t k = 0; k < times.size(); ++k) {
    times[k] = static_cast<float>(seconds[k]);
    if (k > 0 && !(times[k] > times[k - 1])) {
      return invalidInput("", name + ": times " + formatNumber(seconds[k - 1]) + " and " + formatNumber(seconds[k]) +
                                  " are the same in glTF's float32");
    }
  }
  return std::shared_ptr<const std::vector<float>>(std::move(floats));
}

uint64_t hashGltfTimes(const std::vector<float>& times) {
  // 0 and −0 compare equal, so both hash as 0 (times are never NaN).
  auto bits = [](float t) {
    uint32_t b = 0;
    std::memcpy(&b, &t, sizeof b);
    return t != 0 ? b : 0u;
  };
  // Four interleaved FNV-1a streams, so that each multiply need not wait for the one before.
  constexpr uint64_t kBasis = 1469598103934665603ull, kPrime = 1099511628211ull;
  uint64_t lanes[4] = {kBasis, kBasis ^ 1, kBasis ^ 2, kBasis ^ 3};
  size_t k = 0;
  for (; k + 4 <= times.size(); k += 4) {
    for (int lane = 0; lane < 4; ++lane) lanes[lane] = (lanes[lane] ^ bits(times[k + lane])) * kPrime;
  }
  for (; k < times.size(); ++k) lanes[0] = (lanes[0] ^ bits(times[k])) * kPrime;
  uint64_t hash = times.size();
  for (uint64_t lane : lanes) hash = (hash ^ lane) * kPrime;
  return hash | 1;  // never 0, which says "not known" (GltfKeys::times_hash)
}

namespace {

// a == b, mostly by comparing bytes: times that are the same are the same doubles, but for
// a zero's sign.
bool sameTimes(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  return a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0 || a == b;
}

}  // namespace

Result<GltfKeys> encodeGltfKeys(const Track& track, const SharedGltfTimes* shared) {
  GltfKeys keys;
  if (shared != nullptr && sameTimes(track.times, shared->seconds)) {
    keys.times = shared->floats;
  } else {
    Result<std::shared_ptr<const std::vector<float>>> times = encodeGltfTimes(track.times, "\"" + track.target + "\" " + pathName(track.path));
    if (!times.ok()) return times.status();
    keys.times = std::move(times).value();
    keys.times_hash = hashGltfTimes(*keys.times);  // while they are in cache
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
        prefetchKeysAfter(track.rotations, k);
        const Quat& q = track.rotations[k];
        xyzwFromQuat(q * (1 / quatLength(q)), p), p += 4;  // normalised, with one division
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
