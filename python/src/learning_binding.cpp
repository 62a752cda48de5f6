// Learning from Python: a run set of the protocol from the command line's run arguments (checked
// by the same code as `rpb run`), its episodes and summary as NumPy arrays, coverage sets (loaded,
// saved, acted with), and exact planning for one preference.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "bindings.h"
#include "rpb/learning/coverage_set.h"
#include "rpb/learning/offline.h"
#include "rpb/learning/planning.h"
#include "rpb/learning/preferences.h"
#include "rpb/learning/protocol.h"
#include "rpb/runs/experiment_engine.h"
#include "rpb/runs/run_config.h"
#include "rpb/runs/world_args.h"

namespace py = pybind11;

namespace rpb::python {
namespace {

// Rows of vectors (all of one length) as a rows x length array.
py::array_t<double> to_matrix(const std::vector<Vector>& rows, Eigen::Index length) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(length)});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (Eigen::Index k = 0; k < length; ++k)
      m(static_cast<py::ssize_t>(r), k) = rows[r].size() > k ? rows[r][k] : 0.0;
  return out;
}

Vector to_vector(const std::vector<double>& w) {
  Vector v(static_cast<Eigen::Index>(w.size()));
  for (std::size_t k = 0; k < w.size(); ++k) v[static_cast<Eigen::Index>(k)] = w[k];
  return v;
}

// A preference for a world of `objectives` objectives; ValueError with the library's message.
Vector preference(const std::vector<double>& w, int objectives) {
  if (w.size() > static_cast<std::size_t>(kMaxObjectives) || static_cast<int>(w.size()) != objectives)
    throw std::invalid_argument(fmt::format("a preference needs {} weights, got {}", objectives, w.size()));
  Vector v = to_vector(w);
  if (const std::string problem = preference_problem(v, objectives); !problem.empty())
    throw std::invalid_argument(problem);
  return v;
}

// Per-run figures (runs x entries) and their mean and sd over runs.
py::dict figure(const std::vector<RunResult>& runs, std::vector<double> RunResult::*field,
                const std::vector<Stat>& stats) {
  const std::size_t width = runs.empty() ? 0 : (runs.front().*field).size();
  py::array_t<double> per_run({static_cast<py::ssize_t>(runs.size()), static_cast<py::ssize_t>(width)});
  auto m = per_run.mutable_unchecked<2>();
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t k = 0; k < width; ++k)
      m(static_cast<py::ssize_t>(r), static_cast<py::ssize_t>(k)) = (runs[r].*field)[k];
  std::vector<double> mean, sd;
  for (const Stat& s : stats) mean.push_back(s.mean), sd.push_back(s.sd);
  return py::dict(py::arg("runs") = per_run, py::arg("mean") = to_array(mean), py::arg("sd") = to_array(sd));
}

py::tuple stat(const Stat& s) { return py::make_tuple(s.mean, s.sd); }

// The columns of `rpb run`'s episodes.csv, one array each.
py::dict episode_columns(const std::vector<RunResult>& runs, const RunConfig& config, const WorldSpec& spec) {
  std::size_t n = 0;
  for (const RunResult& r : runs) n += r.episodes.size();
  const auto m = static_cast<Eigen::Index>(spec.objectives.size());
  std::vector<std::int64_t> run, pref, episode, steps;
  std::vector<bool> terminated;
  std::vector<double> scalarized;
  std::vector<std::vector<double>> weights(static_cast<std::size_t>(m)), returns(static_cast<std::size_t>(m));
  for (auto* v : {&run, &pref, &episode, &steps}) v->reserve(n);
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t e = 0; e < runs[r].episodes.size(); ++e) {
      const EpisodeRecord& ep = runs[r].episodes[e];
      run.push_back(static_cast<std::int64_t>(r));
      pref.push_back(ep.preference);
      episode.push_back(static_cast<std::int64_t>(e));
      steps.push_back(ep.steps);
      terminated.push_back(ep.terminated);
      scalarized.push_back(ep.scalarized);
      const Vector& w = config.preferences[static_cast<std::size_t>(ep.preference)];
      for (Eigen::Index k = 0; k < m; ++k) {
        weights[static_cast<std::size_t>(k)].push_back(w[k]);
        returns[static_cast<std::size_t>(k)].push_back(ep.returns[k]);
      }
    }
  py::dict out;
  out["run"] = to_array(run);
  out["pref_index"] = to_array(pref);
  out["episode"] = to_array(episode);
  out["steps"] = to_array(steps);
  py::array_t<bool> term(static_cast<py::ssize_t>(n));
  std::copy(terminated.begin(), terminated.end(), term.mutable_data());
  out["terminated"] = term;
  out["scalarized"] = to_array(scalarized);
  for (Eigen::Index k = 0; k < m; ++k)
    out[py::str("w_" + spec.objectives[static_cast<std::size_t>(k)])] =
        to_array(weights[static_cast<std::size_t>(k)]);
  for (Eigen::Index k = 0; k < m; ++k)
    out[py::str(spec.objectives[static_cast<std::size_t>(k)])] =
        to_array(returns[static_cast<std::size_t>(k)]);
  return out;
}

