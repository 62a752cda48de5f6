// The parts of the extension module rpb._rpb: each binds one area of the libraries.
#pragma once

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "rpb/worlds/world.h"

namespace rpb::python {

/// A reward, return or weight vector as a float64 array.
inline pybind11::array_t<double> to_array(const Vector& v) {
  pybind11::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

/// A list of numbers as a 1-D array.
template <class T>
pybind11::array_t<T> to_array(const std::vector<T>& v) {
  pybind11::array_t<T> out(static_cast<pybind11::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

/// Throws std::invalid_argument (ValueError) unless 0 <= gamma <= 1.
inline void check_gamma(double gamma) {
  if (!(gamma >= 0 && gamma <= 1))
    throw std::invalid_argument(fmt::format("gamma must be a number in [0, 1], got {}", gamma));
}

/// Worlds: their arguments, a single world (reset, step, render, exact front) and a batch.
void bind_worlds(pybind11::module_& m);

/// Learning: run sets of the protocol, coverage sets, exact planning.
void bind_learning(pybind11::module_& m);

}  // namespace rpb::python
