// libFuzzer target: resampling what the JSON keyframe reader accepts, the core math under hostile
// numbers (huge and tiny times, half turns, near-zero rotations). The input's last byte picks the
// method, rate, tolerances, LINEAR or CUBICSPLINE output and whether the errors are measured, so
// one corpus covers them all;
// grids are capped small to keep each run fast (the CLI refuses grids above kMaxGridTimes).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "rotkey/io/json.hpp"
#include "rotkey/resample.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t choice = data[size - 1];
  const std::string text(reinterpret_cast<const char*>(data), size - 1);
  rotkey::Warnings warnings;
  rotkey::Result<rotkey::Clip> clip = rotkey::io::readKeyframesJson(text, &warnings);
  if (!clip.ok()) return 0;
  using rotkey::Interpolation;
  static const std::optional<Interpolation> kMethods[] = {std::nullopt,          Interpolation::kStep,   Interpolation::kSlerp, Interpolation::kNlerp,
                                                          Interpolation::kBezier, Interpolation::kSquad, Interpolation::kLinear};
  rotkey::ResampleOptions options;
  options.method = kMethods[choice % 7];
  if (choice & 0x10) options.tolerance_rad = 0.01, options.tolerance_distance = 0.01;
  options.cubic_spline = (choice & 0x08) != 0;
  options.float32_times = (choice & 0x20) != 0;
  options.measure = (choice & 0x80) == 0;  // unmeasured, a tolerance's reduction skips some looks
  const double fps = (choice & 0x40) ? 30.0 : 7.0;
  for (const rotkey::Track& track : clip.value().tracks) {
    if (rotkey::uniformGridSize(track.times.front(), track.times.back(), fps) > 4096) continue;
    std::vector<double> grid = rotkey::uniformGrid(track.times.front(), track.times.back(), fps);
    if (options.float32_times) rotkey::roundToFloat32(grid);
    (void)rotkey::resampleTrack(track, grid, options);
  }
  return 0;
}
