// BVH motion capture (Biovision hierarchy), input only.
//
// Conventions (as the format's writers use it): a joint's rotation channels, in the order
// listed, are intrinsic Euler angles in degrees (CHANNELS ... Zrotation Xrotation Yrotation is
// R = Rz·Rx·Ry); a joint's local translation is its OFFSET, or its position channels where it
// has them (they give the full local position, not an addition to the OFFSET: CMU and PyMO
// files have root positions equal to OFFSET plus motion, never double it). Frames are samples
// FrameTime apart; rotkey plays between them with slerp, the short way, so a ±180° wrap in the
// data is never turned into a full spin.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rotkey/io/gltf.hpp"
#include "rotkey/status.hpp"
#include "rotkey/track.hpp"

namespace rotkey::io {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

struct BvhJoint {
  std::string name;  // End Sites are named after their parent: "<parent>_End"
  int parent = -1;
  double offset[3] = {0, 0, 0};
  std::vector<BvhChannel> channels;
  size_t first_channel = 0;  // index of its first channel within a frame
  bool end_site = false;
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // parents before children
  size_t channel_count = 0;
  size_t frames = 0;
  double frame_time = 0;
  std::vector<double> motion;  // frames × channel_count numbers
};

struct BvhReadOptions {
  bool strict = false;  // a Frames: header that disagrees with the data is an error
};

// Errors name the line ("line 12: ..."). A frame count that disagrees with the frame lines
// present is a warning naming both (the lines present are used), or an error when strict.
Result<BvhClip> readBvh(std::string_view text, const BvhReadOptions& options, Warnings* warnings);

// The tracks of a clip: one Euler rotation track per joint with rotation channels (its channel
// order, intrinsic, slerp between frames) and a translation track per joint with position
// channels, scaled by `scale`. Tracks carry node indices into bvhSkeleton's nodes.
Clip tracksFromBvh(const BvhClip& clip, double scale);

// A glTF asset with the skeleton: one node per joint and End Site, named after them, children
// in hierarchy order, rest translations from OFFSET × scale, and a scene holding the root.
std::shared_ptr<GltfAsset> bvhSkeleton(const BvhClip& clip, double scale);

}  // namespace rotkey::io
