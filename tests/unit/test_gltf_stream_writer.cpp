// GltfStreamWriter on its own: a big GLB whose JSON stays within the reserve planned for it is
// written while the tracks come, and holds what writeGltf makes of the same tracks (the JSON
// padded further); one whose JSON outgrows its reserve is written after them, byte for byte as
// writeGltf writes it, with every track's values read back from the file as they were given.
// Nothing reaches that way back from the command line (a track's JSON takes about half its room).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "rotkey/io/glb.hpp"
#include "rotkey/io/gltf_stream_writer.hpp"

namespace rotkey::io {
namespace {

namespace fs = std::filesystem;

constexpr size_t kKeys = 40000;  // two tracks of them: a binary of 1.6 MB, over kMinBinaryBytes

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A slerp quaternion track without keys, as resampling leaves its shape.
Track rotationOf(const std::string& target, const std::string& animation) {
  Track track;
  track.target = target;
  track.animation = animation;
  return track;
}

// The grid's times, in double and float32.
SharedGltfTimes grid() {
  SharedGltfTimes times;
  auto floats = std::make_shared<std::vector<float>>();
  for (size_t k = 0; k < kKeys; ++k) {
    floats->push_back(static_cast<float>(k) / 60.0f);
    times.seconds.push_back(floats->back());
  }
  times.floats = floats;
  return times;
}

// `shape` with keys on the grid: a slow turn about z, distinct for each track n.
Track withKeys(Track shape, size_t n, const SharedGltfTimes& times) {
  shape.times = times.seconds;
  for (size_t k = 0; k < kKeys; ++k) {
    const double half = 1e-5 * static_cast<double>(k) * static_cast<double>(n + 1);
    shape.rotations.emplace_back(std::cos(half), 0.0, 0.0, std::sin(half));
  }
  return shape;
}

// The Khronos glTF-Validator's report on `path` (tests/validator, installed by install-deps.sh
// --test), one JSON line, as the command-line tests read it.
std::string validatorReport(const fs::path& path) {
  const std::string command = "node " + std::string(ROTKEY_SOURCE_DIR) + "/tests/validator/validate.js '" + path.string() + "'";
  std::string report;
  if (FILE* out = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, out)) > 0;) report.append(buffer, n);
    ::pclose(out);
  }
  return report;
}

// What writeGltf makes of `clip` as one GLB.
std::string writtenAtOnce(const Clip& clip, const GltfWriteOptions& options) {
  Warnings warnings;
  Result<std::vector<OutputFile>> files = writeGltf(clip, nullptr, options, &warnings);
  if (!files.ok()) return "";
  std::string bytes = files.value().front().bytes;
  for (const SharedBytes& piece : files.value().front().tail) bytes.append(reinterpret_cast<const char*>(piece.data()), piece.size());
  return bytes;
}

std::string trimmed(std::string_view json) {
  while (!json.empty() && json.back() == ' ') json.remove_suffix(1);
  return std::string(json);
}

class GltfStreamWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("rotkey-stream-writer-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    output_ = (folder_ / "out.glb").string();
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Two tracks planned on one shared grid, given as `given` (the planned shapes with other
  // names, say), in the writer's order; the writer finishes with them.
  Result<GltfStreamWriter::Written> write(const Clip& given, Clip* with_keys) {
    Clip shapes;
    shapes.tracks = {rotationOf("a", "clip"), rotationOf("b", "clip")};
    GltfStreamWriter writer(nullptr, {output_, true, false}, shapes, {times_.floats, times_.floats});
    with_keys->tracks.resize(2);
    for (size_t n : writer.order()) {
      with_keys->tracks[n] = withKeys(given.tracks[n], n, times_);
      if (Status put = writer.put(n, with_keys->tracks[n], &times_); !put.ok()) return put;
    }
    Warnings warnings;
    return writer.finish(given, {}, &warnings);
  }

  SharedGltfTimes times_ = grid();
  fs::path folder_;
  std::string output_;
};

TEST_F(GltfStreamWriterTest, AJsonWithinItsReserveIsWrittenAheadAsWriteGltfWritesIt) {
  Clip given, with_keys;
  given.tracks = {rotationOf("a", "clip"), rotationOf("b", "clip")};
  Result<GltfStreamWriter::Written> written = write(given, &with_keys);
  ASSERT_TRUE(written.ok()) << written.status().message;
  EXPECT_EQ(written.value(), GltfStreamWriter::Written::kWhileTheChannelsCame);
  const std::string ahead = contentOf(output_);
  EXPECT_GT(ahead.size(), 2 * kKeys * 16);
  EXPECT_NE(validatorReport(output_).find("\"errors\":0,"), std::string::npos) << validatorReport(output_);
  // The same document and binary; only the JSON's padding is longer, the reserve.
  const std::string at_once = writtenAtOnce(with_keys, {output_, true, false});
  Result<GlbChunks> a = parseGlb(ahead), b = parseGlb(at_once);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(a.value().json.size(), b.value().json.size());
  EXPECT_EQ(trimmed(a.value().json), trimmed(b.value().json));
  EXPECT_TRUE(a.value().bin == b.value().bin);
}

TEST_F(GltfStreamWriterTest, AJsonBeyondItsReserveIsWrittenAfterwardsWithTheValuesReadBack) {
  // The clip as written names its animation at more length than the reserve has room for.
  Clip given, with_keys;
  given.tracks = {rotationOf("a", std::string(4 * GltfStreamWriter::kJsonRoomPerTrack, 'x')),
                  rotationOf("b", std::string(4 * GltfStreamWriter::kJsonRoomPerTrack, 'x'))};
  Result<GltfStreamWriter::Written> written = write(given, &with_keys);
  ASSERT_TRUE(written.ok()) << written.status().message;
  EXPECT_EQ(written.value(), GltfStreamWriter::Written::kAfterItsJsonOutgrewItsReserve);
  EXPECT_EQ(contentOf(output_), writtenAtOnce(with_keys, {output_, true, false}));
  EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()), 1) << "a temporary is left behind";
  EXPECT_NE(validatorReport(output_).find("\"errors\":0,"), std::string::npos) << validatorReport(output_);
}

TEST_F(GltfStreamWriterTest, WithoutAPlanTheOutputIsWriteGltfs) {
  Clip with_keys;
  with_keys.tracks = {withKeys(rotationOf("a", "clip"), 0, times_), withKeys(rotationOf("b", "clip"), 1, times_)};
  GltfStreamWriter writer(nullptr, {output_, true, false}, 2);
  for (size_t n : {1, 0}) ASSERT_TRUE(writer.put(n, with_keys.tracks[n], &times_).ok());
  Warnings warnings;
  Result<GltfStreamWriter::Written> written = writer.finish(with_keys, {{(folder_ / "more.txt").string(), "more"}}, &warnings);
  ASSERT_TRUE(written.ok()) << written.status().message;
  EXPECT_EQ(written.value(), GltfStreamWriter::Written::kAfterTheChannels);
  EXPECT_EQ(contentOf(output_), writtenAtOnce(with_keys, {output_, true, false}));
  EXPECT_EQ(contentOf(folder_ / "more.txt"), "more");
  EXPECT_NE(validatorReport(output_).find("\"errors\":0,"), std::string::npos) << validatorReport(output_);
}

}  // namespace
}  // namespace rotkey::io
