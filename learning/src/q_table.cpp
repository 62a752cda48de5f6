#include "rpb/learning/q_table.h"

namespace rpb {

QTable QTable::filled(const WorldSpec& spec, const Vector& w, const Vector& vector) {
  QTable t;
  t.states = spec.state_count;
  t.actions = spec.action_count;
  t.objectives = static_cast<int>(spec.objectives.size());
  t.init_scalar = w.dot(vector);
  t.init_vector = vector;
  const auto entries = static_cast<std::size_t>(t.states) * static_cast<std::size_t>(t.actions);
  t.q.assign(entries, t.init_scalar);
  t.qv.resize(entries * static_cast<std::size_t>(t.objectives));
  for (std::size_t e = 0; e < entries; ++e)
    for (int k = 0; k < t.objectives; ++k)
      t.qv[e * static_cast<std::size_t>(t.objectives) + static_cast<std::size_t>(k)] = vector[k];
  t.visited.assign(static_cast<std::size_t>(t.states), 0);
  return t;
}

int QTable::greedy(int s, Rng& rng) const {
  const double* row = &q[entry(s, 0)];
  int best = 0, ties = 1;
  for (int a = 1; a < actions; ++a) {
    if (row[a] > row[best]) {
      best = a;
      ties = 1;
    } else if (row[a] == row[best]) {
      ++ties;
    }
  }
  if (ties == 1) return best;
  int pick = static_cast<int>(rng.below(static_cast<std::uint32_t>(ties)));
  for (int a = 0; a < actions; ++a)
    if (row[a] == row[best] && pick-- == 0) return a;
  return best;
}

int QTable::greedy(int s) const {
  const double* row = &q[entry(s, 0)];
  int best = 0;
  for (int a = 1; a < actions; ++a)
    if (row[a] > row[best]) best = a;
  return best;
}

Vector QTable::value(int s) const {
  const int a = greedy(s);
  Vector v(objectives);
  for (int k = 0; k < objectives; ++k) v[k] = vec(s, a)[k];
  return v;
}

}  // namespace rpb
