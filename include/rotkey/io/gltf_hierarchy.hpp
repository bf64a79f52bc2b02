// The node hierarchy of a glTF asset: checked when an asset is read (readGltf), and the rest
// transforms that bounds in world space start from (--tolerance-distance).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rotkey/io/gltf.hpp"
#include "rotkey/status.hpp"

namespace rotkey::io {

// One node at rest: its parent and children, and its local transform. A node with a matrix
// gives its translation and bounds of its linear part's singular values instead of a scale.
struct RestNode {
  std::string name;
  int parent = -1;
  std::vector<size_t> children;
  std::array<double, 3> translation{0, 0, 0};
  std::array<double, 3> scale{1, 1, 1};
  bool has_matrix = false;
  double matrix_scale_max = 1, matrix_scale_min = 1;  // for has_matrix
};

// The nodes of `asset`, checked to form a forest. Errors (kInvalidInput, with the place): a
// child that is not a node, a node that is its own child or ancestor, a node with two parents,
// a translation, scale or matrix that is not 3 (16) finite numbers, a skin whose joints have no
// common root. Cost: O(nodes × depth).
Result<std::vector<RestNode>> nodeHierarchy(const GltfAsset& asset);

}  // namespace rotkey::io
