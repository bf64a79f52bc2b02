// libFuzzer target: the BVH reader, then the tracks and skeleton a clip it accepts becomes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rotkey/io/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rotkey::Warnings warnings;
  rotkey::Result<rotkey::io::BvhClip> clip = rotkey::io::readBvh(text, {false}, &warnings);
  if (!clip.ok()) return 0;
  (void)rotkey::io::tracksFromBvh(clip.value(), 0.01);
  (void)rotkey::io::bvhSkeleton(clip.value(), 0.01);
  return 0;
}
