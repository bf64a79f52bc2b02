#include "rotkey/io/json.hpp"

#include <gtest/gtest.h>

#include "rotation_matchers.hpp"

namespace rotkey::io {
namespace {

using test::aboutAxis;
using test::sameRotation;

constexpr double kDeg = kPi / 180;

Result<Clip> read(const std::string& text) {
  Warnings warnings;
  return readKeyframesJson(text, &warnings);
}

std::string oneTrack(const std::string& fields) {
  return R"({"version": 1, "tracks": [{"target": "J", )" + fields + "}]}";
}

TEST(JsonRead, ANulByteIsRefusedWhereverItIsAndNothingAfterItIsRead) {
  // The fuzzer's input: "11 ", a NUL, and an object whose escaped key the duplicate-key check
  // decoded with a throwing parse (nlohmann had read "11" and stopped at the NUL).
  const std::string text("11 \0{\"a\\u0041\": 1, \"a\\q\": 2}", 27);
  Result<Clip> clip = readKeyframesJson(text, nullptr);
  ASSERT_FALSE(clip.ok());
  EXPECT_EQ(clip.status().where, "line 1, column 4");
  EXPECT_EQ(clip.status().message, "not valid JSON: a NUL byte (JSON text holds none; a parser would stop reading here)");
}

TEST(JsonRead, ReadsEveryRepresentationToTheSameRotation) {
  const Quat expected = aboutAxis(Vec3(0, 0, 1), 90 * kDeg);
  const std::vector<std::string> tracks = {
      R"("rotation": "quaternion", "times": [0], "values": [[0, 0, 0.7071067811865476, 0.7071067811865476]])",
      R"("rotation": "quaternion", "order": "wxyz", "times": [0], "values": [[2, 0, 0, 2]])",
      R"("rotation": "matrix", "times": [0], "values": [[[0, -1, 0], [1, 0, 0], [0, 0, 1]]])",
      R"("rotation": "matrix", "times": [0], "values": [[0, -1, 0, 1, 0, 0, 0, 0, 1]])",
      R"("rotation": "matrix", "layout": "column-major", "times": [0], "values": [[0, 1, 0, -1, 0, 0, 0, 0, 1]])",
      R"("rotation": "matrix", "times": [0], "values": [[[0, -2, 0, 5], [2, 0, 0, 6], [0, 0, 2, 7], [0, 0, 0, 1]]])",
      R"("rotation": "euler", "order": "xyz", "unit": "deg", "times": [0], "values": [[0, 0, 90]])",
      R"("rotation": "fixed", "order": "ZYX", "unit": "deg", "times": [0], "values": [[90, 0, 0]])",
      R"("rotation": "euler", "order": "zyx", "frame": "extrinsic", "unit": "deg", "times": [0], "values": [[90, 0, 0]])",
      R"("rotation": "heading-pitch-roll", "unit": "deg", "times": [0], "values": [[0, 0, 90]])",
      R"("rotation": "axis-angle", "unit": "deg", "times": [0], "values": [[0, 0, 3, 90]])",
      R"("rotation": "rotation-vector", "times": [0], "values": [[0, 0, 1.5707963267948966]])",
  };
  for (const std::string& fields : tracks) {
    const Result<Clip> clip = read(oneTrack(fields));
    ASSERT_TRUE(clip.ok()) << fields << ": " << clip.status().where << ": " << clip.status().message;
    EXPECT_TRUE(sameRotation(clip.value().tracks[0].rotations[0], expected, 1e-12)) << fields;
  }
}

TEST(JsonRead, TimesFromFpsComeFromTheIntegerIndex) {
  const Result<Clip> clip = read(R"({"version": 1, "fps": 30, "tracks": [{"target": "J", "rotation": "quaternion", "values": [[0,0,0,1],[0,0,0,1],[0,0,0,1],[0,0,0,1]]}]})");
  ASSERT_TRUE(clip.ok());
  EXPECT_EQ(clip.value().tracks[0].times[3], 3.0 / 30.0);
  const Result<Clip> own = read(oneTrack(R"("rotation": "quaternion", "fps": 24, "values": [[0,0,0,1],[0,0,0,1]])"));
  ASSERT_TRUE(own.ok());
  EXPECT_EQ(own.value().tracks[0].times[1], 1.0 / 24.0);
}

TEST(JsonRead, ReadsPathsAnimationsAndIndices) {
  const Result<Clip> clip = read(R"({"version": 1, "tracks": [
    {"target": 3, "path": "translation", "animation": "Run", "times": [0, 1], "values": [[0,0,0],[1,2,3]]},
    {"target": "J", "path": "weights", "interpolation": "step", "times": [0, 1], "values": [[0, 1], [1, 0]]}]})");
  ASSERT_TRUE(clip.ok()) << clip.status().message;
  const Track& t = clip.value().tracks[0];
  EXPECT_EQ(t.node, 3);
  EXPECT_EQ(t.animation, "Run");
  EXPECT_EQ(t.path, Path::kTranslation);
  EXPECT_EQ(t.values[5], 3.0);
  EXPECT_EQ(clip.value().tracks[1].width, 2);
  EXPECT_EQ(clip.value().tracks[1].interpolation, Interpolation::kStep);
}

