#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "gltf_asset.hpp"
#include "rotkey/io/fbx.hpp"
#include "rotkey/number_format.hpp"
#include "rotkey/refine.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

constexpr double kDegree = kPi / 180.0;
// FBX stores tangents as float32: a weight this close to a third is an unweighted tangent.
constexpr double kThirdSlack = 1e-6;
constexpr int kChecksPerSegment = 16;

Quat xyzRotation(const Vec3& degrees) { return quatFromEuler(degrees * kDegree, {{{0, 1, 2}}, EulerFrame::kExtrinsic}); }

bool isZero(const Vec3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// How one node's transform follows from its curves, with the conversion folded in.
struct NodeTransform {
  const FbxNode* node = nullptr;
  Quat pre, post, axes;  // axes: the root's turn to glTF's axes (identity below the roots)
  Mat3 axes_matrix{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  double length_scale = 1;

  Vec3 angles(const AnimCurve* rotation, double t) const {  // radians, in the order's sequence
    const Vec3 xyz(evaluateCurve(rotation[0], t), evaluateCurve(rotation[1], t), evaluateCurve(rotation[2], t));
    const auto& axes_of = node->order.sequence.axes;
    return Vec3(xyz[axes_of[0]], xyz[axes_of[1]], xyz[axes_of[2]]) * kDegree;
  }
  Quat localRotation(const AnimCurve* rotation, double t) const {  // Rpre · R · Rpost⁻¹
    return quatMultiply(quatMultiply(pre, quatFromEuler(angles(rotation, t), node->order)), post);
  }
  Quat rotation(const AnimCurve* rotation_curves, double t) const { return quatNormalize(quatMultiply(axes, localRotation(rotation_curves, t))); }
  Vec3 scaling(const AnimCurve* scaling_curves, double t) const {
    return Vec3(evaluateCurve(scaling_curves[0], t), evaluateCurve(scaling_curves[1], t), evaluateCurve(scaling_curves[2], t));
  }
  // T + Roff + Rp + Q·(Soff + Sp − Rp − S∘Sp): the local transform's translation once the
  // pivots are folded into it, then scaled and turned to glTF's axes.
  Vec3 translation(const FbxNodeCurves& c, double t) const {
    const FbxNode& n = *node;
    const Vec3 T(evaluateCurve(c.translation[0], t), evaluateCurve(c.translation[1], t), evaluateCurve(c.translation[2], t));
    const Vec3 lever = n.scaling_offset + n.scaling_pivot - n.rotation_pivot - scaling(c.scaling, t) * n.scaling_pivot;
    Vec3 p = T + n.rotation_offset + n.rotation_pivot;
    if (!isZero(lever)) p += rotateVector(localRotation(c.rotation, t), lever);
    return length_scale * turn(p);
  }
  Vec3 turn(const Vec3& v) const {
    const Mat3& m = axes_matrix;
    return Vec3(m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z);
  }
};

// A node's curves when no stack animates it: each component its property's value.
FbxNodeCurves restCurves(const FbxNode& node, int index) {
  FbxNodeCurves c;
  c.node = index;
  for (int i = 0; i < 3; ++i) {
    c.translation[i].default_value = node.translation[i];
    c.rotation[i].default_value = node.rotation[i];
    c.scaling[i].default_value = node.scaling[i];
  }
  return c;
}

void addTimes(const AnimCurve* curves, std::vector<double>& times) {
  for (int c = 0; c < 3; ++c) {
    for (const CurveKey& k : curves[c].keys) times.push_back(k.time);
  }
}

std::vector<double> mergedTimes(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

// The key of `curve` whose segment covers (t0, t1), or null where the curve holds (before its
// first key, after its last, or no keys): merged times include every key, so one segment does.
const CurveKey* segmentOver(const AnimCurve& curve, double t0, double t1) {
  const std::vector<CurveKey>& keys = curve.keys;
  if (keys.size() < 2 || !(t0 >= keys.front().time) || !(t1 <= keys.back().time)) return nullptr;
  const auto next = std::upper_bound(keys.begin(), keys.end(), t0, [](double t, const CurveKey& k) { return t < k.time; });
  return &*(next - 1);
}

enum class Shape { kStep, kLinear, kHermite, kOther };

// What the curves are between merged times: holds, lines, unweighted cubics (Hermite), or none
// of these (weighted tangents, a hold of the next value, mixed holds and slopes).
Shape shapeOf(const AnimCurve* curves, const std::vector<double>& times) {
  bool step = true, linear = true, hermite = true;
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const CurveKey* a = segmentOver(curves[c], times[k], times[k + 1]);
      if (a == nullptr) continue;  // holds: a line, a hold and a Hermite alike
      const CurveKey& b = *(a + 1);
      const bool flat = a->value == b.value;
      switch (a->to_next) {
        case CurveSegment::kConstant:
          if (!flat) linear = hermite = false;
          break;
        case CurveSegment::kConstantNext: step = linear = hermite = false; break;
        case CurveSegment::kLinear: step = false; break;
        case CurveSegment::kCubic: {
          const double h = b.time - a->time;
          const bool unweighted = std::fabs(a->right_dx - h / 3) <= kThirdSlack * h && std::fabs(b.left_dx - h / 3) <= kThirdSlack * h;
          const bool straight = std::fabs(a->right_dy - (b.value - a->value) / 3) <= 1e-12 * (1 + std::fabs(a->value)) &&
                                std::fabs(b.left_dy - (b.value - a->value) / 3) <= 1e-12 * (1 + std::fabs(b.value));
          step = false;
          linear = linear && unweighted && straight;
          hermite = hermite && unweighted;
          break;
        }
      }
    }
  }
  return step ? Shape::kStep : linear ? Shape::kLinear : hermite ? Shape::kHermite : Shape::kOther;
}

// d(value)/dt of an unweighted cubic, a line or a hold at t within the segment from key a.
double slopeAt(const CurveKey& a, double t) {
  const CurveKey& b = *(&a + 1);
  const double h = b.time - a.time;
  switch (a.to_next) {
    case CurveSegment::kLinear: return (b.value - a.value) / h;
    case CurveSegment::kCubic: {
      const double s = (t - a.time) / h, r = 1 - s;
      const double y1 = a.value + a.right_dy, y2 = b.value - b.left_dy;
      return 3 * (r * r * (y1 - a.value) + 2 * r * s * (y2 - y1) + s * s * (b.value - y2)) / h;
    }
    default: return 0;
  }
}

// Keys at `times` plus midpoints inserted until linear playback is within `tolerance` of
// `curve` at kChecksPerSegment points of every segment (closer than kMinKeyIntervalSeconds
// no key is inserted). Returns the largest error seen.
double refineValues(const std::function<Vec3(double)>& curve, const std::vector<double>& times, double tolerance, Track& out) {
  double worst = 0;
  std::function<void(double, double, const Vec3&, const Vec3&, int)> refine = [&](double t0, double t1, const Vec3& v0, const Vec3& v1, int depth) {
    double error = 0;
    for (int i = 1; i < kChecksPerSegment; ++i) {
      const double u = static_cast<double>(i) / kChecksPerSegment;
      const Vec3 d = curve(t0 + (t1 - t0) * u) - (v0 + (v1 - v0) * u);
      error = std::max(error, std::max(std::fabs(d.x), std::max(std::fabs(d.y), std::fabs(d.z))));
    }
    const double mid = 0.5 * (t0 + t1);
    if (error > tolerance && depth < 40 && mid - t0 >= kMinKeyIntervalSeconds) {
      const Vec3 vm = curve(mid);
      refine(t0, mid, v0, vm, depth + 1);
      refine(mid, t1, vm, v1, depth + 1);
      return;
    }
    worst = std::max(worst, error);
    out.times.push_back(t1);
    out.values.insert(out.values.end(), {v1.x, v1.y, v1.z});
  };
  Vec3 v0 = curve(times[0]);
  out.times.push_back(times[0]);
  out.values.insert(out.values.end(), {v0.x, v0.y, v0.z});
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    const Vec3 v1 = curve(times[k + 1]);
    refine(times[k], times[k + 1], v0, v1, 0);
    v0 = v1;
  }
  return worst;
}

