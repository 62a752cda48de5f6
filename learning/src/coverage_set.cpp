#include "rpb/learning/coverage_set.h"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "json_fields.h"
#include "rpb/worlds/checksum.h"

namespace rpb {
namespace {

constexpr char kMagic[8] = {'R', 'P', 'B', 'C', 'S', '\r', '\n', '\x1a'};
static_assert(std::endian::native == std::endian::little, "coverage files are little-endian");

template <class T>
void put(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads fixed-size values from the byte string, failing cleanly past its end.
class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end, std::string source)
      : bytes_(bytes), end_(end), source_(std::move(source)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string take(std::size_t n) {
    need(n);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // A double that must be finite.
  double finite() {
    const double v = get<double>();
    if (!std::isfinite(v)) fail("a table holds a value that is not a finite number");
    return v;
  }
  std::size_t left() const { return end_ - pos_; }
  bool done() const { return pos_ == end_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw CoverageFileError(fmt::format("{}: {}", source_, what));
  }

 private:
  void need(std::size_t n) const {
    if (n > end_ - pos_) fail("truncated coverage-set file");
  }
  const std::string& bytes_;
  std::size_t end_;
  std::size_t pos_ = 0;
  std::string source_;
};

}  // namespace

int CoverageSet::nearest(const Vector& w, Distance kind) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const double d = distance(kind, w, policies[i].w);
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

int CoverageSet::select(const Vector& w) const {
  int best = -1;
  double best_u = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < policies.size(); ++i) {
    if (policies[i].value.size() != w.size()) return nearest(w, Distance::kEuclidean);
    const double u = w.dot(policies[i].value);
    if (u > best_u) best_u = u, best = static_cast<int>(i);
  }
  return best;
}

namespace {

std::vector<double> to_list(const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Vector from_list(const std::vector<double>& values) {
  Vector v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) v[static_cast<Eigen::Index>(k)] = values[k];
  return v;
}

}  // namespace

std::string encode_coverage_set(const CoverageSet& set) {
  nlohmann::ordered_json header = {{"world", set.world},
                                   {"world_version", set.world_version},
                                   {"algorithm", set.algorithm},
                                   {"state", state_encoding_name(set.state)}};
  const QTable* first = set.policies.empty() ? nullptr : &set.policies.front().table;
  header["states"] = first ? first->states : 0;
  header["actions"] = first ? first->actions : 0;
  header["objectives"] = first ? first->objectives : 0;
  nlohmann::ordered_json policies = nlohmann::ordered_json::array();
  for (const SteppingStone& p : set.policies)
    policies.push_back({{"w", to_list(p.w)},
                        {"beta", p.beta},
                        {"value", to_list(p.value)},
                        {"threshold", to_list(p.threshold)}});
  header["policies"] = policies;
  const std::string text = header.dump();

  std::string out(kMagic, sizeof kMagic);
  put<std::uint32_t>(out, kCoverageFormatVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  out += text;
  for (const SteppingStone& p : set.policies) {
    const QTable& t = p.table;
    put<double>(out, t.init_scalar);
    for (int k = 0; k < t.objectives; ++k) put<double>(out, t.init_vector[k]);
    // A row is stored when it was visited or holds other than the initial values.
    const auto stored = [&t](int s) {
      if (t.visited[static_cast<std::size_t>(s)]) return true;
      for (int a = 0; a < t.actions; ++a) {
        if (t.at(s, a) != t.init_scalar) return true;
        for (int k = 0; k < t.objectives; ++k)
          if (t.vec(s, a)[k] != t.init_vector[k]) return true;
      }
      return false;
    };
    std::uint32_t rows = 0;
    for (int s = 0; s < t.states; ++s) rows += stored(s);
    put<std::uint32_t>(out, rows);
    for (int s = 0; s < t.states; ++s) {
      if (!stored(s)) continue;
      put<std::uint32_t>(out, static_cast<std::uint32_t>(s));
      put<std::uint8_t>(out, t.visited[static_cast<std::size_t>(s)]);
      for (int a = 0; a < t.actions; ++a) put<double>(out, t.at(s, a));
      for (int a = 0; a < t.actions; ++a)
        for (int k = 0; k < t.objectives; ++k) put<double>(out, t.vec(s, a)[k]);
    }
  }
  put<std::uint64_t>(out, fnv1a(out));
  return out;
}

CoverageSet decode_coverage_set(const std::string& bytes, const std::string& source) {
  namespace jf = json_fields;
  const std::string name = quote_path(source);
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CoverageFileError(fmt::format("{}: not a coverage-set file", name));
  if (bytes.size() < sizeof kMagic + 4 + 8)
    throw CoverageFileError(fmt::format("{}: truncated coverage-set file", name));
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + sizeof kMagic, 4);
  if (version != kCoverageFormatVersion && version != 1)
    throw CoverageFileError(
        fmt::format("{}: coverage-set format version {}; this build reads versions 1 to {}", name, version,
                    kCoverageFormatVersion));
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != fnv1a(std::string_view(bytes).substr(0, body)))
    throw CoverageFileError(fmt::format("{}: checksum mismatch: the file is truncated or corrupted", name));

