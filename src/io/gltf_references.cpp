#include "gltf_references.hpp"

#include <set>

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

void visitIfIndex(json& value, const Reference& visit) {
  if (value.is_number_unsigned()) visit(value);
}

void visitMemberIndex(json& object, const char* key, const Reference& visit) {
  if (object.is_object() && object.contains(key)) visitIfIndex(object[key], visit);
}

void visitAllValues(json& object, const Reference& visit) {
  if (!object.is_object()) return;
  for (auto& item : object.items()) visitIfIndex(item.value(), visit);
}

template <typename F>
void forEachIn(json& document, const char* key, F f) {
  if (!document.contains(key) || !document[key].is_array()) return;
  for (json& item : document[key]) {
    if (item.is_object()) f(item);
  }
}

json& extension(json& object, const char* name) {
  static json none;
  none = nullptr;
  if (object.contains("extensions") && object["extensions"].is_object() && object["extensions"].contains(name)) {
    return object["extensions"][name];
  }
  return none;
}

}  // namespace

void forEachAccessorReference(json& document, const Reference& visit) {
  forEachIn(document, "meshes", [&](json& mesh) {
    forEachIn(mesh, "primitives", [&](json& primitive) {
      visitAllValues(primitive["attributes"], visit);
      visitMemberIndex(primitive, "indices", visit);
      if (primitive.contains("targets") && primitive["targets"].is_array()) {
        for (json& target : primitive["targets"]) visitAllValues(target, visit);
      }
    });
  });
  forEachIn(document, "skins", [&](json& skin) { visitMemberIndex(skin, "inverseBindMatrices", visit); });
  forEachIn(document, "nodes", [&](json& node) {
    json& instancing = extension(node, "EXT_mesh_gpu_instancing");
    if (instancing.is_object()) visitAllValues(instancing["attributes"], visit);
  });
}

void forEachBufferViewReference(json& document, const Reference& visit) {
  forEachIn(document, "accessors", [&](json& accessor) {
    visitMemberIndex(accessor, "bufferView", visit);
    if (accessor.contains("sparse") && accessor["sparse"].is_object()) {
      visitMemberIndex(accessor["sparse"]["indices"], "bufferView", visit);
      visitMemberIndex(accessor["sparse"]["values"], "bufferView", visit);
    }
  });
  forEachIn(document, "images", [&](json& image) { visitMemberIndex(image, "bufferView", visit); });
  forEachIn(document, "meshes", [&](json& mesh) {
    forEachIn(mesh, "primitives", [&](json& primitive) {
      json& draco = extension(primitive, "KHR_draco_mesh_compression");
      if (draco.is_object()) visitMemberIndex(draco, "bufferView", visit);
    });
  });
}

std::string unknownReferencingExtension(const json& document) {
  // Extensions that name no accessor or bufferView, or whose references are handled above.
  static const std::set<std::string> kSafe = {
      "KHR_materials_clearcoat", "KHR_materials_emissive_strength", "KHR_materials_ior",
      "KHR_materials_iridescence", "KHR_materials_sheen", "KHR_materials_specular",
      "KHR_materials_transmission", "KHR_materials_unlit", "KHR_materials_variants",
      "KHR_materials_volume", "KHR_materials_anisotropy", "KHR_materials_dispersion",
      "KHR_materials_pbrSpecularGlossiness", "KHR_texture_transform", "KHR_texture_basisu",
      "KHR_lights_punctual", "KHR_mesh_quantization", "KHR_xmp_json_ld", "KHR_animation_pointer",
      "KHR_draco_mesh_compression", "EXT_mesh_gpu_instancing", "EXT_texture_webp",
      "EXT_texture_avif", "EXT_lights_image_based", "FB_ngon_encoding",
      "EXT_meshopt_compression", "KHR_meshopt_compression"};  // buffers only, handled by the writer
  if (!document.contains("extensionsUsed") || !document["extensionsUsed"].is_array()) return "";
  for (const json& name : document["extensionsUsed"]) {
    if (name.is_string() && !kSafe.count(name.get<std::string>())) return name.get<std::string>();
  }
  return "";
}

}  // namespace rotkey::io
