#include "gltf_asset.hpp"
#include "rotkey/io/bvh.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

bool isRotation(BvhChannel c) { return c >= BvhChannel::kXrotation; }
int axisOf(BvhChannel c) { return static_cast<int>(c) % 3; }

// The Euler sequence of a joint's rotation channels, in their order; a joint with one or two
// rotation channels gets the missing axes appended (with angle 0), so every joint has a
// three-angle sequence that reproduces its rotation.
AxisSequence sequenceOf(const std::vector<int>& axes) {
  AxisSequence s{{0, 1, 2}};
  std::vector<int> out = axes;
  for (int axis = 0; axis < 3 && out.size() < 3; ++axis) {
    if (std::find(out.begin(), out.end(), axis) == out.end()) out.push_back(axis);
  }
  for (int n = 0; n < 3; ++n) s.axes[n] = out[n];
  return s;
}

}  // namespace

Clip tracksFromBvh(const BvhClip& clip, double scale) {
  Clip out;
  std::vector<double> times(clip.frames);
  for (size_t f = 0; f < clip.frames; ++f) times[f] = static_cast<double>(f) * clip.frame_time;  // from the index
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    std::vector<int> rotation_axes;
    std::vector<size_t> rotation_columns;
    int position_column[3] = {-1, -1, -1};
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      if (isRotation(joint.channels[c])) {
        rotation_axes.push_back(axisOf(joint.channels[c]));
        rotation_columns.push_back(joint.first_channel + c);
      } else {
        position_column[axisOf(joint.channels[c])] = static_cast<int>(joint.first_channel + c);
      }
    }
    if (!rotation_axes.empty()) {
      Track t;
      t.target = joint.name;
      t.node = static_cast<int>(j);
      t.path = Path::kRotation;
      t.interpolation = Interpolation::kSlerp;
      t.format = {Representation::kEuler, {sequenceOf(rotation_axes), EulerFrame::kIntrinsic}};
      t.storage = "BVH " + toString(t.format.euler.sequence) + " degrees";
      t.times = times;
      t.parameters.resize(clip.frames * 3, 0.0);
      t.rotations.resize(clip.frames);
      for (size_t f = 0; f < clip.frames; ++f) {
        const double* row = &clip.motion[f * clip.channel_count];
        double* p = &t.parameters[f * 3];
        for (size_t r = 0; r < rotation_columns.size(); ++r) p[r] = row[rotation_columns[r]] * kPi / 180.0;
        t.rotations[f] = quatFromParameters(t.format, p);
      }
      out.tracks.push_back(std::move(t));
    }
    if (position_column[0] >= 0 || position_column[1] >= 0 || position_column[2] >= 0) {
      Track t;
      t.target = joint.name;
      t.node = static_cast<int>(j);
      t.path = Path::kTranslation;
      t.interpolation = Interpolation::kLinear;
      t.width = 3;
      t.storage = "BVH position";
      t.times = times;
      t.values.resize(clip.frames * 3);
      for (size_t f = 0; f < clip.frames; ++f) {
        const double* row = &clip.motion[f * clip.channel_count];
        for (int a = 0; a < 3; ++a) {
          t.values[f * 3 + a] = scale * (position_column[a] >= 0 ? row[position_column[a]] : joint.offset[a]);
        }
      }
      out.tracks.push_back(std::move(t));
    }
  }
  return out;
}

std::shared_ptr<GltfAsset> bvhSkeleton(const BvhClip& clip, double scale) {
  auto asset = std::make_shared<GltfAsset>();
  json nodes = json::array();
  json roots = json::array();
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    json node = {{"name", joint.name}};
    if (joint.offset[0] != 0 || joint.offset[1] != 0 || joint.offset[2] != 0) {
      node["translation"] = {joint.offset[0] * scale, joint.offset[1] * scale, joint.offset[2] * scale};
    }
    nodes.push_back(node);
    if (joint.parent < 0) {
      roots.push_back(j);
    } else {
      json& parent = nodes[joint.parent];
      if (!parent.contains("children")) parent["children"] = json::array();
      parent["children"].push_back(j);
    }
  }
  asset->document = {{"asset", {{"version", "2.0"}, {"generator", std::string("rotkey ") + ROTKEY_VERSION_STRING}}},
                     {"scene", 0},
                     {"scenes", json::array({{{"nodes", roots}}})},
                     {"nodes", nodes}};
  asset->folder = ".";
  return asset;
}

}  // namespace rotkey::io
