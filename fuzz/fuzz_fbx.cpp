// libFuzzer target: the FBX reader (ufbx under rotkey's limits), then what a scene it accepts
// becomes: its tracks and skeleton, written as a GLB and as JSON keyframes, each read again.
// FBX names are UTF-8 from ufbx and reach both writers.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rotkey/express.hpp"
#include "rotkey/io/fbx.hpp"
#include "written_reads_again.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  rotkey::Warnings warnings;
  rotkey::Result<rotkey::io::FbxScene> scene = rotkey::io::readFbx(bytes, &warnings);
  if (!scene.ok()) return 0;
  rotkey::Result<rotkey::io::FbxInput> input = rotkey::io::tracksFromFbx(scene.value(), {}, &warnings);
  if (!input.ok()) return 0;
  // As convert writes them, within 0.01 rad instead of its 0.01° to keep each run short.
  // JSON keys cannot hold per-angle curves either: they get slerp keys too.
  rotkey::Clip gltf, json;
  for (const rotkey::Track& track : input.value().clip.tracks) {
    gltf.tracks.push_back(rotkey::expressTrack(track, {}, rotkey::OutputKind::kGltf, 0.01).track);
    json.tracks.push_back(rotkey::expressTrack(track, track.format, rotkey::OutputKind::kKeyframes, 0.01).track);
  }
  rotkey::fuzz::checkWrittenReadsAgain(gltf, input.value().asset.get(), json);
  return 0;
}
