// Worlds from Python: the world arguments (the command line's WorldArgs), one world with the
// Gymnasium-shaped reset and step, its OSMesa frames and exact front, and a batch of worlds
// stepped by C++ threads into NumPy arrays with the GIL released.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "bindings.h"
#include "rpb/learning/pareto.h"
#include "rpb/learning/world_batch.h"
#include "rpb/render/camera.h"
#include "rpb/render/draw_list.h"
#include "rpb/render/renderer.h"
#include "rpb/runs/scenario.h"
#include "rpb/runs/world_args.h"
#include "rpb/worlds/input.h"
#include "rpb/worlds/registry.h"
#include "rpb/worlds/rng.h"
#include "rpb/worlds/world.h"

namespace py = pybind11;

namespace rpb::python {
namespace {

// Why an action is not one of the world's, or empty.
std::string action_problem(std::int64_t action, int action_count) {
  if (action >= 0 && action < action_count) return {};
  return fmt::format("action {} is out of range (expected 0 to {})", action, action_count - 1);
}

// A Python action as a whole number: an int or a NumPy integer (anything with __index__); a
// float or anything else is a one-line TypeError rather than pybind11's list of overloads.
std::int64_t action_index(py::handle action) {
  if (!PyIndex_Check(action.ptr()))
    throw py::type_error(fmt::format(
        "an action must be a whole number, got {} of type {}", excerpt(py::repr(action).cast<std::string>()),
        py::str(py::type::handle_of(action).attr("__name__")).cast<std::string>()));
  const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(action.ptr()));
  if (!index) throw py::error_already_set();
  const long long value = PyLong_AsLongLong(index.ptr());
  if (value == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    throw std::invalid_argument(
        fmt::format("action {} is out of range", excerpt(py::repr(action).cast<std::string>())));
  }
  return value;
}

// One world as a Gymnasium environment sees it.
class PyWorld {
 public:
  explicit PyWorld(const WorldArgs& args) : options_(world_options(args)), world_(make_world(options_)) {}

  const WorldSpec& spec() const { return world_->spec(); }
  const WorldOptions& options() const { return options_; }
  const Layout& layout() const { return world_->layout(); }
  std::uint32_t events() const { return events_; }

  int reset(std::optional<std::uint64_t> seed) {
    const int state = world_->reset(seed);
    running_ = true;
    events_ = world_->episode_events();
    return state;
  }

  // (state, reward, terminated, truncated, info): Gymnasium's step.
  py::tuple step(py::handle a) {
    const std::int64_t action = action_index(a);
    if (!running_)
      throw std::invalid_argument("the episode has ended (or not begun): call reset() before step()");
    if (const std::string problem = action_problem(action, spec().action_count); !problem.empty())
      throw std::invalid_argument(problem);
    const StepResult r = world_->step(static_cast<int>(action));
    running_ = !r.terminated && !r.truncated;
    events_ = r.events;
    return py::make_tuple(r.state, to_array(r.reward), r.terminated, r.truncated, py::dict());
  }

  // The current scene drawn by OSMesa, height x width x 3 bytes.
  py::array_t<std::uint8_t> render(int width, int height) {
    const Layout& l = layout();
    if (!renderer_ || width != width_ || height != height_) {
      renderer_.reset();
      renderer_ = std::make_unique<render::Renderer>(width, height, l.rows, l.cols);
      camera_ = render::frame_world(l.rows, l.cols, width, height);
      width_ = width, height_ = height;
    }
    const render::Image& image = renderer_->draw(render::extract_draw_list(world_->snapshot()), camera_);
    py::array_t<std::uint8_t> out({height, width, 3});
    std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
    return out;
  }

  void close() { renderer_.reset(); }

 private:
  WorldOptions options_;
  std::unique_ptr<World> world_;
  bool running_ = false;
  std::uint32_t events_ = 0;
  std::unique_ptr<render::Renderer> renderer_;
  render::Camera camera_;
  int width_ = 0, height_ = 0;
};

// Value vectors as a list of numpy arrays, computed without the GIL.
template <class Compute>
py::list value_list(Compute compute) {
  std::vector<Vector> values;
  {
    py::gil_scoped_release release;
    values = compute();
  }
  py::list out;
  for (const Vector& v : values) out.append(to_array(v));
  return out;
}

// The exact Pareto front of a layout (MO-Gymnasium's pareto_front): one value vector per point.
py::list pareto_values(const Layout& layout, double gamma) {
  check_gamma(gamma);
  return value_list([&] { return exact_pareto_front(layout, gamma); });
}

// The exact convex coverage set of a layout: one value vector per point.
py::list ccs_values(const Layout& layout, double gamma) {
  check_gamma(gamma);
  return value_list([&] {
    std::vector<Vector> values;
    for (const CcsPoint& p : exact_ccs(layout, gamma)) values.push_back(p.value);
    return values;
  });
}

template <class T>
std::span<T> span_of(py::array_t<T, py::array::c_style>& a, std::size_t size, const char* what) {
  if (static_cast<std::size_t>(a.size()) != size)
    throw std::invalid_argument(fmt::format("{} must hold {} entries", what, size));
  return {a.mutable_data(), size};
}

// A batch of worlds writing into arrays the caller allocated once.
class PyBatch {
 public:
  PyBatch(const WorldArgs& args, int count, int threads) : batch_(world_options(args), count, threads) {}

