#include "rotkey/io/gltf_stream_writer.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <mutex>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "gltf_layout.hpp"

namespace rotkey::io {
namespace {

// The output laid out before the work, from the tracks as they would be with one key a grid time.
struct Plan {
  std::vector<size_t> order;  // the tracks as the layout puts their keys
  uint64_t first_offset = 0;  // in the binary, of the first track's times
  size_t glb_json_bytes = 0;  // the JSON's reserve (GLB)
  std::string binary_path;    // the file the binary is in
  // The output as planned, with the reserve: the output itself when every track comes out so
  // (no split interval, no tolerance).
  std::vector<OutputFile> files;
  Warnings warnings;
  std::vector<Track> shapes;
  std::vector<std::shared_ptr<const std::vector<float>>> times;
};

// The plan for the output of `shapes` with keys at `times`; none for an output written after
// the work (an embedded binary, one under kMinBinaryBytes, a layout the writer refuses).
std::optional<Plan> planLayout(const Clip& shapes, const std::vector<std::shared_ptr<const std::vector<float>>>& times, const GltfAsset* base,
                               const GltfWriteOptions& options) {
  if (shapes.tracks.empty() || options.compress || (!options.binary && (options.embed || options.output_path == "-"))) return std::nullopt;
  assert(times.size() == shapes.tracks.size());
  std::vector<GltfKeys> keys(shapes.tracks.size());
  for (size_t n = 0; n < shapes.tracks.size(); ++n) {
    keys[n].times = times[n];
    keys[n].reserved_shorts = storesShorts(shapes.tracks[n], options);
    const size_t number_bytes = keys[n].reserved_shorts ? sizeof(int16_t) : sizeof(float);
    keys[n].reserved_bytes = times[n]->size() * static_cast<size_t>(shapes.tracks[n].valueWidth()) * number_bytes;
  }
  Plan plan;
  // The asset is not handed over: its buffers are still to be read.
  Result<GltfLayout> laid_out = layOutGltf(shapes, std::move(keys), base, nullptr, options, &plan.warnings);
  if (!laid_out.ok()) return std::nullopt;
  GltfLayout& layout = laid_out.value();
  if (layout.binary_bytes < GltfStreamWriter::kMinBinaryBytes) return std::nullopt;
  for (size_t n = 0; n < layout.later_pieces.size(); ++n) {
    if (!layout.later_pieces[n] || *layout.later_pieces[n] == 0) return std::nullopt;  // a track without values
    plan.order.push_back(n);
  }
  std::sort(plan.order.begin(), plan.order.end(), [&](size_t a, size_t b) { return *layout.later_pieces[a] < *layout.later_pieces[b]; });
  // The first track's times are new, the view just before its values.
  const size_t first_times = *layout.later_pieces[plan.order.front()] - 1;
  if (layout.binary[first_times].size() != times[plan.order.front()]->size() * sizeof(float)) return std::nullopt;
  for (size_t p = 0; p < first_times; ++p) plan.first_offset += layout.binary[p].size();
  plan.binary_path = layout.binary_path;
  if (options.binary) plan.glb_json_bytes = ((layout.json.size() + 3) & ~size_t(3)) + GltfStreamWriter::kJsonRoomPerTrack * shapes.tracks.size();
  plan.files = gltfFiles(std::move(layout), options, plan.glb_json_bytes);
  plan.shapes = shapes.tracks;
  plan.times = times;
  return plan;
}

}  // namespace

// The binary written into its file as the tracks come: each track's times (when new) and values
// at the offsets the plan gives, as soon as every track before it is placed. The JSON, which
// holds every count, is laid out at the end; if it outgrows its reserve, the values are read
// back and the output is written the usual way.
class GltfStreamWriter::Ahead {
 public:
  // Opens the file the binary goes to; nullptr for a stream or a file that cannot be opened
  // (the usual path meets the same refusal, and says so).
  static std::unique_ptr<Ahead> open(Plan plan, const std::string& output_path) {
    if (!PendingOutputs::canWriteAhead(output_path) || !PendingOutputs::canWriteAhead(plan.binary_path)) return nullptr;
    Result<std::unique_ptr<PendingOutputs>> file = PendingOutputs::openEmpty({plan.binary_path});
    if (!file.ok()) return nullptr;
    std::unique_ptr<Ahead> ahead(new Ahead());
    ahead->file_ = std::move(file).value();
    ahead->base_ = plan.files.front().bytes.size();  // a GLB's head with the reserve; a .bin has none
    ahead->end_ = plan.first_offset;
    ahead->keys_.resize(plan.order.size());
    ahead->given_.assign(plan.order.size(), 0);
    ahead->as_planned_.assign(plan.order.size(), 0);
    ahead->written_.resize(plan.order.size());
    ahead->plan_ = std::move(plan);
    return ahead;
  }

