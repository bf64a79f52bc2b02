#include "write_ahead.hpp"

#include <algorithm>
#include <cstring>

namespace rotkey::cli {

std::unique_ptr<WriteAhead> WriteAhead::open(const Clip& shapes, std::vector<std::shared_ptr<const std::vector<float>>> times,
                                             const OutputRequest& request) {
  const bool binary = request.format == io::Format::kGlb;
  if (!binary && request.format != io::Format::kGltf) return nullptr;
  if (request.path == "-" || (!binary && request.embed) || !io::PendingOutputs::canWriteAhead(request.path)) return nullptr;
  std::unique_ptr<WriteAhead> ahead(new WriteAhead());
  std::vector<io::GltfKeys> keys(shapes.tracks.size());
  for (size_t n = 0; n < shapes.tracks.size(); ++n) {
    ahead->floats_.push_back(times[n]->size() * static_cast<size_t>(shapes.tracks[n].valueWidth()));
    keys[n].times = times[n];
    keys[n].values_later = ahead->floats_.back();
  }
  // The asset is shared, not handed over: its buffers are still to be read.
  const io::GltfWriteOptions options{request.path, binary, request.embed};
  Result<std::vector<io::OutputFile>> files = io::writeGltf(shapes, std::move(keys), request.asset, options, &ahead->warnings_, &ahead->places_);
  if (!files.ok()) return nullptr;
  Result<std::unique_ptr<io::PendingOutputs>> pending = io::PendingOutputs::open(files.value());
  if (!pending.ok()) return nullptr;  // the usual path meets the same refusal, and says so
  ahead->files_ = std::move(pending).value();
  ahead->times_ = std::move(times);
  ahead->shapes_ = shapes.tracks;
  ahead->put_.assign(shapes.tracks.size(), 0);
  return ahead;
}

bool WriteAhead::put(size_t n, const Track& shape, const io::GltfKeys& keys) {
  if (failed_ || keys.times != times_[n] || keys.values.size() != floats_[n] || !io::sameGltfChannel(shapes_[n], shape)) return false;
  if (places_[n] && !files_->fill(places_[n]->file, places_[n]->piece, keys.values.data()).ok()) {
    failed_ = true;
    return false;
  }
  put_[n] = 1;
  return true;
}

bool WriteAhead::complete() const {
  return std::all_of(put_.begin(), put_.end(), [](char put) { return put != 0; });
}

Result<io::GltfKeys> WriteAhead::takeBack(size_t n, io::GltfKeys kept) const {
  if (!put_[n]) return kept;
  io::GltfKeys keys{times_[n], std::vector<float>(floats_[n])};
  if (places_[n]) {
    Result<std::vector<unsigned char>> bytes = files_->readBack(places_[n]->file, places_[n]->piece);
    if (!bytes.ok()) return bytes.status();
    std::memcpy(keys.values.data(), bytes.value().data(), bytes.value().size());
  }
  return keys;
}

}  // namespace rotkey::cli