  const WorldBatch& batch() const { return batch_; }
  const WorldSpec& spec() const { return batch_.spec(); }

  void reset(std::optional<std::uint64_t> seed, py::array_t<std::int64_t, py::array::c_style> states,
             py::array_t<double, py::array::c_style> rewards,
             py::array_t<bool, py::array::c_style> terminated,
             py::array_t<bool, py::array::c_style> truncated,
             py::array_t<std::uint32_t, py::array::c_style> events) {
    const BatchOutput out = output(states, rewards, terminated, truncated, events);
    py::gil_scoped_release release;
    batch_.reset(seed, out);
  }

  void step(const py::array& given, py::array_t<std::int64_t, py::array::c_style> states,
            py::array_t<double, py::array::c_style> rewards, py::array_t<bool, py::array::c_style> terminated,
            py::array_t<bool, py::array::c_style> truncated,
            py::array_t<std::uint32_t, py::array::c_style> events) {
    // Whole numbers in one row of N: a float array would be truncated and a (2, 2) array read
    // as four actions, so both are refused in one line.
    const char kind = given.dtype().kind();
    if (kind != 'i' && kind != 'u')
      throw py::type_error(fmt::format("actions must be whole numbers (an integer array), got dtype {}",
                                       py::str(given.dtype()).cast<std::string>()));
    if (given.ndim() != 1 || given.shape(0) != batch_.size())
      throw std::invalid_argument(fmt::format("expected {} actions in one row, got an array of shape {}",
                                              batch_.size(),
                                              py::str(py::tuple(given.attr("shape"))).cast<std::string>()));
    const auto actions = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(given);
    if (!actions) throw py::error_already_set();
    const BatchOutput out = output(states, rewards, terminated, truncated, events);
    const std::span<const std::int64_t> a(actions.data(), static_cast<std::size_t>(actions.size()));
    py::gil_scoped_release release;
    batch_.step(a, out);
  }

 private:
  BatchOutput output(py::array_t<std::int64_t, py::array::c_style>& states,
                     py::array_t<double, py::array::c_style>& rewards,
                     py::array_t<bool, py::array::c_style>& terminated,
                     py::array_t<bool, py::array::c_style>& truncated,
                     py::array_t<std::uint32_t, py::array::c_style>& events) {
    const auto n = static_cast<std::size_t>(batch_.size());
    const auto m = batch_.spec().objectives.size();
    return {.states = span_of(states, n, "states"),
            .rewards = span_of(rewards, n * m, "rewards"),
            .terminated = span_of(terminated, n, "terminated"),
            .truncated = span_of(truncated, n, "truncated"),
            .events = span_of(events, n, "events")};
  }
  WorldBatch batch_;
};

// The spec's fields as read-only properties of a class that has spec().
template <class T>
void bind_spec(py::class_<T>& c) {
  c.def_property_readonly("name", [](const T& w) { return w.spec().name; })
      .def_property_readonly("version", [](const T& w) { return w.spec().version; })
      .def_property_readonly("objectives", [](const T& w) { return w.spec().objectives; })
      .def_property_readonly("state_count", [](const T& w) { return w.spec().state_count; })
      .def_property_readonly("action_count", [](const T& w) { return w.spec().action_count; })
      .def_property_readonly("step_limit", [](const T& w) { return w.spec().step_limit; })
      .def_property_readonly("reward_min", [](const T& w) { return to_array(w.spec().reward_min); })
      .def_property_readonly("reward_max", [](const T& w) { return to_array(w.spec().reward_max); })
      .def_property_readonly("return_min", [](const T& w) { return to_array(w.spec().return_min); })
      .def_property_readonly("return_max", [](const T& w) { return to_array(w.spec().return_max); });
}

}  // namespace

