// libFuzzer target: the JSON keyframe reader, and what a clip it accepts goes through next
// (expression as glTF quaternions, writing as a GLB and back as JSON, each read again). Any
// crash, sanitizer report, hang or runaway allocation is a bug; errors are the expected outcome
// for most inputs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rotkey/express.hpp"
#include "rotkey/io/json.hpp"
#include "written_reads_again.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotkey::Warnings warnings;
  rotkey::Result<rotkey::Clip> clip = rotkey::io::readKeyframesJson(text, &warnings);
  if (!clip.ok()) return 0;
  rotkey::Clip expressed;
  for (const rotkey::Track& track : clip.value().tracks) {
    expressed.tracks.push_back(rotkey::expressTrack(track, track.format, rotkey::OutputKind::kGltf, 1e-3).track);
  }
  rotkey::fuzz::checkWrittenReadsAgain(expressed, nullptr, clip.value());
  return 0;
}
