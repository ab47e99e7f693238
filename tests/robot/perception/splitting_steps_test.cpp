// The splitter's internal steps against the plain computations they replace: the one-sweep
// prominence test against labelling every level, and k-means of scalars on known clusters.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "height_levels.hpp"
#include "kmeans_1d.hpp"

namespace lookahead::robot::perception::detail {
namespace {

// What height_markers did before the sweep: label (height >= level) & mask at each level.
bool two_tops_by_labelling(const cv::Mat& mask, const cv::Mat& height, double level,
                           const ProminenceTest& test) {
  cv::Mat above = (height >= level) & mask, labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(above, labels, stats, centroids, 8, CV_32S);
  std::vector<double> peak(std::size_t(count), -1.0);
  for (int v = 0; v < height.rows; ++v) {
    for (int u = 0; u < height.cols; ++u) {
      const int l = labels.at<int>(v, u);
      if (l > 0) peak[std::size_t(l)] = std::max(peak[std::size_t(l)], double(height.at<float>(v, u)));
    }
  }
  int tops = 0;
  for (int l = 1; l < count; ++l) {
    tops += stats.at<int>(l, cv::CC_STAT_AREA) >= test.min_area &&
            peak[std::size_t(l)] - level >= test.prominence_m;
  }
  return tops >= 2;
}

TEST(SplittingSteps, OneSweepFindsTheLevelsThatLabellingEachLevelFinds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int levels_with_tops = 0;
  for (int round = 0; round < 40; ++round) {
    // A few bumps of random height and width on noise, inside an elliptic mask.
    cv::Mat height(48, 64, CV_32FC1, cv::Scalar(0)), mask(height.size(), CV_8UC1, cv::Scalar(0));
    cv::ellipse(mask, {32, 24}, {28, 20}, 0, 0, 360, cv::Scalar(255), cv::FILLED);
    const int bumps = 1 + round % 4;
    for (int b = 0; b < bumps; ++b) {
      const float cu = 64 * unit(rng), cv_ = 48 * unit(rng), top = 0.01f + 0.04f * unit(rng);
      const float width = 3 + 8 * unit(rng);
      for (int v = 0; v < 48; ++v) {
        for (int u = 0; u < 64; ++u) {
          const float r2 = ((u - cu) * (u - cu) + (v - cv_) * (v - cv_)) / (width * width);
          height.at<float>(v, u) = std::max(height.at<float>(v, u), top * std::exp(-r2));
        }
      }
    }
    for (int v = 0; v < 48; ++v) {
      for (int u = 0; u < 64; ++u) height.at<float>(v, u) += 0.002f * unit(rng);
    }
    std::vector<double> levels;
    for (double level = 0.001; level < 0.05; level += 0.002) levels.push_back(level);
    const ProminenceTest test{4 + round % 20, 0.004 + 0.001 * (round % 5)};
    const std::vector<bool> swept = levels_with_two_tops(mask, height, levels, test);
    ASSERT_EQ(swept.size(), levels.size());
    for (std::size_t k = 0; k < levels.size(); ++k) {
      ASSERT_EQ(swept[k], two_tops_by_labelling(mask, height, levels[k], test))
          << "round " << round << " level " << levels[k];
      levels_with_tops += swept[k];
    }
  }
  EXPECT_GT(levels_with_tops, 50);  // the comparison covered levels with tops, not only without
}

TEST(SplittingSteps, KMeansOfScalarsFindsSeparatedClustersInOrder) {
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  const std::vector<float> centres = {40.0f, -20.0f, 100.0f};  // clusters 1, 0, 2 by value
  std::vector<float> values;
  std::vector<int> expected;
  for (int i = 0; i < 300; ++i) {
    const int c = i % 3;
    values.push_back(centres[std::size_t(c)] + 3.0f * noise(rng));
    expected.push_back(c == 0 ? 1 : c == 1 ? 0 : 2);
  }
  EXPECT_EQ(kmeans_1d(values, 3), expected);
  EXPECT_EQ(kmeans_1d(values, 1), std::vector<int>(values.size(), 0));
  // Unequal clusters: 200 values near 0 and 20 near 10 split between them, not at the median.
  std::vector<float> skewed(200, 0.0f);
  skewed.insert(skewed.end(), 20, 10.0f);
  const std::vector<int> labels = kmeans_1d(skewed, 2);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), 1), 20);
}

}  // namespace
}  // namespace lookahead::robot::perception::detail
