#include "rpb/runs/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "rpb/runs/limits.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/map_file.h"
#include "rpb/worlds/registry.h"

namespace rpb {
namespace {

using Json = nlohmann::ordered_json;

// A key that an object of the text holds twice: its dotted path and the line of the second.
struct DuplicateKey {
  std::string key;
  int line = 0;
};

// The line of every object key of a JSON text, by its dotted path ("physics.thrust"), and the
// first key an object holds twice (the JSON parser keeps the last silently); the text has
// already been parsed, so this scan only has to follow strings and nesting.
std::map<std::string, int> key_lines(const std::string& text,
                                     std::optional<DuplicateKey>* duplicate = nullptr) {
  std::map<std::string, int> lines;
  std::vector<std::string> path;  // the key of each open container ("" for an array's elements)
  std::vector<char> open;
  std::vector<std::set<std::string>> seen;  // the keys of each open container so far
  std::string last_key;
  int line = 1;
  auto prefix = [&] {
    std::string p;
    for (std::size_t i = 1; i < path.size(); ++i) p += path[i] + ".";
    return p;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      const int at = line;
      std::string s;
      std::size_t j = i + 1;
      for (; j < text.size() && text[j] != '"'; ++j) {
        if (text[j] == '\\' && j + 1 < text.size())
          s += text[++j];
        else
          s += text[j];
      }
      i = j;
      std::size_t k = j + 1;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      if (k < text.size() && text[k] == ':' && !open.empty() && open.back() == '{') {
        last_key = s;
        lines.emplace(prefix() + s, at);
        if (!seen.back().insert(s).second && duplicate && !*duplicate)
          *duplicate = DuplicateKey{.key = prefix() + s, .line = at};
      }
    } else if (c == '{' || c == '[') {
      path.push_back(!open.empty() && open.back() == '{' ? last_key : "");
      open.push_back(c);
      seen.emplace_back();
    } else if (c == '}' || c == ']') {
      if (!open.empty()) open.pop_back(), path.pop_back(), seen.pop_back();
    }
  }
  return lines;
}

// A value's checks with the line of its key.
class Reader {
 public:
  Reader(const std::string& path, const std::string& text) : path_(path), lines_(key_lines(text)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    const auto it = lines_.find(key);
    throw InputError(
        fmt::format("{}:{}: {}", quote_path(path_), it == lines_.end() ? 1 : it->second, message));
  }

  // A number in `range`, the command line's (rpb/runs/limits.h).
  double number(const Json& j, const std::string& key, const RealRange& range) const {
    if (!j.is_number()) fail(key, fmt::format("'{}' must be a number", key));
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < range.low || v > range.high || (!range.closed_low && v == range.low))
      fail(key, fmt::format("'{}' must be a number in {}{}, {}], got {}", key, range.closed_low ? "[" : "(",
                            range.low, range.high, v));
    return v;
  }
  int count(const Json& j, const std::string& key, std::int64_t low, std::int64_t high) const {
    if (!j.is_number_integer()) fail(key, fmt::format("'{}' must be a whole number", key));
    const auto v = j.get<std::int64_t>();
    if (v < low || v > high)
      fail(key, fmt::format("'{}' must be a whole number from {} to {}", key, low, high));
    return static_cast<int>(v);
  }
  bool boolean(const Json& j, const std::string& key) const {
    if (!j.is_boolean()) fail(key, fmt::format("'{}' must be true or false", key));
    return j.get<bool>();
  }
  std::string name(const Json& j, const std::string& key, const std::vector<std::string>& allowed) const {
    if (!j.is_string()) fail(key, fmt::format("'{}' must be a string", key));
    auto v = j.get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (std::size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + allowed[i];
      fail(key, fmt::format("'{}' is '{}' (expected one of {})", key, excerpt(v), list));
    }
    return v;
  }
  const Json& object(const Json& j, const std::string& key) const {
    if (!j.is_object()) fail(key, fmt::format("'{}' must be an object", key));
    return j;
  }

