#include "rotkey/io/gltf_hierarchy.hpp"

#include <algorithm>
#include <cmath>

#include "gltf_asset.hpp"

namespace rotkey::io {
namespace {

using json = nlohmann::ordered_json;

// `member` of node `where` as `count` finite numbers into out, when it is there.
Status readNumbers(const json& node, const char* member, const std::string& where, size_t count, double* out) {
  if (!node.contains(member)) return Status::success();
  const json& numbers = node[member];
  const std::string place = where + "." + member;
  if (!numbers.is_array() || numbers.size() != count) return invalidInput(place, "must be an array of " + std::to_string(count) + " numbers");
  for (size_t c = 0; c < count; ++c) {
    if (!numbers[c].is_number() || !std::isfinite(numbers[c].get<double>())) {
      return invalidInput(place + "[" + std::to_string(c) + "]", "must be a finite number");
    }
    out[c] = numbers[c].get<double>();
  }
  return Status::success();
}

// The singular values of a column-major matrix's upper 3×3, from the eigenvalues of MᵀM
// (symmetric: the closed form by the trigonometric method), widened by a relative 1e-9 and the
// smallest by 1e-12 of the largest too, so that rounding leaves them bounds.
void matrixScaleBounds(const double (&m)[16], RestNode& node) {
  double g[3][3];  // MᵀM: column i of M dotted with column j
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) g[i][j] = m[4 * i] * m[4 * j] + m[4 * i + 1] * m[4 * j + 1] + m[4 * i + 2] * m[4 * j + 2];
  }
  const double off = g[0][1] * g[0][1] + g[0][2] * g[0][2] + g[1][2] * g[1][2];
  const double mean = (g[0][0] + g[1][1] + g[2][2]) / 3;
  double largest = std::max({g[0][0], g[1][1], g[2][2]}), smallest = std::min({g[0][0], g[1][1], g[2][2]});
  if (off > 0) {
    const double p = std::sqrt(((g[0][0] - mean) * (g[0][0] - mean) + (g[1][1] - mean) * (g[1][1] - mean) + (g[2][2] - mean) * (g[2][2] - mean) + 2 * off) / 6);
    double b[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) b[i][j] = (g[i][j] - (i == j ? mean : 0)) / p;
    }
    const double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                       b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
    largest = mean + 2 * p * std::cos(phi);
    smallest = mean + 2 * p * std::cos(phi + 2 * 3.14159265358979323846 / 3);
  }
  node.matrix_scale_max = std::sqrt(std::max(0.0, largest)) * (1 + 1e-9);
  node.matrix_scale_min = std::sqrt(std::max(0.0, smallest - 1e-12 * largest)) * (1 - 1e-9);
  node.translation = {m[12], m[13], m[14]};
}

Status readNode(const json& node, const std::string& where, size_t count, RestNode& out) {
  out.name = node.contains("name") && node["name"].is_string() ? node["name"].get<std::string>() : std::string();
  if (Status s = readNumbers(node, "translation", where, 3, out.translation.data()); !s.ok()) return s;
  if (Status s = readNumbers(node, "scale", where, 3, out.scale.data()); !s.ok()) return s;
  if (node.contains("matrix")) {
    double m[16];
    if (Status s = readNumbers(node, "matrix", where, 16, m); !s.ok()) return s;
    out.has_matrix = true;
    matrixScaleBounds(m, out);
  }
  if (!node.contains("children")) return Status::success();
  const json& children = node["children"];
  if (!children.is_array()) return invalidInput(where + ".children", "must be an array of node indices");
  for (size_t c = 0; c < children.size(); ++c) {
    if (!children[c].is_number_unsigned() || children[c].get<size_t>() >= count) {
      return invalidInput(where + ".children[" + std::to_string(c) + "]", "is not a node index (the asset has " + std::to_string(count) + " nodes)");
    }
    out.children.push_back(children[c].get<size_t>());
  }
  return Status::success();
}

std::string nodePlace(size_t n) { return "nodes[" + std::to_string(n) + "]"; }

Status linkParents(std::vector<RestNode>& nodes) {
  for (size_t p = 0; p < nodes.size(); ++p) {
    for (const size_t c : nodes[p].children) {
      if (c == p) return invalidInput(nodePlace(p) + ".children", "node " + std::to_string(p) + " is its own child");
      if (nodes[c].parent >= 0) {
        return invalidInput(nodePlace(p) + ".children", "node " + std::to_string(c) + " is a child of both node " + std::to_string(nodes[c].parent) +
                                                            " and node " + std::to_string(p) + " (a node has one parent)");
      }
      nodes[c].parent = static_cast<int>(p);
    }
  }
  // With one parent each, a walk up that is longer than the nodes goes round a cycle.
  for (size_t n = 0; n < nodes.size(); ++n) {
    size_t steps = 0;
    for (int a = nodes[n].parent; a >= 0; a = nodes[static_cast<size_t>(a)].parent) {
      if (static_cast<size_t>(a) == n) return invalidInput(nodePlace(n), "node " + std::to_string(n) + " is its own ancestor (its children lead back to it)");
      if (++steps > nodes.size()) return invalidInput(nodePlace(n), "the ancestors of node " + std::to_string(n) + " go round a cycle");
    }
  }
  return Status::success();
}

size_t rootOf(const std::vector<RestNode>& nodes, size_t n) {
  while (nodes[n].parent >= 0) n = static_cast<size_t>(nodes[n].parent);
  return n;
}

Status checkSkins(const json& document, const std::vector<RestNode>& nodes) {
  if (!document.contains("skins") || !document["skins"].is_array()) return Status::success();
  const json& skins = document["skins"];
  for (size_t s = 0; s < skins.size(); ++s) {
    const std::string where = "skins[" + std::to_string(s) + "].joints";
    if (!skins[s].is_object() || !skins[s].contains("joints") || !skins[s]["joints"].is_array()) continue;
    const json& joints = skins[s]["joints"];
    for (size_t j = 0; j < joints.size(); ++j) {
      if (!joints[j].is_number_unsigned() || joints[j].get<size_t>() >= nodes.size()) {
        return invalidInput(where + "[" + std::to_string(j) + "]", "is not a node index");
      }
      const size_t first = joints[0].get<size_t>(), joint = joints[j].get<size_t>();
      if (rootOf(nodes, joint) != rootOf(nodes, first)) {
        return invalidInput(where + "[" + std::to_string(j) + "]", "joints " + std::to_string(first) + " and " + std::to_string(joint) +
                                                                       " have no common root (a skin's joints form one tree)");
      }
    }
  }
  return Status::success();
}

}  // namespace

Result<std::vector<RestNode>> nodeHierarchy(const GltfAsset& asset) {
  const json& document = asset.document;
  std::vector<RestNode> nodes;
  if (!document.contains("nodes") || !document["nodes"].is_array()) return nodes;
  const json& array = document["nodes"];
  nodes.resize(array.size());
  for (size_t n = 0; n < array.size(); ++n) {
    if (!array[n].is_object()) return invalidInput(nodePlace(n), "must be an object");
    if (Status s = readNode(array[n], nodePlace(n), array.size(), nodes[n]); !s.ok()) return s;
  }
  if (Status s = linkParents(nodes); !s.ok()) return s;
  if (Status s = checkSkins(document, nodes); !s.ok()) return s;
  return nodes;
}

}  // namespace rotkey::io
