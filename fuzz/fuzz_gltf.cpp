// libFuzzer target: the glTF/GLB reader (tinygltf and rotkey's own checks), then writing the
// asset back as a GLB and its clip as JSON, each read again. Inputs starting "glTF" are read as
// GLB, others as .gltf JSON. The input lives in a folder that does not exist, so buffer URIs
// never reach real files. An asset that reads is read again as resample reads it, keys
// deferred and made sign-continuous as they are read: anything but the same keys and sign
// report aborts.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "rotkey/interpolate.hpp"
#include "rotkey/io/gltf.hpp"
#include "written_reads_again.hpp"

namespace {

void checkDeferredReading(const uint8_t* data, size_t size, rotkey::io::GltfReadOptions options, const rotkey::Clip& eager) {
  options.defer_values = true;
  rotkey::Result<rotkey::io::GltfInput> deferred = rotkey::io::readGltf(rotkey::io::SharedBytes(std::vector<unsigned char>(data, data + size)), options);
  if (!deferred.ok() || deferred.value().clip.tracks.size() != eager.tracks.size()) std::abort();
  for (size_t n = 0; n < eager.tracks.size(); ++n) {
    rotkey::Track& track = deferred.value().clip.tracks[n];
    std::optional<rotkey::SignReport> signs;
    if (!rotkey::io::readDeferredKeys(*deferred.value().asset, track, &signs).ok()) std::abort();
    if (!signs) continue;
    std::vector<rotkey::Quat> fixed = eager.tracks[n].rotations;
    const rotkey::SignReport report = rotkey::makeSignsContinuousReporting(fixed);
    if (track.rotations != fixed || track.times != eager.tracks[n].times || signs->flips != report.flips || signs->negated != report.negated ||
        signs->first_half_turn != report.first_half_turn || signs->wide_segments != report.wide_segments) {
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<unsigned char> bytes(data, data + size);
  rotkey::io::GltfReadOptions options;
  options.binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  options.path = options.binary ? "/nonexistent-rotkey-fuzz/in.glb" : "/nonexistent-rotkey-fuzz/in.gltf";
  options.max_buffer_bytes = size_t(64) << 20;
  rotkey::Result<rotkey::io::GltfInput> input = rotkey::io::readGltf(rotkey::io::SharedBytes(std::move(bytes)), options);
  if (!input.ok()) return 0;
  checkDeferredReading(data, size, options, input.value().clip);
  rotkey::fuzz::checkWrittenReadsAgain(input.value().clip, input.value().asset.get(), input.value().clip);
  return 0;
}
