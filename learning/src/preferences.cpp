#include "rpb/learning/preferences.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "rpb/worlds/parse.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/rng.h"

namespace rpb {

std::string preference_problem(const Vector& w, int objectives) {
  if (w.size() != objectives)
    return fmt::format("has {} weights; the world has {} objectives", w.size(), objectives);
  double sum = 0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i])) return "has a weight that is not a finite number";
    if (w[i] < 0) return fmt::format("has a negative weight ({})", w[i]);
    sum += w[i];
  }
  if (std::abs(sum - 1.0) > kWeightSumTolerance) return fmt::format("has weights that sum to {}, not 1", sum);
  return {};
}

std::vector<Vector> paper_preferences() {
  const double w1[] = {0.66, 0.33, 0.28, 0.54, 0.68, 0.44, 0.88, 0.65, 0.48};
  const double w2[] = {0.34, 0.67, 0.72, 0.46, 0.32, 0.56, 0.12, 0.35, 0.52};
  std::vector<Vector> prefs;
  for (std::size_t i = 0; i < std::size(w1); ++i) prefs.push_back(Vector{{w1[i], w2[i]}});
  return prefs;
}

std::vector<Vector> random_preferences(int count, int objectives, std::uint64_t seed) {
  // Normalised unit exponentials are uniform on the simplex (a flat Dirichlet).
  Rng rng(seed);
  std::vector<Vector> prefs;
  for (int i = 0; i < count; ++i) {
    Vector w(objectives);
    double sum = 0;
    for (int k = 0; k < objectives; ++k) sum += (w[k] = -std::log1p(-rng.uniform()));
    for (int k = 0; k < objectives; ++k) w[k] /= sum;
    prefs.push_back(w);
  }
  return prefs;
}

namespace {

constexpr std::string_view kBlanks = " \t\r\v\f";

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(kBlanks);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kBlanks) - b + 1);
}

// The weights of one preference's text (no comment), or the problem with it: separated by
// commas (or semicolons) when it has any, else by blanks.
std::string split_weights(std::string_view text, std::vector<double>& weights) {
  std::vector<std::string_view> fields;
  if (text.find_first_of(",;") != std::string_view::npos) {
    for (std::size_t from = 0;;) {
      const std::size_t to = std::min(text.find_first_of(",;", from), text.size());
      fields.push_back(trim(text.substr(from, to - from)));
      if (fields.back().empty())
        return "preference has an empty weight (two separators in a row, or one at an end)";
      if (to == text.size()) break;
      from = to + 1;
    }
  } else {
    for (std::size_t b = text.find_first_not_of(kBlanks); b != std::string_view::npos;
         b = text.find_first_not_of(kBlanks, b)) {
      const std::size_t e = std::min(text.find_first_of(kBlanks, b), text.size());
      fields.push_back(text.substr(b, e - b));
      b = e;
    }
  }
  for (std::string_view field : fields) {
    if (weights.size() == static_cast<std::size_t>(kMaxObjectives))
      return fmt::format("preference has more than {} weights", kMaxObjectives);
    const std::optional<double> v = parse_number(field);
    if (!v) return fmt::format("'{}' is not a number", excerpt(field));
    weights.push_back(*v);
  }
  return {};
}

// The preference of `text`, with messages beginning with `label`.
Vector preference_of(std::string_view text, int objectives, std::string_view label) {
  std::vector<double> values;
  if (const std::string problem = split_weights(text, values); !problem.empty())
    throw PreferenceError(fmt::format("{}: {}", label, problem));
  if (values.empty()) throw PreferenceError(fmt::format("{}: no weights", label));
  Vector w(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) w[static_cast<Eigen::Index>(k)] = values[k];
  if (const std::string problem = preference_problem(w, objectives); !problem.empty())
    throw PreferenceError(fmt::format("{}: preference {}", label, problem));
  return w;
}

}  // namespace

Vector parse_preference(std::string_view text, int objectives, std::string_view label) {
  return preference_of(trim(text), objectives, excerpt(label));
}

std::vector<Vector> parse_preferences(std::string_view text, std::string_view source, int objectives) {
  const std::string name = quote_path(source);
  std::vector<Vector> prefs;
  int number = 0;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    std::string_view line = text.substr(from, end - from);
    from = end + 1;
    ++number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    if (prefs.size() == static_cast<std::size_t>(kMaxPreferences))
      throw PreferenceError(fmt::format("{}:{}: more than {} preferences", name, number, kMaxPreferences));
    prefs.push_back(preference_of(line, objectives, fmt::format("{}:{}", name, number)));
  }
  if (prefs.empty()) throw PreferenceError(fmt::format("{}: no preferences in the file", name));
  return prefs;
}

std::string format_preferences(const std::vector<Vector>& schedule) {
  std::string text;
  for (const Vector& w : schedule) {
    for (Eigen::Index k = 0; k < w.size(); ++k) text += fmt::format("{}{}", k ? "," : "", w[k]);
    text += "\n";
  }
  return text;
}

std::vector<Vector> read_preferences(const std::string& path, int objectives) {
  std::string text;
  try {
    text = read_input_file(path, kMaxPreferenceFileBytes, "preference file");
  } catch (const InputError& e) {
    throw PreferenceError(e.what());
  }
  return parse_preferences(text, path, objectives);
}

std::vector<Vector> default_schedule(const std::string& world) {
  const WorldDefinition& d = world_definition(world);
  if (d.schedule.empty()) return paper_preferences();
  std::vector<Vector> prefs;
  for (const auto& w : d.schedule) {
    Vector v(static_cast<Eigen::Index>(w.size()));
    for (std::size_t k = 0; k < w.size(); ++k) v[static_cast<Eigen::Index>(k)] = w[k];
    prefs.push_back(v);
  }
  return prefs;
}

std::vector<Vector> resolve_preferences(std::string_view spec, const std::string& world, int objectives,
                                        std::uint64_t seed) {
  if (spec == "world") return default_schedule(world);
  if (spec == "paper") {
    if (objectives != 2) throw PreferenceError("the paper's preferences are for two objectives");
    return paper_preferences();
  }
  if (spec.rfind("random:", 0) == 0) {
    const auto count = parse_count(spec.substr(7));
    if (!count || *count < 1 || *count > static_cast<std::uint64_t>(kMaxPreferences))
      throw PreferenceError(fmt::format("--prefs random:N needs a whole N from 1 to {}, got '{}'",
                                        kMaxPreferences, excerpt(spec)));
    return random_preferences(static_cast<int>(*count), objectives, seed);
  }
  return read_preferences(std::string(spec), objectives);
}

}  // namespace rpb
