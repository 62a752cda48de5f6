// The limits on what a command may ask for (docs/reliability.md), shared by the command line and
// the Python package.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace rpb {

/// The most runs of a run set.
inline constexpr std::uint64_t kMaxRuns = 10'000;
/// The most episodes per preference of a run.
inline constexpr std::uint64_t kMaxEpisodesPerPreference = 1'000'000;
/// The most episodes of a run set (runs x preferences x episodes): they are all held in memory
/// and written to episodes.csv, about 120 bytes each.
inline constexpr std::uint64_t kMaxRunSetEpisodes = 10'000'000;
/// The most episodes `simulate` runs (its CSV is built in memory).
inline constexpr std::uint64_t kMaxSimulateEpisodes = 10'000'000;
/// The most threads.
inline constexpr std::uint64_t kMaxJobs = 1024;
/// The most thresholds of TLO's offline phase (each trains one policy until convergence).
inline constexpr std::uint64_t kMaxTloThresholds = 100;
/// The most fuzzy regions per objective weight of RFPB.
inline constexpr std::uint64_t kMaxRfpbRegions = 100;
/// The most episodes of one offline training.
inline constexpr std::uint64_t kMaxOfflineEpisodes = 10'000'000;
/// The most episodes `render` films.
inline constexpr std::uint64_t kMaxRenderEpisodes = 1000;
/// Greedy evaluation episodes at the start and end of each preference's block, at most.
inline constexpr std::uint64_t kMaxEvalEpisodes = 10'000;
/// The longest `bench` measurement, seconds.
inline constexpr double kMaxBenchSeconds = 3600;
/// The longest simulated action, seconds.
inline constexpr double kMaxActionSeconds = 60;
/// The largest mass (kg), thrust (N), friction rate (1/s) or still speed (m/s) the command line takes.
inline constexpr double kMaxPhysicalValue = 1e6;
/// The most episodes between two relocations or two draws of a drift (--relocate-every,
/// "nonstationary.every", a drift's every=N).
inline constexpr std::uint64_t kMaxIntervalEpisodes = 1'000'000'000;
/// The largest thrust-direction noise, radians (pi / 2: a thrust never points backwards).
inline constexpr double kMaxDirectionNoise = 1.5707963267948966;
/// The largest relative thrust-magnitude noise (below 1: a thrust never reverses).
inline constexpr double kMaxMagnitudeNoise = 0.999;

/// The values a real-valued setting takes: low < x <= high, or low <= x <= high when `closed_low`.
/// The command line's validators (real_in, cli_options.h) and the scenario file's reader
/// (scenario.h) check the same ranges, so a value one accepts the other accepts too.
struct RealRange {
  double low = 0;
  double high = 0;
  bool closed_low = true;
};

/// --action-seconds, "physics.action_seconds": a positive duration, seconds.
inline constexpr RealRange kActionSecondsRange{0, kMaxActionSeconds, false};
/// --mass, "physics.mass": a positive mass, kilograms.
inline constexpr RealRange kMassRange{0, kMaxPhysicalValue, false};
/// --thrust, --friction, --still-speed and their keys: zero or more.
inline constexpr RealRange kNonNegativePhysicalRange{0, kMaxPhysicalValue, true};
/// --restitution, "physics.restitution".
inline constexpr RealRange kRestitutionRange{0, 1, true};
/// --direction-noise, "physics.direction_noise", radians.
inline constexpr RealRange kDirectionNoiseRange{0, kMaxDirectionNoise, true};
/// --magnitude-noise, "physics.magnitude_noise".
inline constexpr RealRange kMagnitudeNoiseRange{0, kMaxMagnitudeNoise, true};
/// --current, "physics.current", m/s per metre: either direction.
inline constexpr RealRange kCurrentRange{-kMaxPhysicalValue, kMaxPhysicalValue, true};
/// --relocate-fraction, "nonstationary.fraction": a fraction in (0, 1].
inline constexpr RealRange kRelocateFractionRange{0, 1, false};
/// --alpha, --rfpb-membership: a fraction in (0, 1].
inline constexpr RealRange kFractionRange{0, 1, false};
/// --epsilon, --gamma, --ols-weight-floor: in [0, 1].
inline constexpr RealRange kUnitIntervalRange{0, 1, true};

/// Whether `value` is a finite number in `range`.
bool in_range(const RealRange& range, double value);

/// What the command line says of a value outside `range`, as the user wrote it: "must be a number
/// in [0, 1000000], got '-1'".
std::string range_message(const RealRange& range, std::string_view written);

/// The same of a whole number outside `min` to `max`: "must be a whole number from 1 to 1000, got '0'".
std::string count_message(std::uint64_t min, std::uint64_t max, std::string_view written);

/// Throws std::invalid_argument "OPTION: " and range_message when `value` is outside `range`: the
/// command line's limits and words, for the callers that are not the command line (Python, a C++
/// program), whose values were never text.
void check_real(std::string_view option, double value, const RealRange& range);

/// The same for a whole number from `min` to `max`.
void check_count(std::string_view option, long long value, std::uint64_t min, std::uint64_t max);

}  // namespace rpb
