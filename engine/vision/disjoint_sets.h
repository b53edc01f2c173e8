#pragma once
// Union-find for region labelling: path halving, and the smaller index stays the root, so a
// labelling's result does not depend on the order in which equivalences are found. The
// buffers are reused across frames.

#include <vector>

namespace handover::vision {

class DisjointSets {
 public:
  /// n singletons 0 … n−1.
  void reset(int n) {
    parent_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      parent_[static_cast<std::size_t>(i)] = i;
  }
  /// A new singleton; returns its index.
  int add() {
    const int i = size();
    parent_.push_back(i);
    return i;
  }
  int size() const { return static_cast<int>(parent_.size()); }
  int find(int i) {
    while (parent_[static_cast<std::size_t>(i)] != i) {
      int& p = parent_[static_cast<std::size_t>(i)];
      p = parent_[static_cast<std::size_t>(p)];  // path halving
      i = p;
    }
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a < b)
      parent_[static_cast<std::size_t>(b)] = a;
    else if (b < a)
      parent_[static_cast<std::size_t>(a)] = b;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace handover::vision
