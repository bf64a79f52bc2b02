#include <cstring>

#include "gltf_asset.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

int componentSize(int type) {
  switch (type) {
    case kByte: case kUnsignedByte: return 1;
    case kShort: case kUnsignedShort: return 2;
    case kUnsignedInt: case kFloat: return 4;
    default: return 0;
  }
}

}  // namespace

const char* componentTypeName(int type) {
  switch (type) {
    case kByte: return "BYTE";
    case kUnsignedByte: return "UNSIGNED_BYTE";
    case kShort: return "SHORT";
    case kUnsignedShort: return "UNSIGNED_SHORT";
    case kUnsignedInt: return "UNSIGNED_INT";
    case kFloat: return "FLOAT";
    default: return "unknown";
  }
}

namespace {

int typeComponents(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// One component at `p`, decoded (glTF 2.0 §3.11: normalised signed values clamp at -1).
double decode(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case kFloat: { float f; std::memcpy(&f, p, 4); return f; }
    case kUnsignedInt: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case kByte: { const double v = static_cast<int8_t>(p[0]); return normalized ? std::max(v / 127.0, -1.0) : v; }
    case kUnsignedByte: { const double v = p[0]; return normalized ? v / 255.0 : v; }
    case kShort: { int16_t s; std::memcpy(&s, p, 2); const double v = s; return normalized ? std::max(v / 32767.0, -1.0) : v; }
    case kUnsignedShort: { uint16_t s; std::memcpy(&s, p, 2); const double v = s; return normalized ? v / 65535.0 : v; }
    default: return 0;
  }
}

bool readIndex(const json& object, const char* key, size_t limit, size_t* out) {
  auto it = object.find(key);
  if (it == object.end() || !it->is_number_unsigned()) return false;
  const uint64_t value = it->get<uint64_t>();
  if (value >= limit) return false;
  *out = static_cast<size_t>(value);
  return true;
}

uint64_t readSize(const json& object, const char* key, uint64_t fallback) {
  auto it = object.find(key);
  if (it == object.end() || !it->is_number_unsigned()) return fallback;
  return it->get<uint64_t>();
}

size_t arraySize(const json& document, const char* key) {
  auto it = document.find(key);
  return it != document.end() && it->is_array() ? it->size() : 0;
}

// The bytes of bufferView `view_index`, checked against its buffer.
Result<const unsigned char*> viewBytes(const json& document, const std::vector<SharedBytes>& buffers,
                                       size_t view_index, const std::string& where, uint64_t* length,
                                       uint64_t* stride, const SharedBytes** buffer = nullptr) {
  const json& view = document["bufferViews"][view_index];
  const std::string name = "bufferView " + std::to_string(view_index);
  size_t buffer_index = 0;
  if (!view.is_object() || !readIndex(view, "buffer", buffers.size(), &buffer_index)) {
    return invalidInput(where, name + " has no valid buffer index");
  }
  const uint64_t offset = readSize(view, "byteOffset", 0);
  *length = readSize(view, "byteLength", 0);
  *stride = readSize(view, "byteStride", 0);
  const uint64_t size = buffers[buffer_index].size();
  if (offset > size || *length > size - offset) {
    return invalidInput(where, name + " (bytes " + std::to_string(offset) + " to " + std::to_string(offset + *length) +
                                   ") runs past the end of buffer " + std::to_string(buffer_index) + " (" + std::to_string(size) + " bytes)");
  }
  if (buffer != nullptr) *buffer = &buffers[buffer_index];
  return buffers[buffer_index].data() + offset;
}

// The accessor's type, component type, normalisation and count, checked into `out`.
Status readAccessorKind(const json& accessor, const std::string& where, const std::string& name, const char* type,
                        std::initializer_list<int> allowed_types, AccessorValues& out) {
  const std::string actual_type = accessor.value("type", "");
  out.components = typeComponents(actual_type);
  if (actual_type != type) return invalidInput(where, name + " has type " + (actual_type.empty() ? "(none)" : actual_type) + ", expected " + type);
  auto component = accessor.find("componentType");
  out.component_type = component != accessor.end() && component->is_number_integer() ? component->get<int>() : 0;
  bool allowed = false;
  for (int t : allowed_types) allowed |= t == out.component_type;
  if (!allowed) {
    std::string list;
    for (int t : allowed_types) list += (list.empty() ? "" : ", ") + std::string(componentTypeName(t));
    return invalidInput(where, name + " has component type " + componentTypeName(out.component_type) + ", expected " + list);
  }
  out.normalized = accessor.value("normalized", false);
  if (out.normalized && out.component_type == kFloat) return invalidInput(where, name + " is FLOAT and normalized, which glTF forbids");
  if (!out.normalized && out.component_type != kFloat) return invalidInput(where, name + " has integer components that are not normalized");
  const uint64_t count = readSize(accessor, "count", 0);
  if (count == 0) return invalidInput(where, name + " has no elements (count must be >= 1)");
  if (count > kMaxAccessorElements / static_cast<uint64_t>(out.components)) {
    return invalidInput(where, name + " claims " + std::to_string(count) + " elements, more than rotkey reads (" + std::to_string(kMaxAccessorElements) + " numbers)");
  }
  out.count = static_cast<size_t>(count);
  return Status::success();
}

// The elements of the accessor's bufferView: FLOAT ones without sparse values are left where
// they lie (out.floats), others decoded into out.values.
Status readViewElements(const json& document, const std::vector<SharedBytes>& buffers, const json& accessor, const std::string& where,
                        const std::string& name, bool sparse, AccessorValues& out) {
  const int csize = componentSize(out.component_type);
  const uint64_t element = static_cast<uint64_t>(csize) * out.components;
  const uint64_t count = out.count;
  size_t view_index = 0;
  if (!readIndex(accessor, "bufferView", arraySize(document, "bufferViews"), &view_index)) {
    return invalidInput(where, name + " names bufferView " + accessor["bufferView"].dump() + ", which does not exist");
  }
  uint64_t length = 0, stride = 0;
  const SharedBytes* buffer = nullptr;
  Result<const unsigned char*> bytes = viewBytes(document, buffers, view_index, where, &length, &stride, &buffer);
  if (!bytes.ok()) return bytes.status();
  if (stride == 0) stride = element;
  if (stride < element || stride % csize != 0) {
    return invalidInput(where, "bufferView " + std::to_string(view_index) + " has byteStride " + std::to_string(stride) + ", too small or misaligned for " + name);
  }
  const uint64_t offset = readSize(accessor, "byteOffset", 0);
  // The last element ends at offset + stride·(count − 1) + element; check before reading.
  if (offset > length || (count - 1) > (length - offset) / stride || length - offset - (count - 1) * stride < element) {
    return invalidInput(where, name + " needs " + std::to_string(offset + (count - 1) * stride + element) + " bytes of bufferView " +
                                   std::to_string(view_index) + ", which has " + std::to_string(length));
  }
  const unsigned char* base = bytes.value() + offset;
  if (out.component_type == kFloat && !sparse) {  // most of every file: read where it lies
    out.floats = base;
    out.stride = stride;
    out.buffer = buffer;
    return Status::success();
  }
  out.values.resize(out.count * out.components);
  for (size_t k = 0; k < out.count; ++k) {
    for (int c = 0; c < out.components; ++c) {
      out.values[k * out.components + c] = decode(base + k * stride + c * csize, out.component_type, out.normalized);
    }
  }
  return Status::success();
}

// The accessor's sparse values (glTF 2.0 §3.6.2.3), substituted into out.values.
Status applySparse(const json& document, const std::vector<SharedBytes>& buffers, const json& accessor, const std::string& where,
                   const std::string& name, AccessorValues& out) {
  const int csize = componentSize(out.component_type);
  const uint64_t element = static_cast<uint64_t>(csize) * out.components;
  const uint64_t count = out.count;
  const json& s = accessor["sparse"];
  const uint64_t sparse_count = s.is_object() ? readSize(s, "count", 0) : 0;
  if (sparse_count == 0 || sparse_count > count) {
    return invalidInput(where, name + " has a sparse count of " + std::to_string(sparse_count) + " (must be 1 to " + std::to_string(count) + ")");
  }
  const json& indices = s.value("indices", json::object());
  const json& values = s.value("values", json::object());
  size_t indices_view = 0, values_view = 0;
  if (!readIndex(indices, "bufferView", arraySize(document, "bufferViews"), &indices_view) ||
      !readIndex(values, "bufferView", arraySize(document, "bufferViews"), &values_view)) {
    return invalidInput(where, name + " has sparse indices or values without a valid bufferView");
  }
  const int index_type = indices.value("componentType", 0);
  const int index_size = index_type == kUnsignedByte || index_type == kUnsignedShort || index_type == kUnsignedInt ? componentSize(index_type) : 0;
  if (index_size == 0) return invalidInput(where, name + " has sparse indices of component type " + std::string(componentTypeName(index_type)) + ", expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  uint64_t indices_length = 0, values_length = 0, ignored = 0;
  Result<const unsigned char*> index_bytes = viewBytes(document, buffers, indices_view, where, &indices_length, &ignored);
  if (!index_bytes.ok()) return index_bytes.status();
  Result<const unsigned char*> value_bytes = viewBytes(document, buffers, values_view, where, &values_length, &ignored);
  if (!value_bytes.ok()) return value_bytes.status();
  const uint64_t indices_offset = readSize(indices, "byteOffset", 0);
  const uint64_t values_offset = readSize(values, "byteOffset", 0);
  if (indices_offset > indices_length || (indices_length - indices_offset) / index_size < sparse_count ||
      values_offset > values_length || (values_length - values_offset) / element < sparse_count) {
    return invalidInput(where, name + " has sparse data running past its bufferViews");
  }
  uint64_t previous = 0;
  for (size_t n = 0; n < sparse_count; ++n) {
    const uint64_t target = static_cast<uint64_t>(decode(index_bytes.value() + indices_offset + n * index_size, index_type, false));
    if (target >= count || (n > 0 && target <= previous)) {
      return invalidInput(where, name + " has sparse index " + std::to_string(target) + " at position " + std::to_string(n) + " (indices must increase and stay below " + std::to_string(count) + ")");
    }
    previous = target;
    for (int c = 0; c < out.components; ++c) {
      out.values[target * out.components + c] =
          decode(value_bytes.value() + values_offset + n * element + c * csize, out.component_type, out.normalized);
    }
  }
  return Status::success();
}

}  // namespace

Result<AccessorValues> readAccessor(const json& document, const std::vector<SharedBytes>& buffers,
                                    const json& index_value, const std::string& where,
                                    const char* type, std::initializer_list<int> allowed_types) {
  const size_t accessor_count = arraySize(document, "accessors");
  if (!index_value.is_number_unsigned() || index_value.get<uint64_t>() >= accessor_count) {
    return invalidInput(where, "accessor index " + index_value.dump() + " does not exist (the asset has " + std::to_string(accessor_count) + ")");
  }
  const size_t index = static_cast<size_t>(index_value.get<uint64_t>());
  const json& accessor = document["accessors"][index];
  const std::string name = "accessor " + std::to_string(index);
  if (!accessor.is_object()) return invalidInput(where, name + " is not an object");

  AccessorValues out;
  if (Status kind = readAccessorKind(accessor, where, name, type, allowed_types, out); !kind.ok()) return kind;
  const bool sparse = accessor.contains("sparse");
  if (accessor.contains("bufferView")) {
    if (Status read = readViewElements(document, buffers, accessor, where, name, sparse, out); !read.ok()) return read;
  } else if (sparse) {
    out.values.assign(out.count * out.components, 0.0);  // sparse without a view: zeros (§3.6.2.3)
  } else {
    return invalidInput(where, name + " has neither a bufferView nor sparse values");
  }
  if (sparse) {
    if (Status applied = applySparse(document, buffers, accessor, where, name, out); !applied.ok()) return applied;
  }
  return out;
}

Status checkAccessorKinds(const json& document) {
  auto accessors = document.find("accessors");
  if (accessors == document.end() || !accessors->is_array()) return Status::success();
  for (size_t n = 0; n < accessors->size(); ++n) {
    const json& accessor = (*accessors)[n];
    const std::string where = "accessors[" + std::to_string(n) + "]";
    if (!accessor.is_object()) return invalidInput(where, "must be an object");
    const json& component_type = accessor.value("componentType", json());
    if (!component_type.is_number_integer() || componentSize(component_type.get<int>()) == 0) {
      return invalidInput(where + ".componentType", "unknown component type " + component_type.dump() +
                                                        " (glTF has 5120 BYTE to 5126 FLOAT, without 5124)");
    }
    const json& type = accessor.value("type", json());
    if (!type.is_string() || typeComponents(type.get<std::string>()) == 0) {
      return invalidInput(where + ".type", "unknown accessor type " + type.dump() + " (glTF has SCALAR, VEC2-4, MAT2-4)");
    }
    const json& count = accessor.value("count", json());
    if (!count.is_number_unsigned()) {
      return invalidInput(where + ".count", "must be a whole number, got " + count.dump());
    }
  }
  return Status::success();
}

}  // namespace rotkey::io
