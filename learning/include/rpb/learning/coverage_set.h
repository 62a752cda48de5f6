// Coverage sets: the learned policies of a run, and the versioned file they are saved in.
//
// A CoverageSet is RPB's CCS of steppingstone policies <pi, w, beta> (paper Algorithm 2), or the
// single final policy of SQ-L. Files (`.rpbcs`) are binary, little-endian, and self-checking:
//   "RPBCS\r\n\x1a"  magic (8 bytes)
//   u32 format version (kCoverageFormatVersion)
//   u32 header length, then a JSON header: world, world_version, algorithm, state (the world's
//       state encoding), states, actions, objectives, and per policy its preference w,
//       robustness beta, value and threshold
//   per policy: the table's initial values (1 + M doubles), u32 count of stored rows, then for
//       each stored row its state index (u32), a visited flag (u8), its actions' Q (doubles) and
//       Qv (M doubles each)
//   u64 FNV-1a checksum of every byte before it.
// A row is stored when it was visited or differs from the initial values (random initial values
// make every row differ); the others are restored to the initial values, so a load gives back an
// equal set. Version 1 files (every stored row visited, no visited flag, no state) are read too.
// A truncated, corrupted or wrong-version file is rejected with a one-line error, and so is one
// whose header declares more than its bytes can hold or more table memory than
// kMaxCoverageTableBytes: sizes are checked before anything is allocated. Every value must be
// finite and the stored rows listed in increasing order of state (docs/reliability.md).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rpb/learning/distance.h"
#include "rpb/learning/q_table.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/world.h"

namespace rpb {

/// The version of the coverage-set file format this build reads and writes.
inline constexpr std::uint32_t kCoverageFormatVersion = 2;

/// The largest coverage-set file read, bytes.
inline constexpr std::size_t kMaxCoverageFileBytes = std::size_t{1} << 30;
/// The most memory the tables of one coverage-set file may take once loaded, bytes.
inline constexpr std::uint64_t kMaxCoverageTableBytes = std::uint64_t{1} << 30;
/// The most actions a table of a coverage-set file may have.
inline constexpr int kMaxActions = 64;
/// The longest world or algorithm name of a coverage-set file, bytes.
inline constexpr std::size_t kMaxNameBytes = 64;

/// One stored policy: its parameters, the preference it was learned for, and its robustness.
struct SteppingStone {
  QTable table;
  Vector w;           ///< The preference it was learned for (OLS: its corner weight).
  double beta = 0.0;  ///< Robustness when it was stored (RPB, RFPB); 0 otherwise.
  Vector value;       ///< Its evaluated value vector (OLS, TLO); empty when not evaluated.
  Vector threshold;   ///< TLO's thresholds, one per objective but the last; empty otherwise.
  bool operator==(const SteppingStone&) const = default;
};

/// The learned policies of one run.
struct CoverageSet {
  std::string world;
  int world_version = 0;
  std::string algorithm;
  StateEncoding state = StateEncoding::kMarkov;  ///< The state encoding the tables are indexed by.
  std::vector<SteppingStone> policies;

  /// The index of the policy whose preference is nearest `w`, or -1 when empty.
  int nearest(const Vector& w, Distance kind) const;

  /// The policy to follow for preference `w`: the best w . value where values are known (OLS,
  /// TLO), else the nearest preference by Euclidean distance; -1 when empty.
  int select(const Vector& w) const;

  bool operator==(const CoverageSet&) const = default;
};

/// A coverage-set file that cannot be read or is not valid; one line naming the file.
class CoverageFileError : public InputError {
 public:
  using InputError::InputError;
};

/// The bytes of a coverage-set file.
std::string encode_coverage_set(const CoverageSet& set);

/// Parses the bytes of a coverage-set file; `source` names it in errors. Throws CoverageFileError.
CoverageSet decode_coverage_set(const std::string& bytes, const std::string& source);

/// Reads a coverage-set file. Throws CoverageFileError.
CoverageSet read_coverage_set(const std::string& path);

/// Why `set` cannot be played in the world `spec` describes, in one line, or empty: it was
/// learned in another world, or in a newer version of this one than this build defines (an older
/// version's tables index the same states; docs/algorithms.md, "Coverage-set files").
std::string coverage_world_problem(const CoverageSet& set, const WorldSpec& spec);

}  // namespace rpb
