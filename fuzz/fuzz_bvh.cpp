// libFuzzer target: the BVH reader, then what a clip it accepts becomes: its tracks and
// skeleton, written as a GLB and as JSON keyframes, each read again. A BVH file's names are
// bytes and reach both writers.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rotkey/express.hpp"
#include "rotkey/io/bvh.hpp"
#include "written_reads_again.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rotkey::Warnings warnings;
  rotkey::Result<rotkey::io::BvhClip> clip = rotkey::io::readBvh(text, {false}, &warnings);
  if (!clip.ok()) return 0;
  const rotkey::Clip tracks = rotkey::io::tracksFromBvh(clip.value(), 0.01);
  const std::shared_ptr<rotkey::io::GltfAsset> skeleton = rotkey::io::bvhSkeleton(clip.value(), 0.01);
  // As convert writes them, within 0.01 rad instead of its 0.01° to keep each run short.
  rotkey::Clip gltf;
  for (const rotkey::Track& track : tracks.tracks) {
    gltf.tracks.push_back(rotkey::expressTrack(track, {}, rotkey::OutputKind::kGltf, 0.01).track);
  }
  rotkey::fuzz::checkWrittenReadsAgain(gltf, skeleton.get(), tracks);
  return 0;
}