void bind_worlds(py::module_& m) {
  py::class_<WorldArgs>(m, "WorldArgs", "A world's options, as the command line's world options take them")
      .def(py::init<>())
      .def_readwrite("world", &WorldArgs::world)
      .def_readwrite("backend", &WorldArgs::backend)
      // A map set here replaces the one a scenario named, with the contents read with it.
      .def_property(
          "map", [](const WorldArgs& a) { return a.map; },
          [](WorldArgs& a, const std::string& map) {
            a.map = map;
            a.map_text.reset();
          })
      .def_readwrite("nonstationary", &WorldArgs::nonstationary)
      .def_readwrite("relocate_every", &WorldArgs::relocate_every)
      .def_readwrite("relocate_fraction", &WorldArgs::relocate_fraction)
      .def_readwrite("random_layout", &WorldArgs::random_layout)
      .def_readwrite("fixed_start", &WorldArgs::fixed_start)
      .def_readwrite("state", &WorldArgs::state)
      .def_readwrite("ticks_per_action", &WorldArgs::ticks_per_action)
      .def_readwrite("action_seconds", &WorldArgs::action_seconds)
      .def_readwrite("mass", &WorldArgs::mass)
      .def_readwrite("dynamics", &WorldArgs::dynamics)
      .def_readwrite("thrust", &WorldArgs::thrust)
      .def_readwrite("friction", &WorldArgs::friction)
      .def_readwrite("restitution", &WorldArgs::restitution)
      .def_readwrite("direction_noise", &WorldArgs::direction_noise)
      .def_readwrite("magnitude_noise", &WorldArgs::magnitude_noise)
      .def_readwrite("still_speed", &WorldArgs::still_speed)
      .def_readwrite("current", &WorldArgs::current)
      .def_readwrite("drift", &WorldArgs::drift)
      .def_readwrite("velocity_state", &WorldArgs::velocity_state)
      .def_readwrite("debris", &WorldArgs::debris)
      .def_readwrite("pursuit", &WorldArgs::pursuit);

  m.def("world_names", &world_names, "The registered worlds, in the order `rpb worlds` lists them");
  m.def("world_info", [](const std::string& name) {
    const WorldDefinition& d = world_definition(name);
    return py::dict(py::arg("name") = d.name, py::arg("version") = d.version,
                    py::arg("objectives") = d.objectives, py::arg("title") = d.title,
                    py::arg("default_gamma") = d.default_gamma);
  });
  m.def("derive_seed", &derive_seed, py::arg("base"), py::arg("index"));
  m.def(
      "read_scenario",
      [](const std::string& path) {
        Scenario s = read_scenario(path);
        s.world.scenario = path;
        s.world.scenario_record = scenario_record(s);
        return py::make_tuple(s.world, s.seed ? py::object(py::int_(*s.seed)) : py::object(py::none()));
      },
      py::arg("path"), "A scenario file's world arguments and seed (None without one); ValueError FILE:LINE");
  m.def(
      "check_world_args",
      [](const WorldArgs& args, const std::vector<std::string>& given,
         const std::optional<std::string>& scenario) {
        const std::optional<Scenario> s = scenario ? std::optional(read_scenario(*scenario)) : std::nullopt;
        refuse_force_only_under_servo(given_among(given), args, s ? &*s : nullptr);
      },
      py::arg("args"), py::arg("given"), py::arg("scenario") = py::none(),
      "Refuses, as the command line does, a force-only setting given (options as --name) or set by the "
      "scenario while the dynamics is servo; ValueError");
  py::class_<Rng>(m, "Rng", "The project's generator (rpb/worlds/rng.h), for reproducing its streams")
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def("below", &Rng::below, py::arg("n"))
      .def("uniform", &Rng::uniform);

  py::class_<PyWorld> world(m, "World", "One world with Gymnasium's reset and step");
  world.def(py::init<const WorldArgs&>())
      .def("reset", &PyWorld::reset, py::arg("seed") = py::none())
      .def("step", &PyWorld::step, py::arg("action"))
      .def("render", &PyWorld::render, py::arg("width"), py::arg("height"))
      .def("close", &PyWorld::close)
      .def(
          "pareto_front", [](const PyWorld& w, double gamma) { return pareto_values(w.layout(), gamma); },
          py::arg("gamma"))
      .def(
          "convex_coverage_set", [](const PyWorld& w, double gamma) { return ccs_values(w.layout(), gamma); },
          py::arg("gamma"))
      .def_property_readonly("events", &PyWorld::events)
      .def_property_readonly("backend",
                             [](const PyWorld& w) { return std::string(backend_name(w.options().backend)); })
      .def_property_readonly(
          "state_encoding",
          [](const PyWorld& w) { return std::string(state_encoding_name(w.options().state)); })
      .def_property_readonly("rows", [](const PyWorld& w) { return w.layout().rows; })
      .def_property_readonly("cols", [](const PyWorld& w) { return w.layout().cols; });
  bind_spec(world);

  py::class_<PyBatch> batch(m, "Batch", "Worlds stepped together by C++ threads (next-step autoreset)");
  batch.def(py::init<const WorldArgs&, int, int>(), py::arg("args"), py::arg("count"), py::arg("threads"))
      .def("reset", &PyBatch::reset)
      .def("step", &PyBatch::step)
      .def_property_readonly("size", [](const PyBatch& b) { return b.batch().size(); })
      .def_property_readonly("threads", [](const PyBatch& b) { return b.batch().threads(); });
  bind_spec(batch);
}

}  // namespace rpb::python
