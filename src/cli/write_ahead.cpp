#include "write_ahead.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>

#include "rotkey/io/glb.hpp"

namespace rotkey::cli {
namespace {

constexpr size_t kGlbHeadBytes = 12 + 8 + 8;  // the header, and the JSON's and BIN's chunk headers

}  // namespace

std::optional<WriteAhead::Plan> WriteAhead::plan(const Clip& shapes, const std::vector<std::shared_ptr<const std::vector<float>>>& times,
                                                 const OutputRequest& request) {
  const bool binary = request.format == io::Format::kGlb;
  if (!binary && (request.format != io::Format::kGltf || request.embed || request.path == "-")) return std::nullopt;
  if (shapes.tracks.empty()) return std::nullopt;
  std::vector<io::GltfKeys> keys(shapes.tracks.size());
  for (size_t n = 0; n < shapes.tracks.size(); ++n) {
    keys[n].times = times[n];
    keys[n].values_later = times[n]->size() * static_cast<size_t>(shapes.tracks[n].valueWidth());
  }
  // The asset is shared, not handed over: its buffers are still to be read.
  const io::GltfWriteOptions options{request.path, binary, request.embed};
  Plan plan;
  std::vector<std::optional<io::GltfPlace>> places;
  Result<std::vector<io::OutputFile>> files = io::writeGltf(shapes, std::move(keys), request.asset, options, &plan.warnings, &places);
  if (!files.ok()) return std::nullopt;
  const io::OutputFile& out = files.value().front();  // the GLB, or the .bin (before its .gltf)
  const uint64_t binary_bytes = std::accumulate(out.tail.begin(), out.tail.end(), uint64_t(0), [](uint64_t sum, const io::SharedBytes& piece) { return sum + piece.size(); });
  if (binary_bytes < kMinBinaryBytes) return std::nullopt;
  for (size_t n = 0; n < places.size(); ++n) {
    if (!places[n] || places[n]->file != 0 || places[n]->piece == 0) return std::nullopt;  // a track without values
    plan.order.push_back(n);
  }
  std::sort(plan.order.begin(), plan.order.end(), [&](size_t a, size_t b) { return places[a]->piece < places[b]->piece; });
  // The first track's times are new, the view just before its values.
  const size_t first_times = places[plan.order.front()]->piece - 1;
  if (out.tail[first_times].size() != times[plan.order.front()]->size() * sizeof(float)) return std::nullopt;
  for (size_t p = 0; p < first_times; ++p) plan.first_offset += out.tail[p].size();
  plan.binary_path = out.path;
  plan.files = std::move(files).value();
  if (binary) {
    // The head again with the reserve, as the writer makes it given glb_json_bytes: its JSON
    // (and the few spaces after it) padded with spaces.
    std::string& head = plan.files.front().bytes;
    plan.glb_json_bytes = head.size() - kGlbHeadBytes + kJsonRoomPerTrack * shapes.tracks.size();
    head = io::makeGlbHead(head.substr(20, head.size() - kGlbHeadBytes), binary_bytes, plan.glb_json_bytes);
  }
  plan.shapes = shapes.tracks;
  plan.times = times;
  return plan;
}

std::unique_ptr<WriteAhead> WriteAhead::open(Plan plan, const OutputRequest& request) {
  if (!io::PendingOutputs::canWriteAhead(request.path) || !io::PendingOutputs::canWriteAhead(plan.binary_path)) return nullptr;
  Result<std::unique_ptr<io::PendingOutputs>> file = io::PendingOutputs::openEmpty({plan.binary_path});
  if (!file.ok()) return nullptr;  // the usual path meets the same refusal, and says so
  std::unique_ptr<WriteAhead> ahead(new WriteAhead());
  ahead->file_ = std::move(file).value();
  ahead->base_ = plan.glb_json_bytes > 0 ? kGlbHeadBytes + plan.glb_json_bytes : 0;
  ahead->end_ = plan.first_offset;
  ahead->keys_.resize(plan.order.size());
  ahead->given_.assign(plan.order.size(), 0);
  ahead->as_planned_.assign(plan.order.size(), 0);
  ahead->written_.resize(plan.order.size());
  ahead->plan_ = std::move(plan);
  return ahead;
}

void WriteAhead::put(size_t n, const Track& shape, io::GltfKeys keys) {
  const Track& planned = plan_.shapes[n];
  const bool as_planned = keys.times == plan_.times[n] && keys.values.size() == plan_.times[n]->size() * static_cast<size_t>(planned.valueWidth()) &&
                          planned.width == shape.width && io::sameGltfChannel(planned, shape);
  std::vector<Pending> pending;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    as_planned_[n] = as_planned;
    keys_[n] = std::move(keys);
    given_[n] = 1;
    while (next_ < plan_.order.size() && given_[plan_.order[next_]]) place(plan_.order[next_++], pending);
    if (!failed_.ok()) return;
  }
  for (const Pending& write : pending) {
    Status written = file_->writeAt(0, base_ + write.offset, write.data, write.floats * sizeof(float));
    if (written.ok()) continue;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (failed_.ok()) failed_ = written;
    return;
  }
}

