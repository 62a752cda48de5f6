#include "rpb/learning/experiment_records.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <tuple>

#include "json_fields.h"
#include "plan_fields.h"
#include "rpb/learning/preferences.h"

namespace rpb {
namespace {

using Json = nlohmann::ordered_json;

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

Json stat_json(const std::vector<double>& values) {
  const Stat s = stat(values);
  return {{"mean", s.mean}, {"sd", s.sd}};
}

// A text field of a CSV row, quoted when it holds a comma or a quote (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// A number as the CSVs write it (shortest round-trip form); empty for a missing value.
std::string cell_text(const std::vector<double>& v, std::size_t k) {
  return k < v.size() ? fmt::format("{}", v[k]) : "";
}

}  // namespace

double UnitRecord::mean_loss() const { return mean(loss); }
double UnitRecord::sum_median() const {
  double s = 0;
  for (double m : median) s += m;
  return s;
}
double UnitRecord::mean_gamma_c() const { return mean(gamma_c); }
double UnitRecord::mean_greedy_end() const { return mean(greedy_end); }
double UnitRecord::mean_greedy_loss() const { return mean(greedy_loss); }
int UnitRecord::bootstraps() const {
  int n = 0;
  for (int b : bootstrapped) n += b;
  return n;
}

UnitRecord unit_record(const ExperimentPlan& plan, const Cell& cell, int run, const RunConfig& c,
                       const RunResult& r) {
  UnitRecord u{.experiment = cell.experiment,
               .world = cell.world,
               .condition = cell.condition,
               .run = run,
               .seed = r.seed,
               .plan = plan_settings(plan),
               .algorithm = std::string(algorithm_name(c.algorithm)),
               .init = initial_values_name(c.sql.init),
               .state = std::string(state_encoding_name(c.world.state)),
               .gamma_c = r.gamma_c,
               .gamma_l = r.gamma_l,
               .loss = r.loss,
               .greedy_start = r.greedy_start,
               .greedy_end = r.greedy_end,
               .greedy_loss = r.greedy_loss,
               .bootstrapped = r.bootstrapped,
               .quality = r.quality};
  if (c.algorithm == Algorithm::kRpb) {
    u.rpb_phi = c.rpb.phi;
    u.rpb_distance = distance_name(c.rpb.distance);
    u.rpb_robustness = robustness_name(c.rpb.robustness);
  }
  const std::size_t prefs = r.gamma_c.size(), per = r.episodes.size() / std::max<std::size_t>(1, prefs);
  for (std::size_t p = 0; p < prefs; ++p) {
    std::vector<double> v;
    for (std::size_t e = p * per; e < (p + 1) * per; ++e) v.push_back(r.episodes[e].scalarized);
    u.median.push_back(median(v));
    const Vector& w = c.preferences[p];
    u.preferences.emplace_back(w.data(), w.data() + w.size());
  }
  return u;
}

std::string encode_unit(const UnitRecord& u) {
  Json j = {{"experiment", u.experiment},
            {"world", u.world},
            {"condition", u.condition},
            {"run", u.run},
            {"seed", u.seed},
            {"plan", plan_fields::settings(u.plan)},
            {"algorithm", u.algorithm},
            {"init", u.init},
            {"state", u.state},
            {"preferences", u.preferences},
            {"gamma_c", u.gamma_c},
            {"gamma_l", u.gamma_l},
            {"loss", u.loss},
            {"median", u.median},
            {"greedy_start", u.greedy_start},
            {"greedy_end", u.greedy_end},
            {"greedy_loss", u.greedy_loss},
            {"bootstrapped", u.bootstrapped}};
  j["rpb"] = u.rpb_distance.empty()
                 ? Json(nullptr)
                 : Json{{"phi", u.rpb_phi}, {"distance", u.rpb_distance}, {"robustness", u.rpb_robustness}};
  j["quality"] = nullptr;
  if (u.quality) {
    const std::vector<double> values = quality_values(*u.quality);
    for (std::size_t k = 0; k < values.size(); ++k) j["quality"][quality_names()[k]] = values[k];
  }
  return j.dump() + "\n";
}

UnitRecord decode_unit(std::string_view text, std::string_view source) {
  namespace jf = json_fields;
  constexpr std::int64_t kMaxRun = 999'999;
  const auto prefs = static_cast<std::size_t>(kMaxPreferences);
  try {
    const jf::Json j = jf::parse(text);
    const auto name = [&](const jf::Json& o, std::string_view key) {
      return jf::name(o, key, kMaxExperimentNameBytes);
    };
    UnitRecord u{.experiment = name(j, "experiment"),
                 .world = name(j, "world"),
                 .condition = name(j, "condition"),
                 .run = static_cast<int>(jf::integer(j, "run", 0, kMaxRun)),
                 .seed = jf::unsigned_integer(j, "seed"),
                 .algorithm = name(j, "algorithm"),
                 .init = name(j, "init"),
                 .state = name(j, "state"),
                 .gamma_c = jf::numbers(j, "gamma_c", prefs),
                 .gamma_l = jf::numbers(j, "gamma_l", prefs),
                 .loss = jf::numbers(j, "loss", prefs),
                 .median = jf::numbers(j, "median", prefs),
                 .greedy_start = jf::numbers(j, "greedy_start", prefs),
                 .greedy_end = jf::numbers(j, "greedy_end", prefs),
                 .greedy_loss = jf::numbers(j, "greedy_loss", prefs)};
    try {
      plan_fields::read_settings(jf::field(j, "plan"), u.plan);
    } catch (const jf::FieldError& e) {
      throw jf::FieldError(fmt::format("in 'plan': {}", e.what()));
    }
    const jf::Json& schedule = jf::field(j, "preferences");
    if (!schedule.is_array() || schedule.size() > prefs)
      throw jf::FieldError(fmt::format("'preferences' must be a list of at most {} preferences", prefs));
    for (const jf::Json& w : schedule) {
      const jf::Json holder = {{"w", w}};
      u.preferences.push_back(jf::numbers(holder, "w", kMaxObjectives));
    }
    for (double b : jf::numbers(j, "bootstrapped", prefs)) {
      if (b != 0 && b != 1) throw jf::FieldError("'bootstrapped' holds a flag that is neither 0 nor 1");
      u.bootstrapped.push_back(static_cast<int>(b));
    }
    if (const jf::Json& rpb = jf::field(j, "rpb"); !rpb.is_null()) {
      u.rpb_phi = jf::number(rpb, "phi");
      u.rpb_distance = name(rpb, "distance");
      u.rpb_robustness = name(rpb, "robustness");
    }
    if (const jf::Json& q = jf::field(j, "quality"); !q.is_null()) {
      std::vector<double> values;
      for (const std::string& n : quality_names()) values.push_back(jf::number(q, n));
      u.quality = quality_from_values(values);
    }
    const std::size_t p = u.preferences.size();
    if (p == 0) throw jf::FieldError("'preferences' must not be empty");
    for (const auto& w : u.preferences)
      if (w.size() != u.preferences.front().size() || w.empty())
        throw jf::FieldError("the preferences have different numbers of weights");
    if (u.gamma_c.size() != p || u.gamma_l.size() != p || u.median.size() != p || u.loss.size() != p - 1 ||
        u.bootstrapped.size() != p - 1)
      throw jf::FieldError(
          "'gamma_c', 'gamma_l' and 'median' need one entry per preference, 'loss' and 'bootstrapped' one "
          "per change");
    if (!(u.greedy_end.empty() && u.greedy_start.empty() && u.greedy_loss.empty()) &&
        (u.greedy_end.size() != p || u.greedy_start.size() != p || u.greedy_loss.size() != p - 1))
      throw jf::FieldError(
          "the greedy lists need one entry per preference ('greedy_loss' one per change) or none");
    return u;
  } catch (const jf::FieldError& e) {
    throw ExperimentFileError(fmt::format("{}: not a valid unit record: {}", quote_path(source), e.what()));
  } catch (const std::invalid_argument& e) {  // quality_from_values
    throw ExperimentFileError(fmt::format("{}: not a valid unit record: {}", quote_path(source), e.what()));
  }
}

std::optional<UnitRecord> read_unit(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    return decode_unit(read_input_file(path, kMaxExperimentFileBytes, "unit file"), path);
  } catch (const ExperimentFileError&) {
    throw;
  } catch (const InputError& e) {
    throw ExperimentFileError(e.what());
  }
}

