// FBX input (binary and ASCII, FBX 6.1 to 7.7), read by ufbx: the node hierarchy with each
// node's transform properties, and every animation stack's curves as the file keys them.
//
// Conventions (FBX SDK, "Computing transformation matrices"): a node's local transform is
//   T · Roff · Rp · Rpre · R · Rpost⁻¹ · Rp⁻¹ · Soff · Sp · S · Sp⁻¹
// with R the Lcl Rotation angles (degrees) in the node's rotation order ("XYZ" applies X first:
// R = Rz·Ry·Rx) and the pre- and post-rotations in XYZ order; RotationActive = 0 means XYZ and
// no pre/post-rotation. Curves are read as written: per angle, per coordinate, each key with
// its interpolation and tangents.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotkey/anim_curve.hpp"
#include "rotkey/io/gltf.hpp"
#include "rotkey/rotation.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

struct FbxNode {
  std::string name;
  int parent = -1;     // index into FbxScene::nodes, parents before children; -1: a scene root
  std::string kind;    // what the node carries: "bone", "mesh", "camera", "light", "null", ...
  EulerConvention order{{{0, 1, 2}}, EulerFrame::kExtrinsic};  // Lcl Rotation's, in angle order x, y, z
  Vec3 pre_rotation{0, 0, 0}, post_rotation{0, 0, 0};           // degrees, XYZ; zero when not active
  Vec3 rotation_offset{0, 0, 0}, rotation_pivot{0, 0, 0}, scaling_offset{0, 0, 0}, scaling_pivot{0, 0, 0};
  Vec3 translation{0, 0, 0}, rotation{0, 0, 0}, scaling{1, 1, 1};  // the properties' own values
  bool normal_inheritance = true;  // InheritType RrSs (glTF's); false for RSrs and Rrs
  bool spheric_order = false;      // RotationOrder "spheric" (no Euler order)
};

// The Lcl Translation, Lcl Rotation (degrees) and Lcl Scaling curves of one node in one stack;
// a component without a curve holds its default.
struct FbxNodeCurves {
  int node = -1;
  AnimCurve translation[3], rotation[3], scaling[3];
  bool animated[3] = {false, false, false};  // translation, rotation, scaling have a curve
};

struct FbxStack {
  std::string name;
  std::vector<FbxNodeCurves> nodes;
};

struct FbxScene {
  std::vector<FbxNode> nodes;
  std::vector<FbxStack> stacks;
  double unit_meters = 0.01;  // what one file unit is (FBX's default: centimetres)
  // The file's axes in glTF's (right +X, up +Y, front +Z): axes[i] is glTF's axis i as a row
  // over the file's x, y, z. A rotation when the file is right-handed.
  Mat3 axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::string axes_name;  // "Y up, right-handed", ...
  size_t meshes = 0, skins = 0;  // present in the file, not read
};

// Limits on what a file may make ufbx allocate: memory for a file of `bytes` bytes
// (kFbxBaseMemory plus kFbxMemoryPerByte times its size) and the hierarchy's depth.
constexpr size_t kFbxBaseMemory = size_t(256) << 20;
constexpr size_t kFbxMemoryPerByte = 32;
constexpr unsigned kFbxMaxNodeDepth = 1024;

// Errors (kInvalidInput) say what ufbx found or what rotkey cannot read, and where: the node
// or stack by name. Warnings: what is read but not played as the file says (extrapolation).
Result<FbxScene> readFbx(std::string_view bytes, Warnings* warnings);

struct FbxConversion {
  std::optional<double> scale;  // lengths × this (default: the file's unit in metres)
  bool keep_axes = false;       // keep the file's axes (default: turned to +Y up)
};

struct FbxInput {
  Clip clip;                         // one animation per stack, tracks named after the nodes
  std::shared_ptr<GltfAsset> asset;  // the nodes as glTF nodes, rest transforms folded
  std::vector<std::string> notes;    // what was converted and left out, for -v
};

// Every stack's curves as tracks whose playback is FBX's own evaluation of the transform:
// rotations exactly (per-angle Euler lines where that is what they are, else the curves
// themselves, kEulerCurves); translations and scales exactly as LINEAR, STEP or CUBICSPLINE
// keys where the curves are lines, holds or unweighted cubics, else keys inserted until
// linear playback is within kFbxValueTolerance of the curve at every check point. Errors
// (kInvalidInput) name the node: a spheric rotation order, an inheritance glTF cannot play, an
// animated stack whose layers blend, left-handed axes without keep_axes. Warnings: a stack
// that animates no transform (left out).
constexpr double kFbxValueTolerance = 1e-6;  // output units (metres by default)
Result<FbxInput> tracksFromFbx(const FbxScene& scene, const FbxConversion& conversion, Warnings* warnings);

}  // namespace rotkey::io
