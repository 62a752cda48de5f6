#include "rpb/learning/ols.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace rpb {
namespace {

constexpr double kFeasibility = 1e-9;

// Calls `visit` with every k-subset of {0, ..., n-1}, as a sorted index vector.
template <class Visit>
void for_each_subset(int n, int k, Visit visit) {
  std::vector<int> idx(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) idx[static_cast<std::size_t>(i)] = i;
  if (k > n) return;
  for (;;) {
    visit(idx);
    int i = k - 1;
    while (i >= 0 && idx[static_cast<std::size_t>(i)] == n - k + i) --i;
    if (i < 0) return;
    ++idx[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < k; ++j)
      idx[static_cast<std::size_t>(j)] = idx[static_cast<std::size_t>(j - 1)] + 1;
  }
}

}  // namespace

std::vector<Eigen::VectorXd> polyhedron_vertices(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int d = static_cast<int>(A.cols());
  std::vector<Eigen::VectorXd> out;
  for_each_subset(static_cast<int>(A.rows()), d, [&](const std::vector<int>& rows) {
    Eigen::MatrixXd system(d, d);
    Eigen::VectorXd r(d);
    for (int i = 0; i < d; ++i) {
      system.row(i) = A.row(rows[static_cast<std::size_t>(i)]);
      r[i] = b[rows[static_cast<std::size_t>(i)]];
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
    if (lu.rank() < d) return;
    const Eigen::VectorXd x = lu.solve(r);
    const double scale = 1.0 + b.cwiseAbs().maxCoeff();
    if (((A * x - b).array() > kFeasibility * scale).any()) return;
    for (const auto& v : out)
      if ((v - x).cwiseAbs().maxCoeff() < kFeasibility * scale) return;
    out.push_back(x);
  });
  return out;
}

double envelope(const std::vector<Vector>& values, const Vector& w) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vector& v : values) best = std::max(best, w.dot(v));
  return best;
}

std::vector<Vector> corner_weights(const std::vector<Vector>& values, int objectives) {
  // Variables x = (w_1 .. w_{M-1}, y) with w_M = 1 - sum: w_m >= 0, w_M >= 0, y >= v . w. The
  // weights are of order 1 and y of the order of the values: y is measured in units of `scale`,
  // the values' magnitude, so that every coordinate has the one scale polyhedron_vertices'
  // tolerances assume (otherwise values of 1e8 make weights 1e-7 apart indistinguishable).
  // A power of two, so that scaling rounds nothing.
  double largest = 1.0;
  for (const Vector& v : values) largest = std::max(largest, v.cwiseAbs().maxCoeff());
  const double scale = std::exp2(std::ceil(std::log2(largest)));
  const int d = objectives;  // M - 1 weights and y
  const int rows = objectives + static_cast<int>(values.size());
  Eigen::MatrixXd constraints = Eigen::MatrixXd::Zero(rows, d);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  for (int m = 0; m < objectives - 1; ++m) constraints(m, m) = -1.0;              // -w_m <= 0
  for (int m = 0; m < objectives - 1; ++m) constraints(objectives - 1, m) = 1.0;  // sum w_m <= 1
  b[objectives - 1] = 1.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const Vector& v = values[k];
    const int r = objectives + static_cast<int>(k);
    for (int m = 0; m < objectives - 1; ++m) constraints(r, m) = (v[m] - v[objectives - 1]) / scale;
    constraints(r, d - 1) = -1.0;
    b[r] = -v[objectives - 1] / scale;
  }
  std::vector<Vector> corners;
  if (values.empty()) return corners;
  for (const Eigen::VectorXd& x : polyhedron_vertices(constraints, b)) {
    Vector w(objectives);
    double last = 1.0;
    for (int m = 0; m < objectives - 1; ++m) last -= (w[m] = std::max(0.0, x[m]));
    w[objectives - 1] = std::max(0.0, last);
    double sum = 0;
    for (int m = 0; m < objectives; ++m) sum += w[m];
    for (int m = 0; m < objectives; ++m) {
      w[m] /= sum;
      if (w[m] < kSimplexSnap) w[m] = 0.0;  // snap rounding noise onto the simplex's faces
      if (w[m] > 1 - kSimplexSnap) w[m] = 1.0;
    }
    corners.push_back(w);
  }
  return corners;
}

double optimistic_value(const Vector& w, const std::vector<Vector>& visited,
                        const std::vector<double>& found) {
  const int d = static_cast<int>(w.size());
  Eigen::MatrixXd constraints(static_cast<Eigen::Index>(visited.size()), d);
  Eigen::VectorXd b(static_cast<Eigen::Index>(visited.size()));
  for (std::size_t k = 0; k < visited.size(); ++k) {
    for (int m = 0; m < d; ++m) constraints(static_cast<Eigen::Index>(k), m) = visited[k][m];
    b[static_cast<Eigen::Index>(k)] = found[k];
  }
  double best = -std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& v : polyhedron_vertices(constraints, b)) {
    double value = 0;
    for (int m = 0; m < d; ++m) value += w[m] * v[m];
    best = std::max(best, value);
  }
  return best;
}

}  // namespace rpb