 private:
  std::string path_;
  std::map<std::string, int> lines_;
};

// One key of the file: what it sets, and the command-line option it stands for.
struct Key {
  const char* name;
  const char* option;  // nullptr: a key that holds an object
  std::function<void(const Reader&, const Json&, const std::string&, WorldArgs&)> read;
  bool force_only = false;  // read by the force dynamics alone: refused under servo
};

std::vector<Key> physics_keys() {
  auto real = [](double WorldArgs::*field, RealRange range) {
    return [=](const Reader& r, const Json& j, const std::string& key, WorldArgs& w) {
      w.*field = r.number(j, key, range);
    };
  };
  return {
      {"ticks_per_action", "--ticks-per-action",
       [](const Reader& r, const Json& j, const std::string& key, WorldArgs& w) {
         w.ticks_per_action = r.count(j, key, 1, kMaxTicksPerAction);
       }},
      {"action_seconds", "--action-seconds", real(&WorldArgs::action_seconds, kActionSecondsRange)},
      {"mass", "--mass", real(&WorldArgs::mass, kMassRange)},
      {"thrust", "--thrust", real(&WorldArgs::thrust, kNonNegativePhysicalRange), true},
      {"friction", "--friction", real(&WorldArgs::friction, kNonNegativePhysicalRange), true},
      {"restitution", "--restitution", real(&WorldArgs::restitution, kRestitutionRange), true},
      {"direction_noise", "--direction-noise", real(&WorldArgs::direction_noise, kDirectionNoiseRange), true},
      {"magnitude_noise", "--magnitude-noise", real(&WorldArgs::magnitude_noise, kMagnitudeNoiseRange), true},
      {"still_speed", "--still-speed", real(&WorldArgs::still_speed, kNonNegativePhysicalRange), true},
      {"current", "--current", real(&WorldArgs::current, kCurrentRange), true},
      {"velocity_state", "--velocity-state",
       [](const Reader& r, const Json& j, const std::string& key, WorldArgs& w) {
         w.velocity_state = r.boolean(j, key) ? "on" : "off";
       },
       true},
      {"debris", "--debris",
       [](const Reader& r, const Json& j, const std::string& key, WorldArgs& w) {
         w.debris = r.boolean(j, key) ? "on" : "off";
       }},
      {"pursuit", "--pursuit",
       [](const Reader& r, const Json& j, const std::string& key, WorldArgs& w) {
         w.pursuit = r.boolean(j, key) ? "on" : "off";
       }},
  };
}

std::string key_names(const std::vector<Key>& keys, const std::vector<std::string>& more = {}) {
  std::string list;
  for (const Key& k : keys) list += (list.empty() ? "" : ", ") + std::string(k.name);
  for (const auto& m : more) list += ", " + m;
  return list;
}

// Reads the members of `object` by `keys`; `prefix` is its dotted path ("" or "physics.").
void read_keys(const Reader& r, const Json& object, const std::string& prefix, const std::vector<Key>& keys,
               const std::vector<std::string>& handled, Scenario& s) {
  for (const auto& item : object.items()) {
    const std::string& name = item.key();
    const Json& value = item.value();
    const std::string key = prefix + name;
    if (std::find(handled.begin(), handled.end(), name) != handled.end()) continue;
    const auto it = std::find_if(keys.begin(), keys.end(), [&](const Key& k) { return k.name == name; });
    if (it == keys.end())
      r.fail(key, fmt::format("unknown key '{}' (expected {})", excerpt(key), key_names(keys, handled)));
    it->read(r, value, key, s.world);
    if (it->option) s.options.emplace_back(it->option);
  }
}

