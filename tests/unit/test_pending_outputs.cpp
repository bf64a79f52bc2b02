// Outputs written while they are made, laid out last (PendingOutputs): parts are written
// anywhere, from any thread, in any order; layOut() writes the rest of the layout; only
// commit() names the files, with what writeOutputs would write; an output not committed, or
// with a place never written, creates or changes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "rotkey/io/file.hpp"

namespace rotkey::io {
namespace {

namespace fs = std::filesystem;

SharedBytes bytesOf(const std::string& text) { return SharedBytes(std::vector<unsigned char>(text.begin(), text.end())); }

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> namesIn(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class PendingOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("rotkey-pending-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // "head", then a piece, a place of 5 bytes, a piece and a place of 3.
  OutputFile withPlaces(const std::string& name) const {
    return {(folder_ / name).string(), "head", {bytesOf("abc"), SharedBytes::reserved(5), bytesOf("xy"), SharedBytes::reserved(3)}};
  }
  fs::path folder_;
};

// Laid out last (openEmpty): parts written anywhere first, from any thread; layOut() then
// writes the head and the pieces not written, and the file is as long as its layout.
TEST_F(PendingOutputsTest, AFileLaidOutLastKeepsWhatWasWrittenAndWritesTheRest) {
  Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::openEmpty({(folder_ / "out.glb").string()});
  ASSERT_TRUE(pending.ok()) << pending.status().message;
  PendingOutputs& outputs = *pending.value();
  EXPECT_TRUE(namesIn(folder_).empty());
  // "head" + "abc" + place(5) at 7 + "xy" + place(3) at 14: the places, and the piece "xy" as
  // the writer will have it, go in first, the later ones from another thread.
  std::thread other([&]() { EXPECT_TRUE(outputs.writeAt(0, 14, "XYZ", 3).ok()); EXPECT_TRUE(outputs.writeAt(0, 12, "xy", 2).ok()); });
  other.join();
  ASSERT_TRUE(outputs.writeAt(0, 7, "12345", 5).ok());
  Result<std::vector<unsigned char>> back = outputs.readAt(0, 8, 3);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::string(back.value().begin(), back.value().end()), "234");
  std::vector<std::pair<size_t, uint64_t>> asked;
  const OutputFile layout = withPlaces("ignored.glb");
  const auto written = [&](size_t piece, uint64_t offset) {
    asked.emplace_back(piece, offset);
    return piece != 0;  // "abc" is not in the file yet
  };
  ASSERT_TRUE(outputs.layOut(0, layout, written).ok());
  EXPECT_EQ(asked, (std::vector<std::pair<size_t, uint64_t>>{{0, 4}, {1, 7}, {2, 12}, {3, 14}}));
  ASSERT_TRUE(outputs.commit({{(folder_ / "report.json").string(), "{}"}}).ok());
  EXPECT_EQ(contentOf(folder_ / "out.glb"), "headabc12345xyXYZ");
  EXPECT_EQ(contentOf(folder_ / "report.json"), "{}");
  EXPECT_EQ(namesIn(folder_), (std::vector<std::string>{"out.glb", "report.json"}));
}

TEST_F(PendingOutputsTest, AFileLaidOutLastIsCutToItsLayoutAndRefusesAPlaceNotWritten) {
  Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::openEmpty({(folder_ / "out.glb").string()});
  ASSERT_TRUE(pending.ok());
  ASSERT_TRUE(pending.value()->writeAt(0, 7, "12345", 5).ok());
  ASSERT_TRUE(pending.value()->writeAt(0, 14, "XYZ-beyond", 10).ok());
  ASSERT_TRUE(pending.value()->layOut(0, withPlaces("ignored.glb"), [](size_t piece, uint64_t) { return piece % 2 == 1; }).ok());
  ASSERT_TRUE(pending.value()->commit({}).ok());
  EXPECT_EQ(contentOf(folder_ / "out.glb"), "headabc12345xyXYZ");

  Result<std::unique_ptr<PendingOutputs>> second = PendingOutputs::openEmpty({(folder_ / "other.glb").string()});
  ASSERT_TRUE(second.ok());
  const Status refused = second.value()->layOut(0, withPlaces("ignored.glb"), [](size_t piece, uint64_t) { return piece == 1; });
  EXPECT_EQ(refused.code, Code::kOutputFailed);
  EXPECT_EQ(refused.message, "cannot write " + (folder_ / "other.glb").string() + ": internal: a part was never written");
  second.value().reset();
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"out.glb"});
}

TEST_F(PendingOutputsTest, LeavesNothingBehindAndTheOldFileAsItWasUnlessCommitted) {
  { std::ofstream(folder_ / "out.glb") << "old"; }
  {
    Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::openEmpty({(folder_ / "out.glb").string()});
    ASSERT_TRUE(pending.ok());
    ASSERT_TRUE(pending.value()->writeAt(0, 7, "12345", 5).ok());
    ASSERT_TRUE(pending.value()->layOut(0, withPlaces("ignored.glb"), [](size_t piece, uint64_t) { return piece % 2 == 1; }).ok());
  }
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"out.glb"});
  EXPECT_EQ(contentOf(folder_ / "out.glb"), "old");
}

TEST_F(PendingOutputsTest, RefusesToCommitAFileNotLaidOutAndWritesNothing) {
  Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::openEmpty({(folder_ / "out.glb").string()});
  ASSERT_TRUE(pending.ok());
  ASSERT_TRUE(pending.value()->writeAt(0, 7, "12345", 5).ok());
  const Status committed = pending.value()->commit({{(folder_ / "report.json").string(), "{}"}});
  EXPECT_EQ(committed.code, Code::kOutputFailed);
  EXPECT_EQ(committed.message, "cannot write " + (folder_ / "out.glb").string() + ": internal: a part was never written");
  pending = Status::success();  // dropped
  EXPECT_TRUE(namesIn(folder_).empty());
}

TEST_F(PendingOutputsTest, TakesOnlyFilesThatAreReplacedAtomically) {
  EXPECT_TRUE(PendingOutputs::canWriteAhead((folder_ / "new.glb").string()));
  EXPECT_FALSE(PendingOutputs::canWriteAhead("/dev/null"));
  EXPECT_FALSE(PendingOutputs::canWriteAhead("-"));
  EXPECT_FALSE(PendingOutputs::canWriteAhead(folder_.string()));  // a folder
  Result<std::unique_ptr<PendingOutputs>> stream = PendingOutputs::openEmpty({"/dev/null"});
  ASSERT_FALSE(stream.ok());
  EXPECT_EQ(stream.status().message, "cannot write /dev/null: a stream cannot be written ahead");
}

TEST_F(PendingOutputsTest, WriteOutputsRefusesAPlaceItCannotFill) {
  const Status written = writeOutputs({withPlaces("out.glb")});
  EXPECT_EQ(written.code, Code::kOutputFailed);
  EXPECT_EQ(written.message, "cannot write " + (folder_ / "out.glb").string() + ": Invalid argument");
  EXPECT_TRUE(namesIn(folder_).empty());
}

}  // namespace
}  // namespace rotkey::io