struct BadCase {
  std::string text;
  std::string where;
  std::string message;
};

TEST(JsonRead, RejectsBadInputNamingThePlace) {
  const std::vector<BadCase> cases = {
      {"", "line 1", "the file is empty, expected a JSON object"},
      {"{\"version\": 1,", "line 1, column 15", "not valid JSON: syntax error while parsing object key - unexpected end of input; expected string literal"},
      {"[1, 2]", "/", "expected a JSON object with \"version\" and \"tracks\", got an array"},
      {R"({"tracks": []})", "/", "missing \"version\" (this reader understands version 1)"},
      {R"({"version": 2, "tracks": []})", "/version", "unsupported version 2 (this reader understands version 1)"},
      {R"({"version": 1, "tracks": {}})", "/tracks", "tracks must be an array, got an object"},
      {R"({"version": 1, "tracks": [], "extra": 1})", "/extra", "unknown key \"extra\""},
      {R"({"version": 1, "tracks": [5]})", "/tracks/0", "a track must be an object, got a number"},
      {oneTrack(R"("rotation": "quaternion", "times": [0, 1], "values": [[0,0,0,1], [0,0,0,0]])"), "/tracks/0/values/1", "quaternion has zero length"},
      {oneTrack(R"("rotation": "quaternion", "times": [0], "values": [[0,0,1]])"), "/tracks/0/values/0", "quaternion must have 4 numbers, got 3"},
      {oneTrack(R"("rotation": "quaternion", "times": [0], "values": [[0,0,"1",0]])"), "/tracks/0/values/0/2", "expected a number, got a string"},
      {oneTrack(R"("rotation": "quaternion", "times": [0], "values": [[0,0,1e999,0]])"), "line 1, column 99", "not valid JSON: number overflow parsing '1e999'"},
      {oneTrack(R"("rotation": "quaternion", "times": [0, 0], "values": [[0,0,0,1],[0,0,0,1]])"), "/tracks/0/times/1", "times must increase strictly: 0 follows 0"},
      {oneTrack(R"("rotation": "quaternion", "times": [1, 0.5], "values": [[0,0,0,1],[0,0,0,1]])"), "/tracks/0/times/1", "times must increase strictly: 0.5 follows 1"},
      {oneTrack(R"("rotation": "quaternion", "times": [-1], "values": [[0,0,0,1]])"), "/tracks/0/times/0", "time -1 is negative"},
      {oneTrack(R"("rotation": "quaternion", "times": [1e999], "values": [[0,0,0,1]])"), "line 1, column 79", "not valid JSON: number overflow parsing '1e999'"},
      {oneTrack(R"("rotation": "quaternion", "times": [0, 1], "values": [[0,0,0,1]])"), "/tracks/0/values", "has 1 values for 2 times"},
      {oneTrack(R"("rotation": "quaternion", "values": [[0,0,0,1]])"), "/tracks/0", "missing \"times\" (or \"fps\" here or at the top level)"},
      {oneTrack(R"("rotation": "quaternion", "fps": 0, "values": [[0,0,0,1]])"), "/tracks/0/fps", "fps must be a positive number, got 0"},
      {oneTrack(R"("rotation": "spin", "times": [0], "values": [[0,0,0,1]])"), "/tracks/0/rotation", "unknown rotation \"spin\" (use quaternion, matrix, euler, fixed, heading-pitch-roll, axis-angle or rotation-vector)"},
      {oneTrack(R"("rotation": "euler", "order": "XXY", "times": [0], "values": [[0,0,0]])"), "/tracks/0/order", "unknown axis order \"XXY\" (use one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)"},
      {oneTrack(R"("rotation": "euler", "times": [0], "values": [[0,0,0]])"), "/tracks/0", "missing \"order\" for euler angles (one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ)"},
      {oneTrack(R"("rotation": "euler", "order": "XYZ", "unit": "grad", "times": [0], "values": [[0,0,0]])"), "/tracks/0/unit", "unknown unit \"grad\" (use deg or rad)"},
      {oneTrack(R"("rotation": "fixed", "order": "XYZ", "frame": "intrinsic", "times": [0], "values": [[0,0,0]])"), "/tracks/0/frame", "frame is only for rotation \"euler\""},
      {oneTrack(R"("rotation": "matrix", "times": [0], "values": [[[1,0,0],[0,1,0],[0,0,-1]]])"), "/tracks/0/values/0", "matrix has determinant -1 <= 0 (a reflection or a singular matrix), not a rotation"},
      {oneTrack(R"("rotation": "matrix", "times": [0], "values": [[[1,0.5,0],[0,1,0],[0,0,1]]])"), "/tracks/0/values/0", "matrix is not orthonormal: max |MᵀM - I| is 0.5 (limit 0.01)"},
      {oneTrack(R"("rotation": "matrix", "times": [0], "values": [[1,0,0,0,1,0,0,0]])"), "/tracks/0/values/0", "matrix must be 3 or 4 nested rows or 9 or 16 numbers, got 8 numbers"},
      {oneTrack(R"("rotation": "axis-angle", "times": [0], "values": [[0,0,0,1]])"), "/tracks/0/values/0", "axis-angle has a zero axis with a non-zero angle"},
      {oneTrack(R"("rotation": "quaternion", "interpolation": "cubic", "times": [0], "values": [[0,0,0,1]])"), "/tracks/0/interpolation", "unknown interpolation \"cubic\" (use step, linear, slerp, bezier, squad, nlerp, cubicspline or euler-curves)"},
      {oneTrack(R"("path": "translation", "interpolation": "bezier", "times": [0], "values": [[0,0,0]])"), "/tracks/0/interpolation", "interpolation \"bezier\" is for rotations; a translation track takes step, linear or cubicspline"},
      {oneTrack(R"("path": "translation", "rotation": "euler", "times": [0], "values": [[0,0,0]])"), "/tracks/0/rotation", "rotation is only for rotation tracks, this is a translation track"},
      {oneTrack(R"("rotation": "quaternion", "intepolation": "step", "times": [0], "values": [[0,0,0,1]])"), "/tracks/0/intepolation", "unknown key \"intepolation\""},
      {R"({"version": 1, "tracks": [{"rotation": "quaternion", "times": [0], "values": [[0,0,0,1]]}]})", "/tracks/0", "missing \"target\" (a node name)"},
      {R"({"version": 1, "tracks": [{"target": "A", "rotation": "quaternion", "times": [0], "values": [[0,0,0,1]]}, {"target": "A", "rotation": "euler", "order": "XYZ", "times": [0], "values": [[0,0,0]]}]})", "/tracks/1", "a second rotation track for the same target in the same animation (first at /tracks/0)"},
      {std::string(200000, '[') + std::string(200000, ']'), "line 1, column 65", "JSON nested deeper than 64 levels"},
  };
  for (const BadCase& c : cases) {
    const Result<Clip> clip = read(c.text);
    ASSERT_FALSE(clip.ok()) << c.text.substr(0, 200);
    EXPECT_EQ(clip.status().code, Code::kInvalidInput);
    EXPECT_EQ(clip.status().where, c.where) << c.text.substr(0, 200);
    EXPECT_EQ(clip.status().message, c.message) << c.text.substr(0, 200);
  }
}