  const std::vector<size_t>& order() const { return plan_.order; }

  void put(size_t n, const Track& shape, GltfKeys keys) {
    const Track& planned = plan_.shapes[n];
    const bool as_planned = keys.times == plan_.times[n] && keys.valueCount() == plan_.times[n]->size() * static_cast<size_t>(planned.valueWidth()) &&
                            planned.width == shape.width && sameGltfChannel(planned, shape);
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
      Status written = file_->writeAt(0, base_ + write.offset, write.data, write.bytes);
      if (written.ok()) continue;
      const std::lock_guard<std::mutex> lock(mutex_);
      if (failed_.ok()) failed_ = written;
      return;
    }
  }

  // After every put: commits `tracks` with `more` if their layout is the one written; false,
  // with nothing committed, if their JSON outgrew its reserve. Errors: a failed write.
  Result<bool> commit(const Clip& tracks, const GltfAsset* base, const GltfWriteOptions& options, const std::vector<OutputFile>& more,
                      Warnings* warnings) {
    if (!failed_.ok()) return failed_;
    assert(next_ == plan_.order.size());  // finish() comes after every put()
    Warnings laid_out_warnings = plan_.warnings;
    std::vector<OutputFile> files = plan_.files;
    if (!std::all_of(as_planned_.begin(), as_planned_.end(), [](char planned) { return planned != 0; })) {
      laid_out_warnings.clear();
      Result<GltfLayout> layout = layOutGltf(tracks, laterKeys(), base, nullptr, options, &laid_out_warnings);
      if (!layout.ok()) return layout.status();
      files = gltfFiles(std::move(layout).value(), options, plan_.glb_json_bytes);
    }
    const OutputFile& out = files.front();  // the GLB, or the .bin before its .gltf
    if (out.path != plan_.binary_path || out.bytes.size() != base_) return false;  // a JSON beyond its reserve
    const auto written = writtenAt();
    const auto placed = [&](size_t p, uint64_t offset) {
      const SharedBytes& piece = out.tail[p];
      auto it = written.find(offset - base_);
      return it != written.end() && it->second.second == piece.size() && it->second.first == (piece.isReserved() ? nullptr : piece.data());
    };
    uint64_t offset = out.bytes.size();
    for (size_t p = 0; p < out.tail.size(); offset += out.tail[p++].size()) {
      if (out.tail[p].isReserved() && !placed(p, offset)) return false;
    }
    if (Status laid = file_->layOut(0, out, placed); !laid.ok()) return laid;
    std::vector<OutputFile> rest(files.begin() + 1, files.end());  // a .gltf beside its .bin
    rest.insert(rest.end(), more.begin(), more.end());
    if (Status committed = file_->commit(rest); !committed.ok()) return committed;
    *warnings = std::move(laid_out_warnings);
    return true;
  }