// A translation or scale track: out(t) = offset + scale · M · (c0(t), c1(t), c2(t)), kept as
// LINEAR, STEP or CUBICSPLINE keys where that is exact, else refined.
void valueTrack(const AnimCurve* curves, const std::vector<double>& times, const std::function<Vec3(double)>& curve,
                const std::function<Vec3(const Vec3&)>& linear_part, Track& t, double* max_error) {
  const Shape shape = shapeOf(curves, times);
  if (shape == Shape::kOther) {
    *max_error = std::max(*max_error, refineValues(curve, times, kFbxValueTolerance, t));
    t.interpolation = Interpolation::kLinear;
    return;
  }
  t.times = times;
  for (double time : times) {
    const Vec3 v = curve(time);
    t.values.insert(t.values.end(), {v.x, v.y, v.z});
  }
  t.interpolation = shape == Shape::kStep ? Interpolation::kStep : shape == Shape::kLinear ? Interpolation::kLinear : Interpolation::kCubicSpline;
  if (shape != Shape::kHermite) return;
  const size_t n = times.size();
  t.in_tangents.assign(3 * n, 0.0);
  t.out_tangents.assign(3 * n, 0.0);
  for (size_t k = 0; k + 1 < n; ++k) {
    Vec3 out_slope(0, 0, 0), in_slope(0, 0, 0);
    for (int c = 0; c < 3; ++c) {
      const CurveKey* a = segmentOver(curves[c], times[k], times[k + 1]);
      if (a == nullptr) continue;
      out_slope[c] = slopeAt(*a, times[k]);
      in_slope[c] = slopeAt(*a, times[k + 1]);
    }
    const Vec3 out_tangent = linear_part(out_slope), in_tangent = linear_part(in_slope);
    for (int c = 0; c < 3; ++c) {
      t.out_tangents[3 * k + c] = out_tangent[c];
      t.in_tangents[3 * (k + 1) + c] = in_tangent[c];
    }
  }
}

