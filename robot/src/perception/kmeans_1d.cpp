#include "kmeans_1d.hpp"

#include <algorithm>
#include <numeric>

namespace lookahead::robot::perception::detail {

std::vector<int> kmeans_1d(const std::vector<float>& values, int k, int iterations) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> sorted(n), prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    sorted[i] = values[order[i]];
    prefix[i + 1] = prefix[i] + sorted[i];
  }
  const auto clusters = std::size_t(k);
  std::vector<double> centre(clusters);
  for (std::size_t j = 0; j < clusters; ++j) centre[j] = sorted[(2 * j + 1) * n / (2 * clusters)];
  // begin[j]: first sorted index of cluster j; begin[k] = n.
  std::vector<std::size_t> begin(clusters + 1, 0), previous;
  begin[clusters] = n;
  for (int iteration = 0; iteration < iterations && begin != previous; ++iteration) {
    previous = begin;
    for (std::size_t j = 1; j < clusters; ++j) {
      const double boundary = 0.5 * (centre[j - 1] + centre[j]);
      begin[j] = std::size_t(std::upper_bound(sorted.begin(), sorted.end(), boundary) - sorted.begin());
    }
    for (std::size_t j = 0; j < clusters; ++j) {
      const std::size_t size = begin[j + 1] - begin[j];
      if (size > 0) centre[j] = (prefix[begin[j + 1]] - prefix[begin[j]]) / double(size);
    }
  }
  std::vector<int> labels(n);
  for (std::size_t j = 0; j < clusters; ++j) {
    for (std::size_t i = begin[j]; i < begin[j + 1]; ++i) labels[order[i]] = int(j);
  }
  return labels;
}

}  // namespace lookahead::robot::perception::detail
