#include "rpb/learning/distance.h"

#include <cassert>
#include <cmath>

namespace rpb {
namespace {

// A weight within this of a bin's edge (0.3 written as 0.29999...) counts as in the upper bin.
constexpr double kHammingBinSlack = 1e-9;

int hamming_bin(double w) {
  const int bins = static_cast<int>(std::lround(1.0 / kHammingResolution));
  const int bin = static_cast<int>(std::floor(w / kHammingResolution + kHammingBinSlack));
  return bin >= bins ? bins - 1 : bin;
}

}  // namespace

double distance(Distance kind, const Vector& a, const Vector& b) {
  assert(a.size() == b.size());
  switch (kind) {
    case Distance::kEuclidean:
      return (a - b).norm();
    case Distance::kManhattan:
      return (a - b).cwiseAbs().sum();
    case Distance::kCosine: {
      const double norms = a.norm() * b.norm();
      if (norms == 0) return a == b ? 0.0 : 1.0;
      const double similarity = a.dot(b) / norms;
      return std::max(0.0, 1.0 - similarity);
    }
    case Distance::kHamming: {
      int differ = 0;
      for (Eigen::Index m = 0; m < a.size(); ++m) differ += hamming_bin(a[m]) != hamming_bin(b[m]);
      return static_cast<double>(differ) / static_cast<double>(a.size());
    }
  }
  return 0.0;
}

double max_distance(Distance kind, int) {
  switch (kind) {
    case Distance::kEuclidean:
      return std::sqrt(2.0);
    case Distance::kManhattan:
      return 2.0;
    case Distance::kCosine:
    case Distance::kHamming:
      return 1.0;
  }
  return 0.0;
}

std::optional<Distance> parse_distance(std::string_view name) {
  if (name == "euclidean") return Distance::kEuclidean;
  if (name == "hamming") return Distance::kHamming;
  if (name == "cosine") return Distance::kCosine;
  if (name == "manhattan") return Distance::kManhattan;
  return std::nullopt;
}

std::string_view distance_name(Distance kind) {
  switch (kind) {
    case Distance::kEuclidean:
      return "euclidean";
    case Distance::kHamming:
      return "hamming";
    case Distance::kCosine:
      return "cosine";
    case Distance::kManhattan:
      return "manhattan";
  }
  return "?";
}

}  // namespace rpb