// The option names and how each copies its field, for apply_scenario.
using Copy = std::function<void(WorldArgs&, const WorldArgs&)>;
const std::map<std::string, Copy>& copies() {
  static const std::map<std::string, Copy> table = [] {
    std::map<std::string, Copy> t;
#define RPB_COPY(option, field) \
  t[option] = [](WorldArgs& to, const WorldArgs& from) { to.field = from.field; }
    RPB_COPY("--world", world);
    RPB_COPY("--backend", backend);
    t["--map"] = [](WorldArgs& to, const WorldArgs& from) {
      to.map = from.map;
      to.map_text = from.map_text;
    };
    RPB_COPY("--state", state);
    RPB_COPY("--random-layout", random_layout);
    RPB_COPY("--fixed-start", fixed_start);
    RPB_COPY("--nonstationary", nonstationary);
    RPB_COPY("--relocate-every", relocate_every);
    RPB_COPY("--relocate-fraction", relocate_fraction);
    RPB_COPY("--dynamics", dynamics);
    RPB_COPY("--ticks-per-action", ticks_per_action);
    RPB_COPY("--action-seconds", action_seconds);
    RPB_COPY("--mass", mass);
    RPB_COPY("--thrust", thrust);
    RPB_COPY("--friction", friction);
    RPB_COPY("--restitution", restitution);
    RPB_COPY("--direction-noise", direction_noise);
    RPB_COPY("--magnitude-noise", magnitude_noise);
    RPB_COPY("--still-speed", still_speed);
    RPB_COPY("--velocity-state", velocity_state);
    RPB_COPY("--debris", debris);
    RPB_COPY("--pursuit", pursuit);
    RPB_COPY("--current", current);
    RPB_COPY("--drift", drift);
#undef RPB_COPY
    return t;
  }();
  return table;
}

}  // namespace

// The bytes of the JSON parser's complaint a message quotes: escaped, each may take four, and
// the message stays within one line of 400 bytes (docs/reliability.md).
constexpr std::size_t kJsonComplaintBytes = 80;

Scenario parse_scenario(const std::string& text, const std::string& path) {
  Scenario s{.path = path};
  // The JSON parser's complaint, on the line that holds byte `at`.
  const auto not_json = [&](std::size_t at, const std::string& what) {
    at = std::min(at, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    return InputError(fmt::format("{}:{}: not valid JSON: {}", quote_path(path), line,
                                  safe_line(what, kJsonComplaintBytes)));
  };
  try {
    s.contents = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    if (const auto colon = what.rfind(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw not_json(e.byte == 0 ? 0 : e.byte - 1, what);
  } catch (const nlohmann::json::exception& e) {
    // A number beyond double's range ("number overflow parsing '1e999'") comes without a byte
    // position: the line is the first that holds the quoted number.
    std::string what = e.what();
    if (const auto close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
    std::size_t at = 0;
    if (const auto open = what.find('\''), end = what.rfind('\''); open != std::string::npos && end > open)
      at = text.find(what.substr(open + 1, end - open - 1));
    throw not_json(at, what);
  }
  const Reader r(path, text);
  std::optional<DuplicateKey> duplicate;
  s.lines = key_lines(text, &duplicate);
  if (!s.contents.is_object()) r.fail("", "a scenario is a JSON object");
  if (duplicate)
    throw InputError(
        fmt::format("{}:{}: duplicate key '{}'", quote_path(path), duplicate->line, excerpt(duplicate->key)));
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::vector<Key> top = {
      {"world", "--world",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.world = rd.name(j, key, world_names());
       }},
      {"map", "--map",
       [folder](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         const std::string m = rd.name(j, key, {});
         if (m.empty()) rd.fail(key, "'map' must not be empty");
         w.map = std::filesystem::path(m).is_absolute() || folder.empty()
                     ? m
                     : (std::filesystem::path(folder) / m).string();
       }},
      {"backend", "--backend",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.backend = rd.name(j, key, {"bullet", "grid"});
       }},
      {"state", "--state",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.state = rd.name(j, key, {"markov", "paper"});
       }},
      {"random_layout", "--random-layout",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.random_layout = rd.boolean(j, key);
       }},
      {"fixed_start", "--fixed-start",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.fixed_start = rd.boolean(j, key);
       }},
      {"drift", "--drift",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         if (!j.is_array()) rd.fail(key, "'drift' must be a list of \"PARAMETER=LOW:HIGH,every=N\" strings");
         w.drift.clear();
         for (const Json& d : j) {
           const std::string text = rd.name(d, key, {});
           try {
             parse_drift(text, "'drift' entry");
           } catch (const std::invalid_argument& e) {
             rd.fail(key, e.what());
           }
           w.drift.push_back(text);
         }
       }},
      {"dynamics", "--dynamics",
       [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
         w.dynamics = rd.name(j, key, {"servo", "force"});
       }},
  };
  read_keys(r, s.contents, "", top, {"physics", "nonstationary", "seed"}, s);
  if (s.contents.contains("physics"))
    read_keys(r, r.object(s.contents["physics"], "physics"), "physics.", physics_keys(), {}, s);
  if (s.contents.contains("nonstationary")) {
    const Json& n = r.object(s.contents["nonstationary"], "nonstationary");
    const std::vector<Key> keys = {
        {"every", "--relocate-every",
         [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
           w.relocate_every = rd.count(j, key, 1, static_cast<std::int64_t>(kMaxIntervalEpisodes));
         }},
        {"fraction", "--relocate-fraction",
         [](const Reader& rd, const Json& j, const std::string& key, WorldArgs& w) {
           w.relocate_fraction = rd.number(j, key, kRelocateFractionRange);
         }},
    };
    read_keys(r, n, "nonstationary.", keys, {}, s);
    s.world.nonstationary = true;
    s.options.emplace_back("--nonstationary");
  }
  if (s.contents.contains("seed")) {
    const Json& seed = s.contents["seed"];
    if (!seed.is_number_unsigned()) r.fail("seed", "'seed' must be a whole number >= 0");
    s.seed = seed.get<std::uint64_t>();
  }
  return s;
}

