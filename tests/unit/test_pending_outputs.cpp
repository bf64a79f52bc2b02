// Outputs written ahead of some of their bytes (PendingOutputs): the places are filled from any
// thread, in any order; only commit() names the files, with what writeOutputs would write; an
// output not committed, or with a place never filled, creates or changes nothing.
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
    return {(folder_ / name).string(), "head", {bytesOf("abc"), SharedBytes::placeFor(5), bytesOf("xy"), SharedBytes::placeFor(3)}};
  }
  fs::path folder_;
};

TEST_F(PendingOutputsTest, FillsItsPlacesFromAnyThreadAndCommitsThemWithFurtherFiles) {
  Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::open({withPlaces("out.glb")});
  ASSERT_TRUE(pending.ok()) << pending.status().message;
  PendingOutputs& outputs = *pending.value();
  EXPECT_TRUE(namesIn(folder_).empty());  // no name till commit (O_TMPFILE): a killed run leaves nothing
  // The later place first, from another thread.
  std::thread other([&]() { EXPECT_TRUE(outputs.fill(0, 3, "XYZ").ok()); });
  other.join();
  ASSERT_TRUE(outputs.fill(0, 1, "12345").ok());
  Result<std::vector<unsigned char>> back = outputs.readBack(0, 1);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::string(back.value().begin(), back.value().end()), "12345");

  ASSERT_TRUE(outputs.commit({{(folder_ / "report.json").string(), "{}"}}).ok());
  EXPECT_EQ(contentOf(folder_ / "out.glb"), "headabc12345xyXYZ");
  EXPECT_EQ(contentOf(folder_ / "report.json"), "{}");
  EXPECT_EQ(namesIn(folder_), (std::vector<std::string>{"out.glb", "report.json"}));
}

TEST_F(PendingOutputsTest, LeavesNothingBehindAndTheOldFileAsItWasUnlessCommitted) {
  { std::ofstream(folder_ / "out.glb") << "old"; }
  {
    Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::open({withPlaces("out.glb")});
    ASSERT_TRUE(pending.ok());
    ASSERT_TRUE(pending.value()->fill(0, 1, "12345").ok());
    ASSERT_TRUE(pending.value()->fill(0, 3, "XYZ").ok());
  }
  EXPECT_EQ(namesIn(folder_), std::vector<std::string>{"out.glb"});
  EXPECT_EQ(contentOf(folder_ / "out.glb"), "old");
}

TEST_F(PendingOutputsTest, RefusesToCommitAPlaceNeverFilledAndWritesNothing) {
  Result<std::unique_ptr<PendingOutputs>> pending = PendingOutputs::open({withPlaces("out.glb")});
  ASSERT_TRUE(pending.ok());
  ASSERT_TRUE(pending.value()->fill(0, 1, "12345").ok());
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
  Result<std::unique_ptr<PendingOutputs>> stream = PendingOutputs::open({{"/dev/null", "head", {SharedBytes::placeFor(2)}}});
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
