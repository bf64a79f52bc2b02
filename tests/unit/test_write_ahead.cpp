// WriteAhead (cli/write_ahead.hpp) on its own: a GLB whose JSON stays within the reserve planned
// for it is committed as writing without WriteAhead makes it; one whose JSON outgrows it is not
// committed, and every track's values come back from the file as they were given. Nothing
// reaches that way back from the command line (a track's JSON takes about half its room).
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

#include "cli/write_ahead.hpp"

namespace rotkey::cli {
namespace {

namespace fs = std::filesystem;

constexpr size_t kKeys = 40000;  // two tracks of them: a binary of 1.6 MB, over kMinBinaryBytes

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Track rotationOf(const std::string& target, const std::string& animation) {
  Track track;
  track.target = target;
  track.animation = animation;
  return track;  // a slerp quaternion track without keys, as resampling leaves its shape
}

// Track n's keys, encoded: shared times and a slow turn about z, distinct for each track.
io::GltfKeys keysOf(size_t n, const std::shared_ptr<const std::vector<float>>& times) {
  io::GltfKeys keys;
  keys.times = times;
  for (size_t k = 0; k < times->size(); ++k) {
    const double half = 1e-5 * static_cast<double>(k) * static_cast<double>(n + 1);
    keys.values.insert(keys.values.end(), {0.0f, 0.0f, static_cast<float>(std::sin(half)), static_cast<float>(std::cos(half))});
  }
  return keys;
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

class WriteAheadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("rotkey-write-ahead-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_;
};

// Two tracks planned with one shared grid and given as planned.
struct Given {
  std::shared_ptr<const std::vector<float>> times;
  Clip shapes;
  size_t reserve = 0;
  std::unique_ptr<WriteAhead> ahead;
};

Given givenAsPlanned(const OutputRequest& request) {
  Given given;
  auto grid = std::make_shared<std::vector<float>>();
  for (size_t k = 0; k < kKeys; ++k) grid->push_back(static_cast<float>(k) / 60.0f);
  given.times = grid;
  given.shapes.tracks = {rotationOf("a", "clip"), rotationOf("b", "clip")};
  std::optional<WriteAhead::Plan> plan = WriteAhead::plan(given.shapes, {given.times, given.times}, request);
  if (!plan) return given;
  given.reserve = plan->glb_json_bytes;
  given.ahead = WriteAhead::open(*plan, request);
  if (given.ahead == nullptr) return given;
  for (size_t n : plan->order) given.ahead->put(n, given.shapes.tracks[n], keysOf(n, given.times));
  return given;
}

// What writing without WriteAhead makes of `clip`, with the reserve.
std::string usualOutput(const Clip& clip, const OutputRequest& request, std::vector<io::GltfKeys> keys) {
  Warnings warnings;
  Result<std::vector<io::OutputFile>> files = clipFiles(clip, request, &warnings, std::move(keys));
  if (!files.ok() || !io::writeOutputs(files.value()).ok()) return "";
  return contentOf(request.path);
}

TEST_F(WriteAheadTest, AJsonWithinItsReserveIsCommittedAsTheUsualOutput) {
  const std::string output = (folder_ / "out.glb").string();
  Given given = givenAsPlanned({output, io::Format::kGlb, nullptr, {}, false});
  ASSERT_NE(given.ahead, nullptr);
  EXPECT_TRUE(given.ahead->asPlanned());
  const OutputRequest request{output, io::Format::kGlb, nullptr, {}, false, given.reserve};
  Warnings warnings;
  std::vector<std::optional<io::GltfPlace>> places;
  Result<std::vector<io::OutputFile>> files = clipFiles(given.shapes, request, &warnings, given.ahead->laterKeys(), &places);
  ASSERT_TRUE(files.ok()) << files.status().message;
  Result<bool> committed = given.ahead->commit(files.value(), {});
  ASSERT_TRUE(committed.ok()) << committed.status().message;
  EXPECT_TRUE(committed.value());
  const std::string ahead = contentOf(output);
  EXPECT_GT(ahead.size(), 2 * kKeys * 16);
  EXPECT_NE(validatorReport(output).find("\"errors\":0,"), std::string::npos) << validatorReport(output);
  EXPECT_EQ(ahead, usualOutput(given.shapes, request, {keysOf(0, given.times), keysOf(1, given.times)}));
}

TEST_F(WriteAheadTest, AJsonBeyondItsReserveIsNotCommittedAndTheValuesComeBack) {
  const std::string output = (folder_ / "out.glb").string();
  Given given = givenAsPlanned({output, io::Format::kGlb, nullptr, {}, false});
  ASSERT_NE(given.ahead, nullptr);
  // The clip as written names its animation at more length than the reserve has room for.
  Clip written = given.shapes;
  for (Track& track : written.tracks) track.animation = std::string(given.reserve, 'x');
  const OutputRequest request{output, io::Format::kGlb, nullptr, {}, false, given.reserve};
  Warnings warnings;
  std::vector<std::optional<io::GltfPlace>> places;
  Result<std::vector<io::OutputFile>> files = clipFiles(written, request, &warnings, given.ahead->laterKeys(), &places);
  ASSERT_TRUE(files.ok()) << files.status().message;
  Result<bool> committed = given.ahead->commit(files.value(), {});
  ASSERT_TRUE(committed.ok()) << committed.status().message;
  EXPECT_FALSE(committed.value());
  EXPECT_FALSE(fs::exists(output));

  Result<std::vector<io::GltfKeys>> taken = given.ahead->takeBack();
  ASSERT_TRUE(taken.ok()) << taken.status().message;
  ASSERT_EQ(taken.value().size(), 2u);
  for (size_t n = 0; n < 2; ++n) {
    EXPECT_EQ(taken.value()[n].times, given.times);
    EXPECT_EQ(taken.value()[n].values_later, 0u);
    EXPECT_EQ(taken.value()[n].values, keysOf(n, given.times).values) << "track " << n;
  }
  given.ahead.reset();
  EXPECT_TRUE(fs::is_empty(folder_)) << "the temporary is left behind";
}

}  // namespace
}  // namespace rotkey::cli
