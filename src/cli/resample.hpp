// rotkey resample: every channel onto a grid of times, with a chosen interpolation between the
// input keys, optionally reduced within a tolerance, with a report of the errors.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"

namespace rotkey::cli {

struct ResampleArguments {
  std::string input, output, from, to;
  double fps = 0;
  std::string times;  // --times T0,T1,...
  std::string method;
  double tolerance_deg = 0;  // 0: no reduction
  double tolerance_distance = 0;  // --tolerance-distance D (scene units); 0: none
  double shell = -1;              // --shell S; < 0: derived from the skeleton
  std::string into;               // --into ASSET: JSON tracks applied to an asset's nodes
  std::string report;        // --report FILE|-
  std::string rotation, order, frame, unit;
  bool embed = false;
  bool quantize = false;  // --quantize
  bool compress = false;  // --compress (implies quantize)
  std::string output_interpolation = "linear";  // --output-interpolation linear|cubicspline
  int threads = 0;  // 0: one per core
  bool allow_outside_paths = false;
  std::optional<double> scale;  // --scale, for BVH and FBX input
  bool keep_axes = false;       // --keep-axes, for FBX input
  bool strict = false;          // --strict, for BVH input
};

void setupResample(CLI::App& app, ResampleArguments& options);
int runResample(const ResampleArguments& options, const CommonOptions& common);

}  // namespace rotkey::cli
