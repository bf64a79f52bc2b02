// The --report JSON of resample (docs/cli.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotkey/resample.hpp"
#include "rotkey/track.hpp"

namespace rotkey::cli {

struct ChannelReport {
  const Track* track;  // the input track
  ResampleReport report;
  std::optional<double> max_world_error;  // --tolerance-distance: the bound for its node
};

// {"channels":[{"target", "node", "animation", "path", "keys_in", "keys_out", "max_error_deg",
// "rms_error_deg" (rotations; other paths "max_distance", "rms_distance" in their own units),
// "sign_flips_fixed", "segments_split", "warnings", and with --tolerance-distance
// "max_world_error"}], "max_world_error"}, one channel per line. World errors are rounded up.
std::string reportJson(const std::vector<ChannelReport>& channels, std::optional<double> max_world_error = std::nullopt);

}  // namespace rotkey::cli