Scenario read_scenario(const std::string& path) {
  Scenario s = parse_scenario(read_input_file(path, kMaxScenarioBytes, "scenario file"), path);
  // The map is read with the scenario, so that what outputs record of it is its contents.
  if (!s.world.map.empty()) s.world.map_text = read_input_file(s.world.map, kMaxMapBytes, "map file");
  return s;
}

Scenario scenario_from_record(const Json& record, const std::string& source) {
  const auto bad = [&](const std::string& what) {
    return InputError(fmt::format("{}: {}", quote_path(source), what));
  };
  if (!record.is_object() || !record.contains("path") || !record.at("path").is_string() ||
      !record.contains("contents"))
    throw bad("its scenario must be an object with a path and contents");
  Scenario s = parse_scenario(record.at("contents").dump(1), record.at("path").get<std::string>());
  if (record.contains("map")) {
    const Json& map = record.at("map");
    if (!map.is_object() || !map.contains("contents") || !map.at("contents").is_string())
      throw bad("its scenario's map must be an object with the map's contents");
    if (s.world.map.empty()) throw bad("its scenario holds a map that the scenario does not name");
    s.world.map_text = map.at("contents").get<std::string>();
  }
  return s;
}

namespace {

// The first dotted key at which two JSON values differ, objects compared key by key whatever
// their order, as "'KEY' A, not B" ("'contents'" for values that are not both objects).
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& key) {
  if (a == b) return {};
  const auto value = [](const nlohmann::json& v) { return excerpt(v.dump()); };
  const auto member = [&](const std::string& k) { return key.empty() ? k : fmt::format("{}.{}", key, k); };
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string sub = member(k);
      if (!b.contains(k)) return fmt::format("'{}' {}, not none", excerpt(sub), value(v));
      if (std::string d = first_difference(v, b.at(k), sub); !d.empty()) return d;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) return fmt::format("'{}' none, not {}", excerpt(member(k)), value(v));
  }
  return fmt::format("'{}' {}, not {}", excerpt(key.empty() ? "contents" : key), value(a), value(b));
}

}  // namespace

