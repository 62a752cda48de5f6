// Distances between preferences, the first design option of RPB (paper, Table of distance
// functions), each defined so that a larger value means farther apart and 0 means equal.
//
// - euclidean: sqrt(sum (a_m - b_m)^2); at most sqrt(2) on the simplex.
// - manhattan: sum |a_m - b_m|; at most 2.
// - cosine: 1 - a.b / (|a| |b|). The paper prints the cosine *similarity*, which grows as the
//   preferences approach; its complement is the distance. At most 1 for non-negative weights.
// - hamming: the fraction of objectives whose weights fall in different bins of width
//   `hamming_resolution` (bin = floor(w / resolution), 1.0 counted in the last bin). The paper's
//   count of unequal real weights is almost always M; binning makes nearby weights equal.
//   In [0, 1]; with two objectives it takes only the values 0, 0.5 and 1.
#pragma once

#include <optional>
#include <string_view>

#include "rpb/worlds/world.h"

namespace rpb {

/// The distance functions RPB can use.
enum class Distance { kEuclidean, kHamming, kCosine, kManhattan };

/// Bin width of the hamming distance.
inline constexpr double kHammingResolution = 0.1;

/// The distance between two preferences of equal length.
double distance(Distance kind, const Vector& a, const Vector& b);

/// The largest distance two preferences on the simplex of `objectives` objectives can have.
double max_distance(Distance kind, int objectives);

/// Parses "euclidean", "hamming", "cosine" or "manhattan".
std::optional<Distance> parse_distance(std::string_view name);

/// The name of a distance function.
std::string_view distance_name(Distance kind);

}  // namespace rpb