std::string describe(const AnimCurve* curves) {
  bool kinds[4] = {false, false, false, false};
  for (int c = 0; c < 3; ++c) {
    for (size_t k = 0; k + 1 < curves[c].keys.size(); ++k) kinds[static_cast<int>(curves[c].keys[k].to_next)] = true;
  }
  std::string out;
  const char* names[] = {"constant", "constant-next", "linear", "cubic"};
  for (int i = 0; i < 4; ++i) {
    if (kinds[i]) out += (out.empty() ? "" : ", ") + std::string(names[i]);
  }
  return out.empty() ? "one key" : out;
}

double determinant(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}  // namespace

Result<FbxInput> tracksFromFbx(const FbxScene& scene, const FbxConversion& conversion, Warnings* warnings) {
  FbxInput out;
  const bool turn_axes = !conversion.keep_axes && scene.axes != Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  if (turn_axes && !(determinant(scene.axes) > 0)) {
    return Status{Code::kInvalidInput, "the file's axes", scene.axes_name + " is left-handed: no rotation turns it into glTF's; pass --keep-axes to keep them"};
  }
  const double length_scale = conversion.scale.value_or(scene.unit_meters);
  const Quat axes = turn_axes ? quatFromRotationMatrix(scene.axes) : identityQuat();

  std::vector<NodeTransform> transforms(scene.nodes.size());
  std::vector<bool> scaled(scene.nodes.size(), false);  // the node or an ancestor scales, in some stack or at rest
  for (const FbxStack& stack : scene.stacks) {
    for (const FbxNodeCurves& c : stack.nodes) {
      if (c.animated[2]) scaled[c.node] = true;
    }
  }
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const FbxNode& n = scene.nodes[i];
    const std::string where = "node \"" + n.name + "\"";
    NodeTransform& x = transforms[i];
    x.node = &n;
    x.pre = xyzRotation(n.pre_rotation);
    x.post = quatConjugate(xyzRotation(n.post_rotation));
    x.length_scale = length_scale;
    if (n.parent < 0 && turn_axes) {
      x.axes = axes;
      x.axes_matrix = scene.axes;
    } else {
      x.axes = identityQuat();
    }
    if (n.scaling != Vec3(1, 1, 1)) scaled[i] = true;
    const bool parent_scaled = n.parent >= 0 && scaled[n.parent];
    if (parent_scaled) scaled[i] = true;
    if (!n.normal_inheritance && parent_scaled) {
      return Status{Code::kInvalidInput, where, "inherits its parent's scale in a way glTF cannot play (InheritType RSrs or Rrs, with a scaled parent)"};
    }
    if (n.spheric_order) {
      bool rotated = !isZero(n.rotation);
      for (const FbxStack& stack : scene.stacks) {
        for (const FbxNodeCurves& c : stack.nodes) rotated = rotated || (c.node == static_cast<int>(i) && c.animated[1]);
      }
      if (rotated) return Status{Code::kInvalidInput, where, "rotates in the spheric rotation order, which is not Euler angles"};
    }
  }

  // The nodes, with their rest transforms.
  json nodes = json::array(), roots = json::array();
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const FbxNode& n = scene.nodes[i];
    const FbxNodeCurves rest = restCurves(n, static_cast<int>(i));
    const Vec3 t = transforms[i].translation(rest, 0);
    const Quat r = transforms[i].rotation(rest.rotation, 0);
    const Vec3 s = transforms[i].scaling(rest.scaling, 0);
    json node = {{"name", n.name}};
    if (!isZero(t)) node["translation"] = {t.x, t.y, t.z};
    if (r != identityQuat()) node["rotation"] = {r.x, r.y, r.z, r.w};
    if (s != Vec3(1, 1, 1)) node["scale"] = {s.x, s.y, s.z};
    nodes.push_back(node);
    if (n.parent < 0) {
      roots.push_back(i);
    } else {
      json& parent = nodes[n.parent];
      if (!parent.contains("children")) parent["children"] = json::array();
      parent["children"].push_back(i);
    }
  }
  out.asset = std::make_shared<GltfAsset>();
  out.asset->document = {{"asset", {{"version", "2.0"}, {"generator", std::string("rotkey ") + ROTKEY_VERSION_STRING}}},
                         {"scene", 0},
                         {"scenes", json::array({{{"nodes", roots}}})},
                         {"nodes", nodes}};
  out.asset->folder = ".";

  // The tracks, one animation per stack (names made unique: equal names would merge).
  std::map<std::string, int> names_used;
  double refined_error = 0;
  size_t refined_tracks = 0;
  for (const FbxStack& stack : scene.stacks) {
    std::string animation = stack.name;
    if (names_used[animation]++ > 0) animation += " (" + std::to_string(names_used[stack.name]) + ")";
    if (stack.nodes.empty() && warnings != nullptr) {
      warnings->push_back("animation stack \"" + stack.name + "\" animates no node's translation, rotation or scale; it is left out");
    }
    for (const FbxNodeCurves& c : stack.nodes) {
      const NodeTransform& x = transforms[c.node];
      const FbxNode& n = scene.nodes[c.node];
      auto base = [&](Path path) {
        Track t;
        t.target = n.name;
        t.node = c.node;
        t.animation = animation;
        t.path = path;
        return t;
      };
      if (c.animated[1]) {
        Track t = base(Path::kRotation);
        std::vector<double> times;
        addTimes(c.rotation, times);
        t.times = mergedTimes(std::move(times));
        t.storage = "FBX Lcl Rotation " + toString(n.order.sequence) + " (" + describe(c.rotation) + ")";
        const Shape shape = shapeOf(c.rotation, t.times);
        const bool plain = x.pre == identityQuat() && x.post == identityQuat() && x.axes == identityQuat();
        t.rotations.reserve(t.times.size());
        for (double time : t.times) t.rotations.push_back(x.rotation(c.rotation, time));
        if (shape == Shape::kStep) {
          t.interpolation = Interpolation::kStep;
        } else if (shape == Shape::kLinear && plain) {
          // Each angle linear between keys: the per-angle interpolation of Euler keys.
          t.interpolation = Interpolation::kLinear;
          t.format = {Representation::kEuler, n.order};
          for (double time : t.times) {
            const Vec3 a = x.angles(c.rotation, time);
            t.parameters.insert(t.parameters.end(), {a.x, a.y, a.z});
          }
        } else {
          auto curves = std::make_shared<EulerCurves>();
          curves->euler = n.order;
          const auto& axes_of = n.order.sequence.axes;
          for (int a = 0; a < 3; ++a) {
            AnimCurve angle = c.rotation[axes_of[a]];  // degrees to radians, in the sequence's order
            angle.default_value *= kDegree;
            for (CurveKey& k : angle.keys) {
              k.value *= kDegree;
              k.right_dy *= kDegree;
              k.left_dy *= kDegree;
            }
            curves->angles[a] = std::move(angle);
          }
          curves->pre = quatMultiply(x.axes, x.pre);
          curves->post = x.post;
          t.interpolation = Interpolation::kEulerCurves;
          t.format = {Representation::kEuler, n.order};
          t.euler_curves = std::move(curves);
        }
        out.clip.tracks.push_back(std::move(t));
      }
      // The pivots' lever Soff + Sp − Rp − S∘Sp turns with the rotation: where it is not zero
      // and the rotation (or the scale stretching it) is animated, the origin moves with them.
      const Vec3 lever_constant = n.scaling_offset + n.scaling_pivot - n.rotation_pivot;
      const bool lever_moves = !isZero(n.scaling_pivot) && c.animated[2];
      const bool lever_zero = isZero(lever_constant - x.scaling(c.scaling, 0) * n.scaling_pivot);
      const bool rotation_moves_origin = lever_moves || (c.animated[1] && !lever_zero);
      if (c.animated[0] || rotation_moves_origin) {
        Track t = base(Path::kTranslation);
        t.width = 3;
        std::vector<double> times;
        addTimes(c.translation, times);
        if (rotation_moves_origin) {
          addTimes(c.rotation, times);
          addTimes(c.scaling, times);
        }
        times = mergedTimes(std::move(times));
        t.storage = "FBX Lcl Translation (" + describe(c.translation) + ")";
        const auto curve = [&](double time) { return x.translation(c, time); };
        const auto linear_part = [&](const Vec3& v) { return x.length_scale * x.turn(v); };
        double error = 0;
        if (rotation_moves_origin) {
          // The pivots move the node's origin with its rotation: no key type of glTF plays that.
          error = refineValues(curve, times, kFbxValueTolerance, t);
          t.interpolation = Interpolation::kLinear;
          t.storage += ", moved by pivots";
          ++refined_tracks;
        } else {
          const bool other = shapeOf(c.translation, times) == Shape::kOther;
          valueTrack(c.translation, times, curve, linear_part, t, &error);
          if (other) ++refined_tracks;
        }
        refined_error = std::max(refined_error, error);
        out.clip.tracks.push_back(std::move(t));
      }
      if (c.animated[2]) {
        Track t = base(Path::kScale);
        t.width = 3;
        std::vector<double> times;
        addTimes(c.scaling, times);
        times = mergedTimes(std::move(times));
        t.storage = "FBX Lcl Scaling (" + describe(c.scaling) + ")";
        double error = 0;
        if (shapeOf(c.scaling, times) == Shape::kOther) ++refined_tracks;
        valueTrack(c.scaling, times, [&](double time) { return x.scaling(c.scaling, time); }, [](const Vec3& v) { return v; }, t, &error);
        refined_error = std::max(refined_error, error);
        out.clip.tracks.push_back(std::move(t));
      }
    }
  }

  size_t bones = 0;
  for (const FbxNode& n : scene.nodes) bones += n.kind == "bone";
  out.notes.push_back("FBX: " + std::to_string(scene.nodes.size()) + " nodes (" + std::to_string(bones) + " bones), " +
                      std::to_string(scene.stacks.size()) + " animation stacks");
  if (scene.meshes > 0 || scene.skins > 0) {
    out.notes.push_back("FBX: " + std::to_string(scene.meshes) + " meshes and " + std::to_string(scene.skins) +
                        " skins are not read (their nodes are); apply the motion to a glTF of the same character with --into");
  }
  out.notes.push_back("FBX: lengths × " + formatNumberShort(length_scale) + (conversion.scale ? " (--scale)" : " (the file's unit in metres)"));
  out.notes.push_back(std::string("FBX: axes ") + scene.axes_name + (turn_axes ? ", turned to glTF's (+Y up) at the roots" : ", kept"));
  if (refined_tracks > 0) {
    out.notes.push_back("FBX: " + std::to_string(refined_tracks) + " translation or scale curves are not lines or unweighted cubics; keys inserted, within " +
                        formatNumberShort(refined_error) + " at the check points");
  }
  return out;
}

}  // namespace rotkey::io
