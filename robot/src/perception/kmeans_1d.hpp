#pragma once
// k-means of scalars: on sorted values every cluster is an interval, so Lloyd's iterations need
// only prefix sums and a binary search per boundary, O(k log n) each after one sort.
#include <vector>

namespace lookahead::robot::perception::detail {

// Cluster index (0..k-1, in increasing order of value) for every value, from centres started
// at the quantiles (j + 1/2) / k and moved until no boundary changes (at most `iterations`).
// k must be at least 1 and at most values.size().
std::vector<int> kmeans_1d(const std::vector<float>& values, int k, int iterations = 20);

}  // namespace lookahead::robot::perception::detail