  // Every track's keys, values read back from the file.
  Result<std::vector<GltfKeys>> readBackValues() const {
    std::vector<GltfKeys> keys = laterKeys();
    for (size_t n = 0; n < keys.size(); ++n) {
      Result<std::vector<unsigned char>> bytes = file_->readAt(0, base_ + written_[n].values, written_[n].bytes);
      if (!bytes.ok()) return bytes.status();
      if (written_[n].shorts) {
        keys[n].shorts.resize(written_[n].bytes / sizeof(int16_t));
        std::memcpy(keys[n].shorts.data(), bytes.value().data(), bytes.value().size());
      } else {
        keys[n].values.resize(written_[n].bytes / sizeof(float));
        std::memcpy(keys[n].values.data(), bytes.value().data(), bytes.value().size());
      }
      keys[n].reserved_bytes = 0;
    }
    return keys;
  }

 private:
  // Where a track went, in the binary.
  struct Written {
    uint64_t times = 0;  // its times, if they were new
    bool times_new = false;
    uint64_t values = 0;
    size_t bytes = 0;  // of values
    bool shorts = false;  // normalised SHORT values, else float32
  };
  // A write to make outside the lock: values are dropped once written.
  struct Pending {
    uint64_t offset;
    const void* data;
    size_t bytes;
    std::vector<float> owned;
    std::vector<int16_t> owned_shorts;
  };

  Ahead() = default;

  // Where the layout puts track t's keys; the writes to make go to `pending`.
  void place(size_t t, std::vector<Pending>& pending) {
    GltfKeys& keys = keys_[t];
    Written& written = written_[t];
    // As the layout finds a list of times again: by address, then by content.
    if (const std::optional<uint64_t> known = knownTimes(keys)) {
      written.times = *known;
    } else {
      written.times = end_;
      written.times_new = true;
      pending.push_back({end_, keys.times->data(), keys.times->size() * sizeof(float), {}, {}});
      end_ += keys.times->size() * sizeof(float);
      times_by_hash_[keys.times_hash].emplace_back(keys.times.get(), written.times);
    }
    times_by_address_.emplace(keys.times.get(), written.times);
    written.values = end_;
    written.bytes = keys.valueBytes();
    written.shorts = !keys.shorts.empty();
    Pending values{end_, keys.valueData(), written.bytes, std::move(keys.values), std::move(keys.shorts)};  // the buffers move with the vectors
    pending.push_back(std::move(values));
    keys.values = std::vector<float>();
    keys.shorts = std::vector<int16_t>();
    end_ += written.bytes;
  }

  // The offset of a list of times placed already (setting keys.times_hash where it has to look
  // by content).
  std::optional<uint64_t> knownTimes(GltfKeys& keys) const {
    if (auto it = times_by_address_.find(keys.times.get()); it != times_by_address_.end()) return it->second;
    if (keys.times_hash == 0) keys.times_hash = hashGltfTimes(*keys.times);  // once a list: the layout takes it
    auto same_hash = times_by_hash_.find(keys.times_hash);
    if (same_hash == times_by_hash_.end()) return std::nullopt;
    for (const auto& [times, offset] : same_hash->second) {
      if (*times == *keys.times) return offset;
    }
    return std::nullopt;
  }

  // The keys as the layout takes them: the values later (they are written).
  std::vector<GltfKeys> laterKeys() const {
    std::vector<GltfKeys> later(keys_.size());
    for (size_t n = 0; n < keys_.size(); ++n) {
      later[n].times = keys_[n].times;
      later[n].times_hash = keys_[n].times_hash;
      later[n].reserved_bytes = written_[n].bytes;
      later[n].reserved_shorts = written_[n].shorts;
    }
    return later;
  }

  // What is in the file where, relative to the binary: each track's values (no data of their
  // own in the layout: nullptr) and the new lists of times, with their sizes.
  std::unordered_map<uint64_t, std::pair<const void*, size_t>> writtenAt() const {
    std::unordered_map<uint64_t, std::pair<const void*, size_t>> in_file;
    for (size_t t = 0; t < written_.size(); ++t) {
      if (written_[t].times_new) in_file[written_[t].times] = {keys_[t].times->data(), keys_[t].times->size() * sizeof(float)};
      in_file[written_[t].values] = {nullptr, written_[t].bytes};
    }
    return in_file;
  }