std::string plan_mismatch(const UnitRecord& u, const ExperimentPlan& plan, std::string_view path) {
  const Cell cell{.experiment = u.experiment, .world = u.world, .condition = u.condition};
  if (path != unit_path(cell, u.run))
    return fmt::format("the record of another unit (run {} of {}/{}/{})", u.run, excerpt(u.experiment),
                       excerpt(u.world), excerpt(u.condition));
  if (const std::string d = plan_difference(u.plan, plan_settings(plan)); !d.empty())
    return fmt::format("a run of another plan ({})", d);
  if (const std::uint64_t seed = unit_seed(plan, cell, u.run); u.seed != seed)
    return fmt::format("a run of another plan (unit seed {}, not {})", u.seed, seed);
  return {};
}

std::string unit_mismatch(const UnitRecord& u, const ExperimentPlan& plan, const Cell& cell, int run) {
  Cell source = cell;
  std::tie(source.experiment, source.condition) = cell.source();
  if (std::string m = plan_mismatch(u, plan, unit_path(source, run)); !m.empty()) return m;
  const auto differs = [](std::string_view what, const std::string& theirs, std::string_view ours) {
    return fmt::format("a run of another plan ({} {}, not {})", what, excerpt(theirs), ours);
  };
  const RunConfig& c = cell.config;
  if (u.algorithm != algorithm_name(c.algorithm))
    return differs("algorithm", u.algorithm, algorithm_name(c.algorithm));
  if (u.init != initial_values_name(c.sql.init))
    return differs("initial values", u.init, initial_values_name(c.sql.init));
  if (u.state != state_encoding_name(c.world.state))
    return differs("state encoding", u.state, state_encoding_name(c.world.state));
  // A twin's RPB settings are not its records' (they are its twin's, checked with the twin).
  if (cell.same_as.empty() && c.algorithm == Algorithm::kRpb) {
    const auto rpb = [](std::string_view distance, double phi, std::string_view robustness) {
      return fmt::format("{} phi {} {}", distance, phi, robustness);
    };
    const std::string theirs =
        u.rpb_distance.empty() ? "none" : rpb(u.rpb_distance, u.rpb_phi, u.rpb_robustness);
    const std::string ours = rpb(distance_name(c.rpb.distance), c.rpb.phi, robustness_name(c.rpb.robustness));
    if (theirs != ours) return differs("RPB", theirs, ours);
  }
  const RunConfig planned = unit_config(cell, u.seed);
  bool same_schedule = planned.preferences.size() == u.preferences.size();
  for (std::size_t p = 0; same_schedule && p < u.preferences.size(); ++p) {
    const Vector& w = planned.preferences[p];
    same_schedule = std::vector<double>(w.data(), w.data() + w.size()) == u.preferences[p];
  }
  if (!same_schedule) return "a run of another plan (another preference schedule)";
  return {};
}

