// The glTF schema's types for the members rotkey reads or writes back, checked once before
// anything reads them. tinygltf leaves an optional member of the wrong type out of its model
// without a word, and rotkey's own reads of the document would throw on it or read the wrong
// bytes: a node named 5 or a bufferView whose byteOffset is "12" is refused here, with its place.
// The members the schema requires of the objects rotkey reads, and of those tinygltf refuses
// without naming the object (cameras, skins), are checked here for the same reason.
#include <initializer_list>

#include "gltf_asset.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

enum class Kind { kString, kNumber, kWholeNumber, kBoolean, kObject, kArray };

struct Member {
  const char* key;
  Kind kind;
  bool required = false;
};

bool hasKind(const json& value, Kind kind) {
  switch (kind) {
    case Kind::kString: return value.is_string();
    case Kind::kNumber: return value.is_number();
    case Kind::kWholeNumber: return value.is_number_unsigned();
    case Kind::kBoolean: return value.is_boolean();
    case Kind::kObject: return value.is_object();
    case Kind::kArray: return value.is_array();
  }
  return false;
}

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::kString: return "a string";
    case Kind::kNumber: return "a number";
    case Kind::kWholeNumber: return "a whole number";
    case Kind::kBoolean: return "true or false";
    case Kind::kObject: return "an object";
    case Kind::kArray: return "an array";
  }
  return "";
}

// Numbers, booleans and null as written; the rest by their type.
std::string describe(const json& value) {
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  return value.dump();
}

Status wrongKind(const std::string& where, Kind kind, const json& value) {
  return invalidInput(where, std::string("must be ") + kindName(kind) + ", got " + describe(value));
}

Status missing(const std::string& where, Kind kind) {
  return invalidInput(where, std::string("missing (glTF requires ") + kindName(kind) + ")");
}

Status checkMembers(const json& object, const std::string& where, std::initializer_list<Member> members) {
  for (const Member& member : members) {
    auto it = object.find(member.key);
    const std::string member_where = where.empty() ? member.key : where + "." + member.key;
    if (it == object.end()) {
      if (member.required) return missing(member_where, member.kind);
    } else if (!hasKind(*it, member.kind)) {
      return wrongKind(member_where, member.kind, *it);
    }
  }
  return Status::success();
}

// `object.key`, when present, checked as an object and handed to `check`.
template <typename Check>
Status checkChildObject(const json& object, const std::string& where, const char* key, bool required, Check check) {
  auto it = object.find(key);
  if (it == object.end()) {
    return required ? missing(where + "." + key, Kind::kObject) : Status::success();
  }
  if (!it->is_object()) return wrongKind(where + "." + key, Kind::kObject, *it);
  return check(*it, where + "." + key);
}

// Each element of the array `object.key`, when present, checked as an object and handed to `check`.
template <typename Check>
Status checkEachObject(const json& object, const std::string& where, const char* key, bool required, Check check) {
  auto it = object.find(key);
  const std::string array_where = where.empty() ? key : where + "." + key;
  if (it == object.end()) {
    return required ? missing(array_where, Kind::kArray) : Status::success();
  }
  if (!it->is_array()) return wrongKind(array_where, Kind::kArray, *it);
  for (size_t n = 0; n < it->size(); ++n) {
    const json& element = (*it)[n];
    const std::string element_where = array_where + "[" + std::to_string(n) + "]";
    if (!element.is_object()) return wrongKind(element_where, Kind::kObject, element);
    if (Status status = check(element, element_where); !status.ok()) return status;
  }
  return Status::success();
}

Status checkAccessor(const json& accessor, const std::string& where) {
  Status members = checkMembers(accessor, where, {{"bufferView", Kind::kWholeNumber}, {"byteOffset", Kind::kWholeNumber},
                                                  {"normalized", Kind::kBoolean}});
  if (!members.ok()) return members;
  return checkChildObject(accessor, where, "sparse", false, [](const json& sparse, const std::string& sparse_where) {
    if (Status s = checkMembers(sparse, sparse_where, {{"count", Kind::kWholeNumber, true}}); !s.ok()) return s;
    const auto indices = [](const json& part, const std::string& part_where) {
      return checkMembers(part, part_where, {{"bufferView", Kind::kWholeNumber, true}, {"byteOffset", Kind::kWholeNumber},
                                             {"componentType", Kind::kWholeNumber, true}});
    };
    const auto values = [](const json& part, const std::string& part_where) {
      return checkMembers(part, part_where, {{"bufferView", Kind::kWholeNumber, true}, {"byteOffset", Kind::kWholeNumber}});
    };
    if (Status s = checkChildObject(sparse, sparse_where, "indices", true, indices); !s.ok()) return s;
    return checkChildObject(sparse, sparse_where, "values", true, values);
  });
}