std::optional<uint64_t> WriteAhead::knownTimes(io::GltfKeys& keys) const {
  if (auto it = times_by_address_.find(keys.times.get()); it != times_by_address_.end()) return it->second;
  if (keys.times_hash == 0) keys.times_hash = io::hashGltfTimes(*keys.times);  // once a list: the writer takes it
  auto same_hash = times_by_hash_.find(keys.times_hash);
  if (same_hash == times_by_hash_.end()) return std::nullopt;
  for (const auto& [times, offset] : same_hash->second) {
    if (*times == *keys.times) return offset;
  }
  return std::nullopt;
}

void WriteAhead::place(size_t t, std::vector<Pending>& pending) {
  io::GltfKeys& keys = keys_[t];
  Written& written = written_[t];
  // As the writer's timesAccessor finds a list again: by address, then by content.
  if (const std::optional<uint64_t> known = knownTimes(keys)) {
    written.times = *known;
  } else {
    written.times = end_;
    written.times_new = true;
    pending.push_back({end_, keys.times->data(), keys.times->size(), {}});
    end_ += keys.times->size() * sizeof(float);
    times_by_hash_[keys.times_hash].emplace_back(keys.times.get(), written.times);
  }
  times_by_address_.emplace(keys.times.get(), written.times);
  written.values = end_;
  written.floats = keys.values.size();
  Pending values{end_, keys.values.data(), written.floats, std::move(keys.values)};  // the buffer moves with the vector
  pending.push_back(std::move(values));
  keys.values = std::vector<float>();
  end_ += written.floats * sizeof(float);
}

bool WriteAhead::asPlanned() const {
  return std::all_of(as_planned_.begin(), as_planned_.end(), [](char planned) { return planned != 0; });
}

std::vector<io::GltfKeys> WriteAhead::laterKeys() const {
  std::vector<io::GltfKeys> later(keys_.size());
  for (size_t n = 0; n < keys_.size(); ++n) {
    later[n].times = keys_[n].times;
    later[n].times_hash = keys_[n].times_hash;
    later[n].values_later = written_[n].floats;
  }
  return later;
}

Result<bool> WriteAhead::commit(const std::vector<io::OutputFile>& files, const std::vector<io::OutputFile>& more) {
  if (!failed_.ok()) return failed_;
  if (next_ != plan_.order.size()) return Status{Code::kUsage, "", "internal: an output committed before all its channels were given"};
  const io::OutputFile& out = files.front();
  if (out.path != plan_.binary_path || out.bytes.size() != base_) return false;  // a JSON beyond its reserve
  // What is in the file where, relative to the binary: each track's values (no data of their
  // own in the layout) and the new lists of times.
  std::unordered_map<uint64_t, std::pair<const void*, size_t>> in_file;
  for (size_t t = 0; t < written_.size(); ++t) {
    if (written_[t].times_new) in_file[written_[t].times] = {keys_[t].times->data(), keys_[t].times->size() * sizeof(float)};
    in_file[written_[t].values] = {nullptr, written_[t].floats * sizeof(float)};
  }
  const auto written = [&](size_t p, uint64_t offset) {
    const io::SharedBytes& piece = out.tail[p];
    auto it = in_file.find(offset - base_);
    return it != in_file.end() && it->second.second == piece.size() && it->second.first == (piece.isPlace() ? nullptr : piece.data());
  };
  uint64_t offset = out.bytes.size();
  for (size_t p = 0; p < out.tail.size(); offset += out.tail[p++].size()) {
    if (out.tail[p].isPlace() && !written(p, offset)) return false;
  }
  if (Status laid = file_->layOut(0, out, written); !laid.ok()) return laid;
  std::vector<io::OutputFile> rest(files.begin() + 1, files.end());  // a .gltf beside its .bin
  rest.insert(rest.end(), more.begin(), more.end());
  if (Status committed = file_->commit(rest); !committed.ok()) return committed;
  return true;
}

Result<std::vector<io::GltfKeys>> WriteAhead::takeBack() const {
  std::vector<io::GltfKeys> keys = laterKeys();
  for (size_t n = 0; n < keys.size(); ++n) {
    Result<std::vector<unsigned char>> bytes = file_->readAt(0, base_ + written_[n].values, written_[n].floats * sizeof(float));
    if (!bytes.ok()) return bytes.status();
    keys[n].values.resize(written_[n].floats);
    std::memcpy(keys[n].values.data(), bytes.value().data(), bytes.value().size());
    keys[n].values_later = 0;
  }
  return keys;
}

}  // namespace rotkey::cli
