// The `rpb` command line: subcommands over the library, each error one line on stderr and a
// non-zero exit. Each subcommand lives in its own *_command file; main() only builds the app,
// parses, dispatches to the subcommand given and turns exceptions into that one line.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <new>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_command.h"
#include "command_error.h"
#include "experiment_command.h"
#include "golden_command.h"
#include "modelgap_command.h"
#include "pareto_command.h"
#include "render_command.h"
#include "rpb/worlds/input.h"
#include "run_command.h"
#include "simulate_command.h"
#include "worlds_command.h"

namespace {

// The most bytes of an error line.
constexpr std::size_t kMaxMessageBytes = 400;

// Prints `message` as rpb's one error line and returns `code`.
int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rpb: error: %s\n", rpb::safe_line(message, kMaxMessageBytes).c_str());
  return code;
}

// A first argument that is neither a subcommand nor --help or --version (CLI11 would only say
// that a subcommand is required).
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return {};
  const std::string first = argv[1];
  if (first == "-h" || first == "--help" || first == "--version") return {};
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == first) return {};
    names.push_back(sub->get_name());
  }
  const std::string last = names.back();
  names.pop_back();
  return fmt::format("unknown {} '{}' (expected a subcommand: {} or {})",
                     first[0] == '-' ? "option" : "subcommand", rpb::excerpt(first), fmt::join(names, ", "),
                     last);
}

int run(int argc, char** argv) {
  CLI::App app{"rpb: multi-objective reinforcement learning in non-stationary physical worlds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(RPB_VERSION));

  // In the order `rpb --help` lists them; each callable returns -1 unless its subcommand was given.
  const std::vector<std::function<int()>> commands = {
      rpb::app::add_worlds_command(app),      rpb::app::add_simulate_command(app),
      rpb::app::add_bench_command(app),       rpb::app::add_pareto_command(app),
      rpb::app::add_run_command(app),         rpb::app::add_render_command(app),
      rpb::app::add_experiment_commands(app), rpb::app::add_golden_command(app),
      rpb::app::add_modelgap_command(app)};

  if (const std::string problem = unknown_subcommand(app, argc, argv); !problem.empty())
    return fail(problem, 2);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.empty()) what = e.get_name();
    return fail(what, 2);
  }

  try {
    for (const auto& command : commands)
      if (const int rc = command(); rc >= 0) return rc;
  } catch (const rpb::app::CommandError& e) {
    return fail(e.what(), e.status());
  } catch (const std::filesystem::filesystem_error& e) {
    return fail(fmt::format("'{}': {}", rpb::quote_path(e.path1().string()), e.code().message()), 1);
  } catch (const std::bad_alloc&) {
    return fail("out of memory", 1);
  } catch (const nlohmann::json::exception&) {
    return fail("a JSON file of the output folder is malformed", 1);
  } catch (const std::exception& e) {
    return fail(e.what(), 1);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // from building the commands or printing an error: nothing left to say it with
    std::fputs("rpb: error: unexpected failure\n", stderr);
    return 1;
  }
}
