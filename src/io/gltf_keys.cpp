#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "rotkey/interpolate.hpp"
#include "gltf_layout.hpp"
#include "gltf_meshopt.hpp"
#include "rotkey/io/xyzw.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/platform/memory.hpp"
#include "rotkey/snorm16.hpp"

namespace rotkey::io {
namespace {

// glTF stores float32: a number past its range would be stored as infinity, which no accessor
// may hold (the validator's ACCESSOR_INVALID_FLOAT) and no player can play.
constexpr double kFloat32Max = std::numeric_limits<float>::max();
bool fitsFloat32(double v) { return std::fabs(v) <= kFloat32Max; }

Status pastFloat32(const std::string& name, const Track& track, size_t k, const std::string& what, double v) {
  return invalidInput("", name + ": key " + std::to_string(k) + " (at " + formatNumber(track.times[k]) + " s) has " + what + " of " + formatNumber(v) +
                              ", past the largest number glTF's float32 holds (" + formatNumberShort(kFloat32Max) + ")");
}

// The first of a track's values or tangents past float32, as an error naming its key.
Status checkFitsFloat32(const Track& track, const std::string& name) {
  const size_t w = static_cast<size_t>(track.width);
  const std::pair<const std::vector<double>*, const char*> lists[] = {{&track.values, "a value"}, {&track.in_tangents, "an in-tangent"}, {&track.out_tangents, "an out-tangent"}};
  for (const auto& [numbers, what] : lists) {
    for (size_t i = 0; i < numbers->size(); ++i) {
      if (!fitsFloat32((*numbers)[i])) return pastFloat32(name, track, i / std::max<size_t>(w, 1), what, (*numbers)[i]);
    }
  }
  const std::pair<const std::vector<Quat>*, const char*> tangents[] = {{&track.rotation_in_tangents, "an in-tangent"}, {&track.rotation_out_tangents, "an out-tangent"}};
  for (const auto& [quats, what] : tangents) {
    for (size_t k = 0; k < quats->size(); ++k) {
      for (double v : {(*quats)[k].w, (*quats)[k].x, (*quats)[k].y, (*quats)[k].z}) {
        if (!fitsFloat32(v)) return pastFloat32(name, track, k, what, v);
      }
    }
  }
  return Status::success();
}

}  // namespace

Result<std::shared_ptr<const std::vector<float>>> encodeGltfTimes(const std::vector<double>& seconds, const std::string& name) {
  auto floats = std::make_shared<std::vector<float>>(seconds.size());
  std::vector<float>& times = *floats;
  for (size_t k = 0; k < times.size(); ++k) {
    if (!fitsFloat32(seconds[k])) {
      return invalidInput("", name + ": key " + std::to_string(k) + " is at " + formatNumber(seconds[k]) + " s, past the largest number glTF's float32 holds (" +
                                  formatNumberShort(kFloat32Max) + ")");
    }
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

std::optional<RotationStorage> rotationStorage(const GltfWriteOptions& options) {
  if (options.compress) {
    RotationStorage storage;
    for (int bits = 8; bits <= 16; ++bits) storage.precisions.push_back(bits);
    storage.decoded = meshoptQuatRoundTrip;
    storage.stored_bytes = [](const Track& keys, int bits, bool with_times) {
      const std::vector<int16_t> filtered = filterMeshoptQuaternions(xyzwFloats(keys.rotations).data(), keys.rotations.size(), bits);
      size_t bytes = encodeMeshoptAttributes(reinterpret_cast<const unsigned char*>(filtered.data()), keys.rotations.size(), 4 * sizeof(int16_t)).size();
      if (with_times) {
        std::vector<float> times;
        for (double t : keys.times) times.push_back(static_cast<float>(t));
        bytes += encodeMeshoptAttributes(reinterpret_cast<const unsigned char*>(times.data()), times.size(), sizeof(float)).size();
      }
      return bytes;
    };
    return storage;
  }
  if (options.quantize_rotations) {
    const auto decoded = [](const std::vector<Quat>& units, int, std::vector<Quat>& out) {
      out.resize(units.size());
      std::transform(units.begin(), units.end(), out.begin(), storedAsSnorm16);
    };
    return RotationStorage{{16}, decoded, nullptr};
  }
  return std::nullopt;
}

std::optional<VectorStorage> vectorStorage(const GltfWriteOptions& options) {
  if (!options.compress) return std::nullopt;
  VectorStorage storage;
  for (int bits = 8; bits <= 24; ++bits) storage.precisions.push_back(bits);
  storage.decoded = meshoptExponentialRoundTrip;
  return storage;
}

bool storesShorts(const Track& track, const GltfWriteOptions& options) {
  if (!options.quantize_rotations) return false;
  // Weights only where their values fit: a track without them is written as float32.
  return (track.path == Path::kRotation && track.interpolation != Interpolation::kCubicSpline) || weightsFitSnorm16(track);
}

Result<GltfKeys> encodeGltfKeys(const Track& track, const SharedGltfTimes* shared, bool shorts, int filter_bits) {
  GltfKeys keys;
  const auto name = [&track] { return "\"" + track.target + "\" " + pathName(track.path); };
  // Values and tangents; unit rotations always fit, and are not looked at.
  if (Status fits = checkFitsFloat32(track, name()); !fits.ok()) return fits;
  if (shared != nullptr && sameTimes(track.times, shared->seconds)) {
    keys.times = shared->floats;
  } else {
    Result<std::shared_ptr<const std::vector<float>>> times = encodeGltfTimes(track.times, name());
    if (!times.ok()) return times.status();
    keys.times = std::move(times).value();
    keys.times_hash = hashGltfTimes(*keys.times);  // while they are in cache
  }
  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  if (shorts && filter_bits > 0) {
    // Float32 unit keys through meshoptimizer's QUATERNION filter.
    keys.filter_bits = filter_bits;
    std::vector<float> xyzw(track.keyCount() * 4);
    float* p = xyzw.data();
    for (const Quat& q : track.rotations) xyzwFromQuat(q * (1 / quatLength(q)), p), p += 4;
    keys.shorts = filterMeshoptQuaternions(xyzw.data(), track.keyCount(), filter_bits);
    return keys;
  }
  if (filter_bits > 0 && !cubic && (track.path == Path::kTranslation || track.path == Path::kScale)) {
    keys.filter_bits = filter_bits;
    const std::vector<float> xyz(track.values.begin(), track.values.end());
    keys.exponential = filterMeshoptExponential(xyz.data(), track.keyCount(), filter_bits);
    return keys;
  }
  if (shorts && track.path == Path::kWeights) {
    keys.shorts.reserve(track.values.size());
    for (double v : track.values) keys.shorts.push_back(snorm16(v));
    return keys;
  }
  if (shorts) {
    // Each component as glTF rounds it (x, y, z, w); the keys are unit or storedAsSnorm16's.
    keys.shorts.resize(track.keyCount() * 4);
    int16_t* p = keys.shorts.data();
    for (const Quat& q : track.rotations) {
      const double length = quatLength(q);
      const Quat unit = std::fabs(length - 1) < 4.0 / 32767 ? q : q * (1 / length);  // stored keys stay as they are
      for (double c : {unit.x, unit.y, unit.z, unit.w}) *p++ = snorm16(c);
    }
    return keys;
  }
  if (track.path == Path::kRotation) {
    keys.values.resize(track.keyCount() * 4 * (cubic ? 3 : 1));
    float* p = keys.values.data();
    for (size_t k = 0; k < track.keyCount(); ++k) {
      if (cubic) {
        xyzwFromQuat(track.rotation_in_tangents[k], p), p += 4;
        xyzwFromQuat(track.rotations[k], p), p += 4;
        xyzwFromQuat(track.rotation_out_tangents[k], p), p += 4;
      } else {
        platform::prefetchAfter(track.rotations, k);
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