  Plan plan_;
  uint64_t base_ = 0;  // of the binary in the file: the GLB's head with the JSON's reserve
  std::unique_ptr<PendingOutputs> file_;
  std::mutex mutex_;
  std::vector<GltfKeys> keys_;  // given, values gone once written
  std::vector<char> given_;
  std::vector<char> as_planned_;
  std::vector<Written> written_;
  size_t next_ = 0;   // in plan_.order: the first not placed
  uint64_t end_ = 0;  // of the binary placed so far
  std::unordered_map<const std::vector<float>*, uint64_t> times_by_address_;
  std::unordered_map<uint64_t, std::vector<std::pair<const std::vector<float>*, uint64_t>>> times_by_hash_;
  Status failed_ = Status::success();  // the first failed write: no more are tried
};

GltfStreamWriter::GltfStreamWriter(std::shared_ptr<GltfAsset> base, const GltfWriteOptions& options, size_t tracks)
    : base_(std::move(base)), options_(options), order_(tracks), keys_(tracks) {
  std::iota(order_.begin(), order_.end(), size_t(0));
}

GltfStreamWriter::GltfStreamWriter(std::shared_ptr<GltfAsset> base, const GltfWriteOptions& options, const Clip& shapes,
                                   const std::vector<std::shared_ptr<const std::vector<float>>>& planned_times)
    : GltfStreamWriter(std::move(base), options, shapes.tracks.size()) {
  std::optional<Plan> plan = planLayout(shapes, planned_times, base_.get(), options_);
  if (!plan) return;
  glb_json_bytes_ = plan->glb_json_bytes;
  ahead_ = Ahead::open(std::move(*plan), options_.output_path);
  if (ahead_ == nullptr) return;
  order_ = ahead_->order();
  keys_.clear();
}

GltfStreamWriter::~GltfStreamWriter() = default;

Status GltfStreamWriter::put(size_t n, const Track& track, const SharedGltfTimes* shared, int precision) {
  const bool shorts = storesShorts(track, options_);
  // Filtered: rotations stored as shorts, and translations and scales at the bits they report.
  const bool filtered = options_.compress && (shorts || track.path == Path::kTranslation || track.path == Path::kScale);
  Result<GltfKeys> keys = encodeGltfKeys(track, shared, shorts, filtered ? precision : 0);
  if (!keys.ok()) return keys.status();
  if (ahead_ != nullptr) {
    ahead_->put(n, track, std::move(keys).value());
  } else {
    assert(n < keys_.size());
    keys_[n] = std::move(keys).value();
  }
  return Status::success();
}

Result<GltfStreamWriter::Written> GltfStreamWriter::finish(const Clip& tracks, const std::vector<OutputFile>& more, Warnings* warnings) {
  Written how = Written::kAfterTheChannels;
  if (ahead_ != nullptr) {
    Result<bool> committed = ahead_->commit(tracks, base_.get(), options_, more, warnings);
    if (!committed.ok()) return committed.status();
    if (committed.value()) return Written::kWhileTheChannelsCame;
    Result<std::vector<GltfKeys>> taken = ahead_->readBackValues();
    if (!taken.ok()) return taken.status();
    keys_ = std::move(taken).value();
    ahead_.reset();  // and its temporary
    how = Written::kAfterItsJsonOutgrewItsReserve;
  }
  // Handed over: the layout may release the input's buffers once it has copied what it keeps.
  const GltfAsset* base = base_.get();
  Result<GltfLayout> layout = layOutGltf(tracks, std::move(keys_), base, std::move(base_), options_, warnings);
  if (!layout.ok()) return layout.status();
  compressed_ = layout.value().compressed;
  std::vector<OutputFile> files = gltfFiles(std::move(layout).value(), options_, glb_json_bytes_);
  files.insert(files.end(), more.begin(), more.end());
  if (Status written = writeOutputs(files); !written.ok()) return written;
  return how;
}

}  // namespace rotkey::io
