#include "planners/h_signature.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>

#include "glog/logging.h"

namespace mpteb {
namespace {

// Sign of (b - a) x (c - a), computed from the lexicographically smaller
// end so that swapping a and b flips it exactly (rounding included).
double AntisymmetricOrient(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c) {
  const bool a_first = a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  const Eigen::Vector2d& p = a_first ? a : b;
  const Eigen::Vector2d& q = a_first ? b : a;
  const double d = (q.x() - p.x()) * (c.y() - p.y()) -
                   (c.x() - p.x()) * (q.y() - p.y());
  return a_first ? d : -d;
}

// Intermediate states winding this far are dropped: nobody wants a band that
// loops around an obstacle twice, and it bounds the search.
constexpr int kMaxIntermediateWinding = 2;

struct SearchState {
  int node;
  int parent;  // index into the state list, -1 for the start
  double g;
  std::string key;  // one int8 per charge
};

}  // namespace

int WindingCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
  if (a.y() <= c.y()) {
    if (b.y() > c.y() && AntisymmetricOrient(a, b, c) > 0) return 1;
  } else if (b.y() <= c.y() && AntisymmetricOrient(a, b, c) < 0) {
    return -1;
  }
  return 0;
}

HSignature ComputeHSignature(const std::vector<Eigen::Vector2d>& path,
                             const std::vector<Eigen::Vector2d>& charges) {
  CHECK(!path.empty());
  HSignature signature(charges.size(), 0);
  for (size_t l = 0; l < charges.size(); ++l) {
    int w = 0;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      w += WindingCrossing(path[i], path[i + 1], charges[l]);
    }
    w += WindingCrossing(path.back(), path.front(), charges[l]);
    signature[l] = w;
  }
  return signature;
}

std::vector<double> WindingAngles(const std::vector<Eigen::Vector2d>& path,
                                  const std::vector<Eigen::Vector2d>& charges) {
  std::vector<double> angles(charges.size(), 0.0);
  for (size_t l = 0; l < charges.size(); ++l) {
    double sum = 0.0;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const Eigen::Vector2d a = path[i] - charges[l];
      const Eigen::Vector2d b = path[i + 1] - charges[l];
      sum += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    angles[l] = sum;
  }
  return angles;
}

std::string HSignatureString(const HSignature& signature) {
  if (signature.empty()) return "-";
  std::string s;
  for (size_t i = 0; i < signature.size(); ++i) {
    if (i > 0) s += ' ';
    if (signature[i] > 0) s += '+';
    s += std::to_string(signature[i]);
  }
  return s;
}

std::vector<ClassPath> FindClassPaths(const VisibilityGraph& graph,
                                      int max_classes, int max_expansions,
                                      ClassSearchStats* stats) {
  CHECK_GE(max_classes, 0);
  ClassSearchStats local_stats;
  ClassSearchStats* st = stats != nullptr ? stats : &local_stats;
  *st = ClassSearchStats();
  std::vector<ClassPath> classes;
  if (max_classes == 0) return classes;
  const std::vector<Eigen::Vector2d>& charges = graph.charges();
  const int m = static_cast<int>(charges.size());
  const Eigen::Vector2d& start = graph.node(VisibilityGraph::kStart);
  const Eigen::Vector2d& goal = graph.node(VisibilityGraph::kGoal);
  const Eigen::Vector2d forward = (goal - start).norm() > 1e-9
                                      ? Eigen::Vector2d((goal - start).normalized())
                                      : Eigen::Vector2d::Zero();

  std::vector<SearchState> states;
  // (node, key) -> best g so far.
  std::unordered_map<std::string, double> best;
  using Entry = std::pair<double, int>;  // f, state index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto state_id = [](int node, const std::string& key) {
    std::string id(reinterpret_cast<const char*>(&node), sizeof(node));
    return id + key;
  };
  auto push = [&](int node, int parent, double g, std::string key) {
    const std::string id = state_id(node, key);
    auto it = best.find(id);
    if (it != best.end() && it->second <= g) return;
    best[id] = g;
    states.push_back({node, parent, g, std::move(key)});
    open.push({g + (graph.node(node) - goal).norm(),
               static_cast<int>(states.size()) - 1});
  };
  push(VisibilityGraph::kStart, -1, 0.0, std::string(m, '\0'));

  std::unordered_map<std::string, bool> found;
  while (!open.empty() && static_cast<int>(classes.size()) < max_classes) {
    const int index = open.top().second;
    open.pop();
    // Copies: `states` grows below.
    const int node = states[index].node;
    const double g = states[index].g;
    const std::string key = states[index].key;
    if (best[state_id(node, key)] < g) continue;  // stale entry
    if (node == VisibilityGraph::kGoal) {
      if (found.count(key) > 0) continue;
      found[key] = true;
      ClassPath path;
      for (int s = index; s >= 0; s = states[s].parent) {
        path.points.push_back(graph.node(states[s].node));
      }
      std::reverse(path.points.begin(), path.points.end());
      bool loops = false;
      for (double angle : WindingAngles(path.points, charges)) {
        loops |= std::abs(angle) >= 2.0 * M_PI - 1e-9;
      }
      if (loops) continue;
      path.signature.resize(key.size());
      for (size_t l = 0; l < key.size(); ++l) {
        path.signature[l] = static_cast<int8_t>(key[l]);
      }
      path.length = g;
      classes.push_back(std::move(path));
      continue;  // paths through the goal are never wanted
    }
    if (st->expansions >= max_expansions) {
      st->truncated = true;
      break;
    }
    ++st->expansions;
    const Eigen::Vector2d& u = graph.node(node);
    for (const VisibilityGraph::Arc& arc : graph.arcs(node)) {
      const int w_node = arc.to;
      if (w_node == VisibilityGraph::kStart) continue;
      // Forward only, as teb's graphs ("check if the direction is
      // backwards"): a path that doubles back through a gap is a class of
      // its own (it winds around the obstacles on both sides) that no robot
      // wants.
      if ((graph.node(w_node) - u).dot(forward) < -1e-9 * arc.length) continue;
      bool visited = false;
      for (int s = index; s >= 0 && !visited; s = states[s].parent) {
        visited = states[s].node == w_node;
      }
      if (visited) continue;
      const Eigen::Vector2d& w = graph.node(w_node);
      // The key changes only for charges inside triangle (start, u, w):
      // key(w) = key(u) - C(u, start) + C(u, w) + C(w, start).
      const double y_lo = std::min({start.y(), u.y(), w.y()});
      const double y_hi = std::max({start.y(), u.y(), w.y()});
      const double x_hi = std::max({start.x(), u.x(), w.x()});
      std::string next_key = key;
      bool too_much = false;
      for (int l = 0; l < m; ++l) {
        const Eigen::Vector2d& c = charges[l];
        if (c.y() < y_lo || c.y() > y_hi || c.x() > x_hi) continue;
        const int delta = WindingCrossing(u, w, c) +
                          WindingCrossing(w, start, c) -
                          WindingCrossing(u, start, c);
        if (delta == 0) continue;
        const int value = static_cast<int8_t>(next_key[l]) + delta;
        if (std::abs(value) > kMaxIntermediateWinding) {
          too_much = true;
          break;
        }
        next_key[l] = static_cast<char>(static_cast<int8_t>(value));
      }
      if (too_much) continue;
      push(w_node, index, g + arc.length, std::move(next_key));
    }
  }
  return classes;
}

}  // namespace mpteb
