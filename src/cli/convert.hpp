// rotkey convert: change format and/or representation without changing what plays.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"

namespace rotkey::cli {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string from, to;
  std::string rotation;  // empty: keep each track's representation
  std::string order;
  std::string frame;
  std::string unit;      // empty: radians
  double tolerance_deg = 0.01;
  std::string into;      // --into ASSET: write the tracks into a copy of this glTF/GLB
  bool embed = false;    // .gltf with data: URIs
  bool quantize = false;  // glTF rotations as normalised SHORT
  bool compress = false;  // glTF animation data in EXT_meshopt_compression (implies quantize)
  bool allow_outside_paths = false;
  std::optional<double> scale;  // --scale, for BVH and FBX input
  bool keep_axes = false;       // --keep-axes, for FBX input
  bool strict = false;          // --strict, for BVH input
};

void setupConvert(CLI::App& app, ConvertOptions& options);
int runConvert(const ConvertOptions& options, const CommonOptions& common);

}  // namespace rotkey::cli
