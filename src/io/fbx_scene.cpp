// The only file that sees ufbx: the scene it loads becomes a plain FbxScene.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "rotkey/io/fbx.hpp"
#include "ufbx.h"

namespace rotkey::io {
namespace {

struct SceneDeleter {
  void operator()(ufbx_scene* scene) const { ufbx_free_scene(scene); }
};

std::string text(const ufbx_string& s) { return std::string(s.data, s.length); }

Vec3 vec3(const ufbx_vec3& v) { return Vec3(v.x, v.y, v.z); }

Vec3 findVec3(const ufbx_props& props, const char* name, double fallback) {
  ufbx_vec3 fallbacks;
  fallbacks.x = fallbacks.y = fallbacks.z = fallback;
  return vec3(ufbx_find_vec3(&props, name, fallbacks));
}

// FBX's "XYZ" applies X first (R = Rz·Ry·Rx): the extrinsic x-y-z sequence, angles in x, y, z
// order permuted to the sequence's by the caller.
AxisSequence sequenceOf(ufbx_rotation_order order) {
  switch (order) {
    case UFBX_ROTATION_ORDER_XYZ: return {{0, 1, 2}};
    case UFBX_ROTATION_ORDER_XZY: return {{0, 2, 1}};
    case UFBX_ROTATION_ORDER_YZX: return {{1, 2, 0}};
    case UFBX_ROTATION_ORDER_YXZ: return {{1, 0, 2}};
    case UFBX_ROTATION_ORDER_ZXY: return {{2, 0, 1}};
    case UFBX_ROTATION_ORDER_ZYX: return {{2, 1, 0}};
    default: return {{0, 1, 2}};
  }
}

const char* kindOf(const ufbx_node& node) {
  if (node.bone != nullptr) return "bone";
  if (node.mesh != nullptr) return "mesh";
  if (node.camera != nullptr) return "camera";
  if (node.light != nullptr) return "light";
  if (node.attrib == nullptr) return "null";
  return "other";
}

// One file axis as a glTF row entry: +X is (1, 0, 0) over the file's x, y, z.
bool axisVector(ufbx_coordinate_axis axis, double out[3]) {
  out[0] = out[1] = out[2] = 0;
  if (axis == UFBX_COORDINATE_AXIS_UNKNOWN || static_cast<int>(axis) > 5) return false;
  const int index = static_cast<int>(axis) / 2;
  out[index] = static_cast<int>(axis) % 2 == 0 ? 1.0 : -1.0;
  return true;
}

const char* axisName(ufbx_coordinate_axis axis) {
  static const char* names[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return static_cast<int>(axis) >= 0 && static_cast<int>(axis) <= 5 ? names[axis] : "?";
}

AnimCurve curveOf(const ufbx_anim_curve* curve, double default_value, double shift, const std::string& where, Warnings* warnings) {
  AnimCurve out;
  out.default_value = default_value;
  if (curve == nullptr) return out;
  out.keys.reserve(curve->keyframes.count);
  for (size_t k = 0; k < curve->keyframes.count; ++k) {
    const ufbx_keyframe& key = curve->keyframes.data[k];
    CurveKey c;
    c.time = key.time + shift;
    c.value = key.value;
    switch (key.interpolation) {
      case UFBX_INTERPOLATION_CONSTANT_PREV: c.to_next = CurveSegment::kConstant; break;
      case UFBX_INTERPOLATION_CONSTANT_NEXT: c.to_next = CurveSegment::kConstantNext; break;
      case UFBX_INTERPOLATION_CUBIC: c.to_next = CurveSegment::kCubic; break;
      default: c.to_next = CurveSegment::kLinear; break;
    }
    c.right_dx = key.right.dx;
    c.right_dy = key.right.dy;
    c.left_dx = key.left.dx;
    c.left_dy = key.left.dy;
    // Two keys at one time keep the later value; a key that goes back in time is dropped (the
    // curve's keys must increase: evaluation searches them).
    if (!out.keys.empty() && !(c.time > out.keys.back().time)) {
      if (c.time == out.keys.back().time) out.keys.back() = c;
      continue;
    }
    out.keys.push_back(c);
  }
  const bool constant_ends = curve->pre_extrapolation.mode == UFBX_EXTRAPOLATION_CONSTANT &&
                             curve->post_extrapolation.mode == UFBX_EXTRAPOLATION_CONSTANT;
  if (!constant_ends && warnings != nullptr && out.keys.size() > 1) {
    warnings->push_back(where + ": the curve repeats or extrapolates beyond its keys; rotkey holds its end values there");
  }
  return out;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Result<FbxScene> readFbx(std::string_view bytes, Warnings* warnings) {
  ufbx_load_opts opts;
  std::memset(&opts, 0, sizeof opts);
  const size_t memory = kFbxBaseMemory + std::min(bytes.size(), (SIZE_MAX - kFbxBaseMemory) / kFbxMemoryPerByte) * kFbxMemoryPerByte;
  opts.temp_allocator.memory_limit = memory;
  opts.result_allocator.memory_limit = memory;
  opts.node_depth_limit = kFbxMaxNodeDepth;
  opts.ignore_geometry = true;  // meshes and skins are not read (yet); their nodes are
  opts.ignore_embedded = true;
  opts.load_external_files = false;
  opts.unicode_error_handling = UFBX_UNICODE_ERROR_HANDLING_REPLACEMENT_CHARACTER;
  ufbx_error error;
  std::unique_ptr<ufbx_scene, SceneDeleter> scene(ufbx_load_memory(bytes.data(), bytes.size(), &opts, &error));
  if (!scene) {
    std::string message = "not a readable FBX file: " + text(error.description);
    if (error.info_length > 0) message += " (" + std::string(error.info, error.info_length) + ")";
    if (error.type == UFBX_ERROR_MEMORY_LIMIT) message += "; the file asks for more than " + std::to_string(memory >> 20) + " MiB";
    return Status{Code::kInvalidInput, "", message};
  }

  FbxScene out;
  const ufbx_scene_settings& settings = scene->settings;
  out.unit_meters = settings.unit_meters > 0 && std::isfinite(settings.unit_meters) ? settings.unit_meters : 0.01;
  double right[3], up[3], front[3];
  if (axisVector(settings.axes.right, right) && axisVector(settings.axes.up, up) && axisVector(settings.axes.front, front)) {
    for (int i = 0; i < 3; ++i) {
      out.axes[0][i] = right[i];
      out.axes[1][i] = up[i];
      out.axes[2][i] = front[i];
    }
  }
  out.axes_name = std::string("right ") + axisName(settings.axes.right) + ", up " + axisName(settings.axes.up) + ", front " + axisName(settings.axes.front);
  out.meshes = scene->meshes.count;
  out.skins = scene->skin_deformers.count;

  // Nodes in depth-first order from the implicit root, which is not one of them.
  std::vector<std::pair<const ufbx_node*, int>> stack;
  for (size_t c = scene->root_node->children.count; c-- > 0;) stack.push_back({scene->root_node->children.data[c], -1});
  std::vector<int> index_of(scene->nodes.count, -1);
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    if (node->typed_id >= index_of.size()) continue;
    if (index_of[node->typed_id] >= 0) continue;  // ufbx gives a tree; a second visit would be a cycle
    const int index = static_cast<int>(out.nodes.size());
    index_of[node->typed_id] = index;
    FbxNode n;
    n.name = text(node->name);
    n.parent = parent;
    n.kind = kindOf(*node);
    const ufbx_props& props = node->props;
    n.spheric_order = node->rotation_order == UFBX_ROTATION_ORDER_SPHERIC;
    if (node->use_rotation_space) {
      n.order = {sequenceOf(node->rotation_order), EulerFrame::kExtrinsic};
      n.pre_rotation = findVec3(props, UFBX_PreRotation, 0);
      n.post_rotation = findVec3(props, UFBX_PostRotation, 0);
    } else {
      n.spheric_order = false;  // the order is not used
    }
    n.rotation_offset = findVec3(props, UFBX_RotationOffset, 0);
    n.rotation_pivot = findVec3(props, UFBX_RotationPivot, 0);
    n.scaling_offset = findVec3(props, UFBX_ScalingOffset, 0);
    n.scaling_pivot = findVec3(props, UFBX_ScalingPivot, 0);
    n.translation = findVec3(props, UFBX_Lcl_Translation, 0);
    n.rotation = findVec3(props, UFBX_Lcl_Rotation, 0);
    n.scaling = findVec3(props, UFBX_Lcl_Scaling, 1);
    n.normal_inheritance = node->original_inherit_mode == UFBX_INHERIT_MODE_NORMAL;
    for (const Vec3* v : {&n.pre_rotation, &n.post_rotation, &n.rotation_offset, &n.rotation_pivot, &n.scaling_offset,
                          &n.scaling_pivot, &n.translation, &n.rotation, &n.scaling}) {
      if (!finite(*v)) return Status{Code::kInvalidInput, "node \"" + n.name + "\"", "a transform property is not a finite number"};
    }
    out.nodes.push_back(std::move(n));
    for (size_t c = node->children.count; c-- > 0;) stack.push_back({node->children.data[c], index});
  }

  // Times start at 0: a stack that begins before 0 (or has keys before it) is shifted.
  for (size_t s = 0; s < scene->anim_stacks.count; ++s) {
    const ufbx_anim_stack* source = scene->anim_stacks.data[s];
    FbxStack stack_out;
    stack_out.name = text(source->name);
    const std::string where = "animation stack \"" + stack_out.name + "\"";
    if (source->layers.count == 0) continue;
    if (source->layers.count > 1) {
      return Status{Code::kInvalidInput, where, "has " + std::to_string(source->layers.count) +
                                                    " animation layers, which blend; rotkey reads stacks of one layer (merge the layers in the package that wrote it)"};
    }
    const ufbx_anim_layer* layer = source->layers.data[0];
    // One layer replaces the properties' values whatever its blend mode, unless it is weighted.
    if (layer->weight_is_animated || std::fabs(layer->weight - 1.0) > 1e-9) {
      return Status{Code::kInvalidInput, where, "its layer has a weight below 100%, which blends it with the rest pose; rotkey does not play that"};
    }
    double earliest = std::min(0.0, source->time_begin);
    for (size_t p = 0; p < layer->anim_props.count; ++p) {
      const ufbx_anim_value* value = layer->anim_props.data[p].anim_value;
      for (int c = 0; c < 3 && value != nullptr; ++c) {
        if (value->curves[c] != nullptr && value->curves[c]->keyframes.count > 0) earliest = std::min(earliest, value->curves[c]->keyframes.data[0].time);
      }
    }
    if (!std::isfinite(earliest)) return Status{Code::kInvalidInput, where, "a key time is not a finite number"};
    const double shift = -earliest;
    if (shift > 0 && warnings != nullptr) warnings->push_back(where + " begins before time 0; its times are shifted by " + std::to_string(shift) + " s to start at 0");

    std::vector<int> slot(out.nodes.size(), -1);
    for (size_t p = 0; p < layer->anim_props.count; ++p) {
      const ufbx_anim_prop& prop = layer->anim_props.data[p];
      const ufbx_node* node = ufbx_as_node(prop.element);
      if (node == nullptr || node->is_root || node->typed_id >= index_of.size() || index_of[node->typed_id] < 0) continue;
      const int n = index_of[node->typed_id];
      const std::string name = text(prop.prop_name);
      const int path = name == UFBX_Lcl_Translation ? 0 : name == UFBX_Lcl_Rotation ? 1 : name == UFBX_Lcl_Scaling ? 2 : -1;
      const std::string node_where = where + ", node \"" + out.nodes[n].name + "\", " + name;
      if (path < 0) {
        for (const char* moving : {UFBX_PreRotation, UFBX_PostRotation, UFBX_RotationPivot, UFBX_ScalingPivot, UFBX_RotationOffset, UFBX_ScalingOffset}) {
          if (name == moving) return Status{Code::kInvalidInput, node_where, "is animated; rotkey reads animated Lcl Translation, Lcl Rotation and Lcl Scaling only"};
        }
        continue;  // visibility, custom properties: not a transform
      }
      if (slot[n] < 0) {
        slot[n] = static_cast<int>(stack_out.nodes.size());
        FbxNodeCurves curves;
        curves.node = n;
        const FbxNode& rest = out.nodes[n];
        for (int c = 0; c < 3; ++c) {
          curves.translation[c].default_value = rest.translation[c];
          curves.rotation[c].default_value = rest.rotation[c];
          curves.scaling[c].default_value = rest.scaling[c];
        }
        stack_out.nodes.push_back(std::move(curves));
      }
      FbxNodeCurves& curves = stack_out.nodes[slot[n]];
      AnimCurve* target = path == 0 ? curves.translation : path == 1 ? curves.rotation : curves.scaling;
      for (int c = 0; c < 3; ++c) {
        const ufbx_anim_curve* curve = prop.anim_value->curves[c];
        const double fallback = curve == nullptr ? prop.anim_value->default_value.v[c] : target[c].default_value;
        target[c] = curveOf(curve, fallback, shift, node_where + " " + "XYZ"[c], warnings);
        for (const CurveKey& key : target[c].keys) {
          if (!std::isfinite(key.time) || !std::isfinite(key.value) || !std::isfinite(key.right_dx) || !std::isfinite(key.right_dy) ||
              !std::isfinite(key.left_dx) || !std::isfinite(key.left_dy)) {
            return Status{Code::kInvalidInput, node_where, "a key is not a finite number"};
          }
        }
        if (!target[c].keys.empty()) curves.animated[path] = true;
      }
    }
    out.stacks.push_back(std::move(stack_out));
  }
  return out;
}

}  // namespace rotkey::io
