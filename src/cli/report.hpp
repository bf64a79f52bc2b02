// The --report JSON of resample (docs/cli.md).
#pragma once

#include <string>
#include <vector>

#include "rotkey/resample.hpp"
#include "rotkey/track.hpp"

namespace rotkey::cli {

struct ChannelReport {
  const Track* track;  // the input track
  ResampleReport report;
};

// {"channels":[{"target", "node", "animation", "path", "keys_in", "keys_out", "max_error_deg",
// "rms_error_deg" (rotations; other paths "max_distance", "rms_distance" in their own units),
// "sign_flips_fixed", "segments_split", "warnings"}]}, one channel per line.
std::string reportJson(const std::vector<ChannelReport>& channels);

}  // namespace rotkey::cli