py::dict summary(const std::vector<RunResult>& runs, const RunConfig& config, const WorldSpec& spec) {
  const Summary s = summarize(runs);
  py::dict out;
  out["world"] = spec.name;
  out["world_version"] = spec.version;
  out["objectives"] = spec.objectives;
  out["algorithm"] = std::string(algorithm_name(config.algorithm));
  out["state"] = std::string(state_encoding_name(config.world.state));
  out["gamma"] = config.sql.gamma;
  out["episodes_per_preference"] = config.episodes_per_preference;
  out["window"] = effective_window(config);
  out["preferences"] = to_matrix(config.preferences, static_cast<Eigen::Index>(spec.objectives.size()));
  std::vector<std::uint64_t> seeds;
  seeds.reserve(runs.size());
  for (const RunResult& r : runs) seeds.push_back(r.seed);
  out["seeds"] = to_array(seeds);
  out["gamma_c"] = figure(runs, &RunResult::gamma_c, s.gamma_c);
  out["gamma_l"] = figure(runs, &RunResult::gamma_l, s.gamma_l);
  out["loss"] = figure(runs, &RunResult::loss, s.loss);
  out["mean_loss"] = stat(s.mean_loss);
  if (!s.greedy_end.empty()) {
    out["greedy_end"] = figure(runs, &RunResult::greedy_end, s.greedy_end);
    out["greedy_start"] = figure(runs, &RunResult::greedy_start, s.greedy_start);
    out["greedy_loss"] = figure(runs, &RunResult::greedy_loss, s.greedy_loss);
    out["mean_greedy_loss"] = stat(s.mean_greedy_loss);
  }
  std::vector<double> bootstrapped;
  for (const Stat& b : s.bootstrapped) bootstrapped.push_back(b.mean);
  out["bootstrapped"] = to_array(bootstrapped);  // per change: the fraction of runs
  out["bootstraps"] = stat(s.bootstraps);
  if (s.quality) {
    py::dict quality;
    for (std::size_t k = 0; k < quality_names().size(); ++k)
      quality[py::str(quality_names()[k])] = stat((*s.quality)[k]);
    out["coverage_quality"] = quality;
  }
  return out;
}

py::dict run(const RunArgs& args) {
  const auto [config, spec] = checked_run_config(args);
  const int jobs =
      args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<bool> stop{false};
  bool stopped = false;
  std::vector<RunResult> runs;
  {
    py::gil_scoped_release release;
    // Ctrl-C (a pending signal) stops the run set at the end of each run's current block.
    const auto progress = [&](const Progress&) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        PyErr_Clear();
        stop.store(true);
      }
    };
    try {
      runs = run_set(config, args.runs, args.seed, jobs, progress, &stop);
    } catch (const RunSetStopped&) {
      stopped = true;
    }
  }
  if (stopped) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::list coverage;
  for (RunResult& r : runs) coverage.append(std::move(r.coverage));
  py::dict out;
  out["episodes"] = episode_columns(runs, config, spec);
  out["summary"] = summary(runs, config, spec);
  out["coverage_sets"] = coverage;
  return out;
}