Aggregates aggregate(const ExperimentPlan& plan, const std::vector<Cell>& cells,
                     const std::vector<std::vector<UnitRecord>>& records) {
  std::size_t objectives = 0;
  for (const auto& runs : records)
    for (const UnitRecord& u : runs)
      for (const auto& w : u.preferences) objectives = std::max(objectives, w.size());
  Json results = {{"plan", Json::parse(encode_plan(plan))}, {"cells", Json::array()}};
  std::string runs_csv =
      "experiment,world,condition,algorithm,init,run,seed,mean_loss,sum_median,mean_gamma_c,mean_greedy_end,"
      "mean_greedy_loss,bootstraps,changes";
  for (const std::string& name : quality_names()) runs_csv += "," + name;
  runs_csv += "\n";
  std::string prefs_csv = "experiment,world,condition,algorithm,init,run,pref_index";
  for (std::size_t k = 1; k <= objectives; ++k) prefs_csv += fmt::format(",w_{}", k);
  prefs_csv += ",gamma_c,gamma_l,loss,median,greedy_start,greedy_end,greedy_loss,bootstrapped\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Cell& cell = cells[c];
    std::vector<UnitRecord> twin_records;
    if (!cell.same_as.empty()) {  // the twin's runs, under this cell's names and RPB settings
      const auto [experiment, condition] = cell.source();
      for (std::size_t t = 0; t < c; ++t)
        if (cells[t].experiment == experiment && cells[t].world == cell.world &&
            cells[t].condition == condition)
          twin_records = records[t];
      for (UnitRecord& u : twin_records) {
        u.experiment = cell.experiment, u.condition = cell.condition;
        u.rpb_phi = cell.config.rpb.phi;
        u.rpb_distance = distance_name(cell.config.rpb.distance);
        u.rpb_robustness = robustness_name(cell.config.rpb.robustness);
      }
    }
    const std::vector<UnitRecord>& runs = cell.same_as.empty() ? records[c] : twin_records;
    Json out = {{"experiment", cell.experiment},
                {"world", cell.world},
                {"condition", cell.condition},
                {"algorithm", algorithm_name(cell.config.algorithm)},
                {"init", initial_values_name(cell.config.sql.init)},
                {"state", state_encoding_name(cell.config.world.state)}};
    if (!cell.skipped.empty()) {
      out["skipped"] = cell.skipped;
      results["cells"].push_back(out);
      continue;
    }
    if (!cell.same_as.empty()) out["same_as"] = cell.same_as;
    if (!cell.never_hands_over.empty()) out["never_hands_over"] = cell.never_hands_over;
    std::vector<double> loss, sum_median, gamma_c, greedy_end, greedy_loss, boots;
    for (const UnitRecord& u : runs) {
      loss.push_back(u.mean_loss());
      sum_median.push_back(u.sum_median());
      gamma_c.push_back(u.mean_gamma_c());
      greedy_end.push_back(u.mean_greedy_end());
      greedy_loss.push_back(u.mean_greedy_loss());
      boots.push_back(u.bootstraps());
      runs_csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}", u.experiment, u.world, u.condition,
                              u.algorithm, csv_field(u.init), u.run, u.seed, u.mean_loss(), u.sum_median(),
                              u.mean_gamma_c(), u.mean_greedy_end(), u.mean_greedy_loss(), u.bootstraps(),
                              u.bootstrapped.size());
      const std::vector<double> quality = u.quality ? quality_values(*u.quality) : std::vector<double>();
      for (std::size_t k = 0; k < quality_names().size(); ++k) runs_csv += "," + cell_text(quality, k);
      runs_csv += "\n";
      for (std::size_t p = 0; p < u.preferences.size(); ++p) {
        std::string row = fmt::format("{},{},{},{},{},{},{}", u.experiment, u.world, u.condition, u.algorithm,
                                      csv_field(u.init), u.run, p);
        for (std::size_t k = 0; k < objectives; ++k) row += "," + cell_text(u.preferences[p], k);
        const std::string boot = p > 0 ? fmt::format("{}", u.bootstrapped[p - 1]) : "";
        row += fmt::format(",{},{},{},{},{},{},{},{}\n", u.gamma_c[p], u.gamma_l[p],
                           p > 0 ? cell_text(u.loss, p - 1) : "", u.median[p], cell_text(u.greedy_start, p),
                           cell_text(u.greedy_end, p), p > 0 ? cell_text(u.greedy_loss, p - 1) : "", boot);
        prefs_csv += row;
      }
    }
    out["runs"] = runs.size();
    out["mean_loss"] = stat_json(loss);
    out["sum_median"] = stat_json(sum_median);
    out["mean_gamma_c"] = stat_json(gamma_c);
    out["mean_greedy_end"] = stat_json(greedy_end);
    out["mean_greedy_loss"] = stat_json(greedy_loss);
    const auto [low, high] = std::minmax_element(boots.begin(), boots.end());
    out["bootstraps"] = {{"mean", stat(boots).mean},
                         {"min", boots.empty() ? 0 : *low},
                         {"max", boots.empty() ? 0 : *high},
                         {"changes", runs.empty() ? 0 : runs.front().bootstrapped.size()}};
    if (cell.config.algorithm == Algorithm::kRpb)
      out["rpb"] = {{"phi", cell.config.rpb.phi},
                    {"distance", distance_name(cell.config.rpb.distance)},
                    {"robustness", robustness_name(cell.config.rpb.robustness)}};
    results["cells"].push_back(out);
  }
  return {.results_json = results.dump(2) + "\n", .runs_csv = runs_csv, .prefs_csv = prefs_csv};
}

}  // namespace rpb
