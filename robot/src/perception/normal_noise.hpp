#pragma once
// Standard normal deviates for sensor noise: Marsaglia's polar method over uniform doubles
// built from two 32-bit Mersenne-twister draws. These are the steps libstdc++'s
// std::normal_distribution<double> takes with std::mt19937, so frames rendered before keep
// their pixels, but written out here so that a seed gives the same frame with any standard
// library, and without the long-double logarithm that generate_canonical computes on every
// call in builds that do not fold it (clang with sanitizers).

#include <cmath>
#include <random>

namespace lookahead::robot::perception {

class NormalNoise {
 public:
  explicit NormalNoise(std::mt19937& engine) : engine_(engine) {}

  // One N(0, 1) deviate; deviates come in pairs, the second kept for the next call.
  double operator()() {
    if (saved_available_) {
      saved_available_ = false;
      return saved_;
    }
    double x = 0, y = 0, r2 = 0;
    do {
      x = 2.0 * uniform() - 1.0;
      y = 2.0 * uniform() - 1.0;
      r2 = x * x + y * y;
    } while (r2 > 1.0 || r2 == 0.0);
    const double scale = std::sqrt(-2 * std::log(r2) / r2);
    saved_ = x * scale;
    saved_available_ = true;
    return y * scale;
  }

 private:
  // Uniform in [0, 1): 64 random bits, the first draw the low word, rounded to a double.
  double uniform() {
    constexpr double kWord = 4294967296.0;  // 2^32
    const double low = double(engine_());
    const double sum = low + double(engine_()) * kWord;
    const double value = sum / (kWord * kWord);
    return value < 1.0 ? value : std::nextafter(1.0, 0.0);
  }

  std::mt19937& engine_;
  double saved_ = 0;
  bool saved_available_ = false;
};

}  // namespace lookahead::robot::perception