std::string scenario_difference(const Json& recorded, const Json& wanted) {
  const auto part = [](const Json& r, const char* name) {
    return r.is_object() && r.contains(name) ? nlohmann::json(r.at(name)) : nlohmann::json();
  };
  if (std::string d = first_difference(part(recorded, "contents"), part(wanted, "contents"), ""); !d.empty())
    return d;
  const nlohmann::json a = part(recorded, "map"), b = part(wanted, "map");
  const auto text = [](const nlohmann::json& m) {
    return m.is_object() && m.contains("contents") ? m.at("contents") : nlohmann::json();
  };
  if (text(a) != text(b)) return "the map's contents differ";
  return {};
}

OptionGiven given_among(std::vector<std::string> given) {
  return [given = std::move(given)](const std::string& option) {
    return std::find(given.begin(), given.end(), option) != given.end();
  };
}

void apply_scenario(const Scenario& scenario, const OptionGiven& given, WorldArgs& args,
                    std::uint64_t* seed) {
  for (const std::string& option : scenario.options)
    if (!given(option)) copies().at(option)(args, scenario.world);
  if (seed && scenario.seed && !given("--seed")) *seed = *scenario.seed;
}

void refuse_keys_except(const Scenario& scenario, const std::vector<std::string>& allowed,
                        const std::string& user) {
  const auto check = [&](const std::string& key) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return;
    const auto line = scenario.lines.find(key);
    throw InputError(fmt::format("{}:{}: '{}' does not apply to {} (it takes {})", quote_path(scenario.path),
                                 line == scenario.lines.end() ? 1 : line->second, excerpt(key), user,
                                 fmt::join(allowed, ", ")));
  };
  for (const auto& item : scenario.contents.items()) {
    if (item.key() == "physics" && item.value().is_object()) {
      for (const auto& inner : item.value().items()) check("physics." + inner.key());
    } else {
      check(item.key());
    }
  }
}

namespace {

// The settings only the force dynamics reads, by option and scenario key (docs/physics.md,
// "Dynamics: servo and force"); rolling debris and pursuit are refused by the world itself.
const std::vector<std::pair<std::string, std::string>>& force_only_settings() {
  static const std::vector<std::pair<std::string, std::string>> settings = [] {
    std::vector<std::pair<std::string, std::string>> list;
    for (const Key& k : physics_keys())
      if (k.force_only) list.emplace_back(k.option, std::string("physics.") + k.name);
    list.emplace_back("--drift", "drift");
    return list;
  }();
  return settings;
}

}  // namespace

void refuse_force_only_under_servo(const OptionGiven& given, const WorldArgs& args,
                                   const Scenario* scenario) {
  if (args.dynamics != "servo") return;
  for (const auto& [option, key] : force_only_settings())
    if (given(option) && !(option == "--drift" && drift_cleared(args)))
      throw InputError(fmt::format("{} needs --dynamics force (servo does not read it)", option));
  if (scenario == nullptr) return;
  for (const auto& [option, key] : force_only_settings()) {
    if (std::find(scenario->options.begin(), scenario->options.end(), option) == scenario->options.end())
      continue;
    const auto line = scenario->lines.find(key);
    throw InputError(
        fmt::format("{}:{}: '{}' needs --dynamics force (\"dynamics\": \"force\"; servo does not read it)",
                    quote_path(scenario->path), line == scenario->lines.end() ? 1 : line->second, key));
  }
}

void use_scenario(const OptionGiven& given, WorldArgs& args, std::uint64_t* seed) {
  if (args.scenario.empty()) {
    refuse_force_only_under_servo(given, args, nullptr);
    return;
  }
  const Scenario s = read_scenario(args.scenario);
  apply_scenario(s, given, args, seed);
  refuse_force_only_under_servo(given, args, &s);
  args.scenario_record = scenario_record(s);
}

nlohmann::ordered_json scenario_record(const std::optional<Scenario>& scenario) {
  if (!scenario) return nullptr;
  Json record = {{"path", scenario->path}, {"contents", scenario->contents}};
  if (scenario->world.map_text)
    record["map"] = {{"path", scenario->world.map}, {"contents", *scenario->world.map_text}};
  return record;
}

}  // namespace rpb