Status checkBufferView(const json& view, const std::string& where) {
  return checkMembers(view, where, {{"buffer", Kind::kWholeNumber, true}, {"byteOffset", Kind::kWholeNumber},
                                    {"byteLength", Kind::kWholeNumber, true}, {"byteStride", Kind::kWholeNumber}});
}

Status checkAnimation(const json& animation, const std::string& where) {
  const auto channel = [](const json& c, const std::string& channel_where) {
    if (Status s = checkMembers(c, channel_where, {{"sampler", Kind::kWholeNumber, true}}); !s.ok()) return s;
    return checkChildObject(c, channel_where, "target", true, [](const json& target, const std::string& target_where) {
      return checkMembers(target, target_where, {{"node", Kind::kWholeNumber}, {"path", Kind::kString, true}});
    });
  };
  const auto sampler = [](const json& s, const std::string& sampler_where) {
    return checkMembers(s, sampler_where, {{"input", Kind::kWholeNumber, true}, {"output", Kind::kWholeNumber, true},
                                           {"interpolation", Kind::kString}});
  };
  if (Status s = checkEachObject(animation, where, "channels", true, channel); !s.ok()) return s;
  return checkEachObject(animation, where, "samplers", true, sampler);
}

Status checkMesh(const json& mesh, const std::string& where) {
  return checkEachObject(mesh, where, "primitives", true, [](const json& primitive, const std::string& primitive_where) {
    return checkMembers(primitive, primitive_where, {{"attributes", Kind::kObject, true}, {"targets", Kind::kArray}});
  });
}

Status checkNode(const json& node, const std::string& where) {
  return checkMembers(node, where, {{"mesh", Kind::kWholeNumber}});
}

Status checkSkin(const json& skin, const std::string& where) {
  Status s = checkMembers(skin, where, {{"joints", Kind::kArray, true}, {"inverseBindMatrices", Kind::kWholeNumber},
                                        {"skeleton", Kind::kWholeNumber}});
  if (!s.ok()) return s;
  const json& joints = skin["joints"];
  for (size_t n = 0; n < joints.size(); ++n) {
    if (!joints[n].is_number_unsigned()) return wrongKind(where + ".joints[" + std::to_string(n) + "]", Kind::kWholeNumber, joints[n]);
  }
  return Status::success();
}

Status checkCamera(const json& camera, const std::string& where) {
  if (Status s = checkMembers(camera, where, {{"type", Kind::kString, true}}); !s.ok()) return s;
  const std::string type = camera["type"].get<std::string>();
  if (type != "perspective" && type != "orthographic") {
    return invalidInput(where + ".type", "unknown camera type \"" + type + "\" (glTF has perspective and orthographic)");
  }
  const auto numbers = [&type](const json& projection, const std::string& projection_where) {
    if (type == "perspective") {
      return checkMembers(projection, projection_where, {{"yfov", Kind::kNumber, true}, {"znear", Kind::kNumber, true},
                                                         {"zfar", Kind::kNumber}, {"aspectRatio", Kind::kNumber}});
    }
    return checkMembers(projection, projection_where, {{"xmag", Kind::kNumber, true}, {"ymag", Kind::kNumber, true},
                                                       {"zfar", Kind::kNumber, true}, {"znear", Kind::kNumber, true}});
  };
  return checkChildObject(camera, where, type.c_str(), true, numbers);
}

Status checkImage(const json& image, const std::string& where) {
  return checkMembers(image, where, {{"bufferView", Kind::kWholeNumber}, {"uri", Kind::kString},
                                     {"mimeType", Kind::kString}});
}

Status nothingMore(const json&, const std::string&) { return Status::success(); }

}  // namespace

Status checkPropertyTypes(const json& document) {
  if (Status s = checkMembers(document, "", {{"asset", Kind::kObject, true}}); !s.ok()) return s;
  if (Status s = checkMembers(document["asset"], "asset", {{"version", Kind::kString, true}}); !s.ok()) return s;
  using Check = Status (*)(const json&, const std::string&);
  // Every array of the glTF root: its elements are objects whose name is a string.
  static const std::pair<const char*, Check> kRootArrays[] = {
      {"accessors", checkAccessor}, {"animations", checkAnimation}, {"buffers", nothingMore},
      {"bufferViews", checkBufferView}, {"cameras", checkCamera}, {"images", checkImage},
      {"materials", nothingMore}, {"meshes", checkMesh}, {"nodes", checkNode},
      {"samplers", nothingMore}, {"scenes", nothingMore}, {"skins", checkSkin},
      {"textures", nothingMore}};
  for (const auto& [key, check] : kRootArrays) {
    Status status = checkEachObject(document, "", key, false, [check = check](const json& element, const std::string& where) {
      if (Status s = checkMembers(element, where, {{"name", Kind::kString}}); !s.ok()) return s;
      return check(element, where);
    });
    if (!status.ok()) return status;
  }
  return Status::success();
}

}  // namespace rotkey::io