// A stored policy acting greedily (TLO: thresholded), its ties broken by its own generator.
struct Policy {
  SteppingStone stone;
  Rng rng;
  int operator()(std::int64_t state) {
    if (state < 0 || state >= stone.table.states)
      throw std::invalid_argument(
          fmt::format("state {} is out of range (expected 0 to {})", state, stone.table.states - 1));
    return stone_action(stone, static_cast<int>(state), rng);
  }
};

}  // namespace

void bind_learning(py::module_& m) {
  py::class_<RunArgs>(m, "RunArgs", "A run set's arguments, as `rpb run` takes them")
      .def(py::init<>())
      .def_readwrite("world", &RunArgs::world)
      .def_readwrite("config", &RunArgs::config)
      .def_readwrite("init", &RunArgs::init)
      .def_readwrite("algo", &RunArgs::algo)
      .def_readwrite("runs", &RunArgs::runs)
      .def_readwrite("episodes_per_pref", &RunArgs::episodes_per_pref)
      .def_readwrite("prefs", &RunArgs::prefs)
      .def_readwrite("phi", &RunArgs::phi)
      .def_readwrite("distance", &RunArgs::distance)
      .def_readwrite("robustness", &RunArgs::robustness)
      .def_readwrite("window", &RunArgs::window)
      .def_readwrite("eval_episodes", &RunArgs::eval_episodes)
      .def_property(
          "alpha", [](const RunArgs& a) { return a.sql.alpha; },
          [](RunArgs& a, double v) { a.sql.alpha = v; })
      .def_property(
          "epsilon", [](const RunArgs& a) { return a.sql.epsilon; },
          [](RunArgs& a, double v) { a.sql.epsilon = v; })
      .def_readwrite("gamma", &RunArgs::gamma)
      .def_readwrite("seed", &RunArgs::seed)
      .def_readwrite("jobs", &RunArgs::jobs)
      .def_readwrite("execution", &RunArgs::execution)
      .def_readwrite("tlo_thresholds", &RunArgs::tlo_thresholds)
      .def_readwrite("rfpb_regions", &RunArgs::rfpb_regions)
      .def_readwrite("rfpb_membership", &RunArgs::rfpb_membership)
      .def_readwrite("ols_weight_floor", &RunArgs::ols_weight_floor)
      .def_readwrite("max_offline_episodes", &RunArgs::max_offline_episodes)
      .def_readwrite("no_quality", &RunArgs::no_quality);
  m.def("run", &run, py::arg("args"), "Runs a run set; its episodes, summary and coverage sets");

  py::class_<ExperimentRequest>(m, "ExperimentRequest",
                                "An experiment's arguments, as `rpb experiment` takes them")
      .def(py::init<>())
      .def_readwrite("name", &ExperimentRequest::name)
      .def_readwrite("config", &ExperimentRequest::config)
      .def_readwrite("world", &ExperimentRequest::world)
      .def_readwrite("backend", &ExperimentRequest::backend)
      .def_readwrite("scale", &ExperimentRequest::scale)
      .def_readwrite("jobs", &ExperimentRequest::jobs)
      .def_readwrite("seed", &ExperimentRequest::seed)
      .def_readwrite("shard", &ExperimentRequest::shard)
      .def_readwrite("phase", &ExperimentRequest::phase)
      .def_readwrite("sweeps", &ExperimentRequest::sweeps)
      .def_readwrite("out", &ExperimentRequest::out)
      .def_readwrite("ticks_per_action", &ExperimentRequest::ticks_per_action)
      .def_readwrite("runs", &ExperimentRequest::runs)
      .def_readwrite("episodes_per_pref", &ExperimentRequest::episodes)
      .def_readwrite("scenario", &ExperimentRequest::scenario);
  // The experiment runs without the GIL; its progress lines go to stderr, as the command line's.
  m.def(
      "experiment",
      [](ExperimentRequest request, const std::vector<std::string>& given, bool progress) {
        py::gil_scoped_release release;
        apply_experiment_scenario(given_among(given), request);
        const ExperimentProgress report = [](const std::string& line) {
          std::fprintf(stderr, "%s\n", line.c_str());
        };
        return run_experiment(request, progress ? report : ExperimentProgress{});
      },
      py::arg("request"), py::arg("given"), py::arg("progress") = false,
      "Runs an experiment into request.out, as `rpb experiment` does; the line that says what it wrote");
  m.def(
      "merge",
      [](const std::string& out, const std::vector<std::string>& sources) {
        py::gil_scoped_release release;
        return merge_experiments(out, sources);
      },
      py::arg("out"), py::arg("sources"), "Combines shard folders into `out`, as `rpb merge` does");

  py::class_<Policy>(m, "Policy", "A stored policy: policy(state) is its action")
      .def("__call__", &Policy::operator(), py::arg("state"))
      .def_property_readonly("preference", [](const Policy& p) { return to_array(p.stone.w); })
      .def_property_readonly("states", [](const Policy& p) { return p.stone.table.states; });

  py::class_<CoverageSet>(m, "CoverageSet", "The learned policies of a run (a .rpbcs file)")
      .def_readonly("world", &CoverageSet::world)
      .def_readonly("world_version", &CoverageSet::world_version)
      .def_readonly("algorithm", &CoverageSet::algorithm)
      .def_property_readonly("state",
                             [](const CoverageSet& c) { return std::string(state_encoding_name(c.state)); })
      .def("__len__", [](const CoverageSet& c) { return c.policies.size(); })
      .def("__eq__", [](const CoverageSet& a, const CoverageSet& b) { return a == b; })
      .def_property_readonly("preferences",
                             [](const CoverageSet& c) {
                               std::vector<Vector> w;
                               for (const auto& p : c.policies) w.push_back(p.w);
                               return to_matrix(w, w.empty() ? 0 : w.front().size());
                             })
      .def_property_readonly("betas",
                             [](const CoverageSet& c) {
                               std::vector<double> b;
                               for (const auto& p : c.policies) b.push_back(p.beta);
                               return to_array(b);
                             })
      .def(
          "select",
          [](const CoverageSet& c, const std::vector<double>& w) {
            if (c.policies.empty()) throw std::invalid_argument("the coverage set holds no policy");
            return c.select(preference(w, static_cast<int>(c.policies.front().w.size())));
          },
          py::arg("w"))
      .def(
          "policy",
          [](const CoverageSet& c, const std::vector<double>& w, std::uint64_t seed) {
            if (c.policies.empty()) throw std::invalid_argument("the coverage set holds no policy");
            const int chosen = c.select(preference(w, static_cast<int>(c.policies.front().w.size())));
            return Policy{c.policies[static_cast<std::size_t>(chosen)], Rng(seed)};
          },
          py::arg("w"), py::arg("seed") = 0)
      .def("to_bytes", [](const CoverageSet& c) { return py::bytes(encode_coverage_set(c)); })
      .def_static(
          "from_bytes",
          [](const py::bytes& b, const std::string& source) {
            return decode_coverage_set(std::string(b), source);
          },
          py::arg("data"), py::arg("source") = "<bytes>");
  m.def("read_coverage_set", &read_coverage_set, py::arg("path"));

  m.def(
      "plan",
      [](const WorldArgs& args, const std::vector<double>& w, double gamma) {
        check_gamma(gamma);
        const auto world = make_world(world_options(args));
        const Vector v = preference(w, static_cast<int>(world->spec().objectives.size()));
        Plan p;
        {
          py::gil_scoped_release release;
          p = plan(world->layout(), v, gamma);
        }
        return py::make_tuple(p.scalarized, to_array(p.value));
      },
      py::arg("args"), py::arg("w"), py::arg("gamma"));
  m.def("default_gamma", &default_gamma, py::arg("world"));
}

}  // namespace rpb::python