  Reader in(bytes, body, name);
  in.take(sizeof kMagic);
  in.get<std::uint32_t>();
  const auto length = in.get<std::uint32_t>();
  try {
    const jf::Json header = jf::parse(in.take(length));
    CoverageSet set{.world = jf::text(header, "world", kMaxNameBytes),
                    .world_version = static_cast<int>(jf::integer(header, "world_version", 0, 1 << 30)),
                    .algorithm = jf::text(header, "algorithm", kMaxNameBytes)};
    if (header.contains("state")) {
      const auto state = parse_state_encoding(jf::text(header, "state", kMaxNameBytes));
      if (!state) in.fail("bad header: unknown state encoding");
      set.state = *state;
    }
    const int states = static_cast<int>(jf::integer(header, "states", 0, kMaxStates));
    const int actions = static_cast<int>(jf::integer(header, "actions", 0, kMaxActions));
    const int objectives = static_cast<int>(jf::integer(header, "objectives", 0, kMaxObjectives));
    const jf::Json& policies = jf::field(header, "policies");
    if (!policies.is_array()) in.fail("bad header: 'policies' must be a list");
    // Check the declared sizes against the bytes that are there and the memory they would take,
    // before allocating any table.
    const auto per_entry =
        static_cast<std::uint64_t>(actions) * static_cast<std::uint64_t>(1 + objectives) * 8;
    const std::uint64_t least =
        8 * static_cast<std::uint64_t>(1 + objectives) + 4;  // a policy with no visited state
    if (policies.size() > in.left() / least)
      in.fail(fmt::format("the header declares {} policies; the file holds bytes for at most {}",
                          policies.size(), in.left() / least));
    const std::uint64_t memory = policies.size() * static_cast<std::uint64_t>(states) * (per_entry + 1);
    if (memory > kMaxCoverageTableBytes)
      in.fail(fmt::format("{} policies of {} states would take {} bytes; the limit is {}", policies.size(),
                          states, memory, kMaxCoverageTableBytes));
    for (const auto& p : policies) {
      const auto w = jf::numbers(p, "w", kMaxObjectives);
      if (static_cast<int>(w.size()) != objectives) in.fail("a preference has the wrong number of weights");
      const auto value = jf::numbers(p, "value", static_cast<std::size_t>(objectives));
      const auto threshold = jf::numbers(p, "threshold", static_cast<std::size_t>(objectives));
      SteppingStone stone{.w = from_list(w),
                          .beta = jf::number(p, "beta"),
                          .value = from_list(value),
                          .threshold = from_list(threshold)};
      WorldSpec shape{.objectives = std::vector<std::string>(static_cast<std::size_t>(objectives)),
                      .state_count = states,
                      .action_count = actions};
      const double init_scalar = in.finite();
      Vector init_vector(objectives);
      for (int k = 0; k < objectives; ++k) init_vector[k] = in.finite();
      const auto rows = in.get<std::uint32_t>();
      if (rows > static_cast<std::uint32_t>(states)) in.fail("more stored rows than states");
      if (rows > in.left() / (4 + (version == 1 ? 0 : 1) + per_entry)) in.fail("truncated coverage-set file");
      stone.table = QTable::filled(shape, Vector::Zero(objectives), init_vector);
      stone.table.init_scalar = init_scalar;
      std::fill(stone.table.q.begin(), stone.table.q.end(), init_scalar);
      std::int64_t previous = -1;
      for (std::uint32_t i = 0; i < rows; ++i) {
        const auto s = in.get<std::uint32_t>();
        if (s >= static_cast<std::uint32_t>(states)) in.fail("a state index is out of range");
        if (static_cast<std::int64_t>(s) <= previous)
          in.fail("stored rows are not in increasing order of state");
        previous = s;
        const int si = static_cast<int>(s);
        const std::uint8_t visited = version == 1 ? 1 : in.get<std::uint8_t>();
        if (visited > 1) in.fail("a visited flag is neither 0 nor 1");
        stone.table.visited[s] = visited;
        for (int a = 0; a < actions; ++a) stone.table.at(si, a) = in.finite();
        for (int a = 0; a < actions; ++a)
          for (int k = 0; k < objectives; ++k) stone.table.vec(si, a)[k] = in.finite();
      }
      set.policies.push_back(std::move(stone));
    }
    if (!in.done()) in.fail("unexpected bytes after the last policy");
    return set;
  } catch (const jf::FieldError& e) {
    in.fail(fmt::format("bad header: {}", e.what()));
  }
}

CoverageSet read_coverage_set(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_input_file(path, kMaxCoverageFileBytes, "coverage-set file",
                            std::string_view(kMagic, sizeof kMagic));
  } catch (const InputError& e) {
    throw CoverageFileError(e.what());
  }
  return decode_coverage_set(bytes, path);
}

std::string coverage_world_problem(const CoverageSet& set, const WorldSpec& spec) {
  if (set.world != spec.name)
    return fmt::format("the policy file is for world '{}', not '{}'", excerpt(set.world), spec.name);
  if (set.world_version > spec.version)
    return fmt::format(
        "the policy file was learned in {} version {}, newer than this build's {} (version {})", spec.name,
        set.world_version, spec.name, spec.version);
  return {};
}

}  // namespace rpb
