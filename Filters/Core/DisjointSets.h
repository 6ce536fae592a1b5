// Disjoint sets (union-find) over 0..n-1, with path halving: classes of the
// repetition graph, parts by face connectivity, congruent sides.
#pragma once

#include <numeric>
#include <vector>

namespace mesh2fab
{

class DisjointSets
{
public:
  explicit DisjointSets(std::size_t n)
    : parent_(n)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  // The representative of x's set.
  int find(int x)
  {
    while (parent_[static_cast<std::size_t>(x)] != x)
    {
      parent_[static_cast<std::size_t>(x)] =
        parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(x)])];
      x = parent_[static_cast<std::size_t>(x)];
    }
    return x;
  }

  // Joins the sets of a and b.
  void unite(int a, int b) { parent_[static_cast<std::size_t>(find(a))] = find(b); }

private:
  std::vector<int> parent_;
};

} // namespace mesh2fab