TEST(JsonWrite, RoundTripsThroughTheReader) {
  const std::string text = R"({"version": 1, "tracks": [
    {"target": "Hips", "animation": "Walk \"fast\"", "rotation": "euler", "order": "ZXY", "unit": "deg", "interpolation": "linear", "times": [0, 0.5], "values": [[0, 0, 0], [10, 270, -5]]},
    {"target": 2, "path": "scale", "times": [0.25], "values": [[1, 2, 3]]}]})";
  const Result<Clip> clip = read(text);
  ASSERT_TRUE(clip.ok());
  JsonWriteOptions options;
  options.unit = AngleUnit::kDegrees;
  const std::string written = writeKeyframesJson(clip.value(), options);
  const Result<Clip> again = read(written);
  ASSERT_TRUE(again.ok()) << again.status().message << "\n" << written;
  const Track& a = clip.value().tracks[0];
  const Track& b = again.value().tracks[0];
  EXPECT_EQ(b.animation, "Walk \"fast\"");
  EXPECT_EQ(b.interpolation, Interpolation::kLinear);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  for (size_t n = 0; n < a.parameters.size(); ++n) EXPECT_NEAR(a.parameters[n], b.parameters[n], 1e-14);
  EXPECT_EQ(again.value().tracks[1].node, 2);
  EXPECT_EQ(again.value().tracks[1].values[2], 3.0);
}

}  // namespace
}  // namespace rotkey::io
