// The extension module rpb._rpb. The Python package (python/rpb/) builds the public API on it;
// nothing here is meant to be called directly. A failure of the world around us (a bad argument,
// a bad map or coverage-set file) is a ValueError whose text is the command line's one error line.
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "bindings.h"
#include "rpb/worlds/input.h"

namespace py = pybind11;

PYBIND11_MODULE(_rpb, m) {
  m.doc() = "rpb's libraries: worlds, batched stepping, learners and planning (use the rpb package)";
  m.attr("__version__") = RPB_VERSION;
  // pybind11's translator type takes the pointer by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rpb::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  rpb::python::bind_worlds(m);
  rpb::python::bind_learning(m);
}
