#include "fastnav/peers/boost_astar.hpp"

#include <boost/graph/astar_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fastnav/peers/heuristic.hpp"

namespace fastnav::peers {
namespace {

// A compressed sparse row graph rather than an adjacency_list: built from one sorted edge list
// it is about twice as fast to build, and its contiguous edges search about 1.5x faster, so
// the peer is not handicapped by its container. Default vertex and edge index types, as a
// typical user would write it.
using EdgeWeight = boost::property<boost::edge_weight_t, std::uint32_t>;
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeWeight>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
// Distances, ranks (f) and the heuristic are all uint64_t: astar_search takes its default
// distance type from the edge weights (uint32_t), so inf, zero, compare and combine are passed
// explicitly to keep the arithmetic in one type (weighted squared Euclidean passes 2^32).
using Distance = std::uint64_t;
constexpr Distance kInf = std::numeric_limits<Distance>::max();

struct FoundGoal {};

class Heuristic : public boost::astar_heuristic<Graph, Distance> {
 public:
  Heuristic(core::Heuristic kind, std::uint32_t weight_q8, std::size_t width, core::CellXY goal) noexcept
      : kind_(kind), weight_q8_(weight_q8), width_(width), goal_(goal) {}
  Distance operator()(Vertex v) const noexcept {
    const auto x = static_cast<std::int32_t>(v % width_);
    const auto y = static_cast<std::int32_t>(v / width_);
    return weighted(heuristic_units(kind_, abs_diff(x, goal_.x), abs_diff(y, goal_.y)), weight_q8_);
  }

 private:
  core::Heuristic kind_;
  std::uint32_t weight_q8_;
  std::size_t width_;
  core::CellXY goal_;
};

// Boost's documented early exit: throw from examine_vertex when the goal comes off the queue.
class GoalVisitor : public boost::default_astar_visitor {
 public:
  GoalVisitor(Vertex goal, std::uint64_t* expansions) noexcept : goal_(goal), expansions_(expansions) {}
  void examine_vertex(Vertex u, const Graph&) {
    ++*expansions_;
    if (u == goal_) throw FoundGoal{};
  }

 private:
  Vertex goal_;
  std::uint64_t* expansions_;  // the visitor is copied by value inside astar_search
};

struct Move {
  std::int32_t dx;
  std::int32_t dy;
};
constexpr Move kMoves[8] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};

}  // namespace

struct BoostAStar::Impl {
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<bool> passable;  // start and goal checks; the graph alone cannot tell an isolated cell
  Graph graph;
  std::vector<Distance> distance;
  std::vector<Distance> rank;
  std::vector<Vertex> predecessor;

  std::size_t vertex(core::CellXY c) const noexcept {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
};

BoostAStar::BoostAStar(const core::GridView& grid, core::Connectivity connectivity, core::Cost unknown_as)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.width = grid.width;
  m.height = grid.height;
  const std::size_t cells = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  auto enter = [&](core::CellXY c, std::uint32_t base) { return core::step::enter_cost(base, grid.at(c), unknown_as); };
  m.passable.assign(cells, false);
  for (std::int32_t y = 0; y < grid.height; ++y)
    for (std::int32_t x = 0; x < grid.width; ++x) m.passable[m.vertex({x, y})] = enter({x, y}, 1) != core::step::blocked;

  // Edges in source order, so the graph is built from a sorted list without a sort.
  const int moves = connectivity == core::Connectivity::eight ? 8 : 4;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<std::uint32_t> weights;
  for (std::int32_t y = 0; y < grid.height; ++y) {
    for (std::int32_t x = 0; x < grid.width; ++x) {
      if (!m.passable[m.vertex({x, y})]) continue;
      for (int d = 0; d < moves; ++d) {
        const Move mv = kMoves[d];
        const bool diagonal = mv.dx != 0 && mv.dy != 0;
        const std::uint32_t w = enter({x + mv.dx, y + mv.dy}, diagonal ? core::step::diagonal : core::step::straight);
        if (w == core::step::blocked) continue;
        if (diagonal && (enter({x + mv.dx, y}, 1) == core::step::blocked || enter({x, y + mv.dy}, 1) == core::step::blocked))
          continue;
        edges.emplace_back(m.vertex({x, y}), m.vertex({x + mv.dx, y + mv.dy}));
        weights.push_back(w);
      }
    }
  }
  m.graph = Graph(boost::edges_are_sorted, edges.begin(), edges.end(), weights.begin(), cells);
  m.distance.resize(cells);
  m.rank.resize(cells);
  m.predecessor.resize(cells);
}

BoostAStar::~BoostAStar() = default;
BoostAStar::BoostAStar(BoostAStar&&) noexcept = default;
BoostAStar& BoostAStar::operator=(BoostAStar&&) noexcept = default;

PeerResult BoostAStar::plan(core::CellXY start, core::CellXY goal, core::Heuristic heuristic, double weight) {
  PeerResult r;
  Impl& m = *impl_;
  const std::optional<std::uint32_t> wq = weight_q8(weight);
  const core::GridView bounds{nullptr, m.width, m.height};
  if (!wq || !bounds.contains(start) || !bounds.contains(goal)) return r;
  const std::size_t s = m.vertex(start);
  const std::size_t t = m.vertex(goal);
  if (!m.passable[s] || !m.passable[t]) return r;

  const auto index = boost::get(boost::vertex_index, m.graph);
  try {
    boost::astar_search(m.graph, s, Heuristic(heuristic, *wq, static_cast<std::size_t>(m.width), goal),
                        boost::predecessor_map(boost::make_iterator_property_map(m.predecessor.begin(), index))
                            .distance_map(boost::make_iterator_property_map(m.distance.begin(), index))
                            .rank_map(boost::make_iterator_property_map(m.rank.begin(), index))
                            .visitor(GoalVisitor(t, &r.expansions))
                            .distance_compare(std::less<Distance>())
                            .distance_combine(boost::closed_plus<Distance>(kInf))
                            .distance_inf(kInf)
                            .distance_zero(Distance{0}));
    return r;  // the search ran out of vertices: the goal is unreachable
  } catch (const FoundGoal&) {
  }
  r.found = true;
  r.cost_units = m.distance[t];
  r.cost = static_cast<double>(r.cost_units) / core::step::units_per_cell;
  std::size_t cells = 1;
  for (std::size_t v = t; v != s; v = m.predecessor[v]) ++cells;
  r.path_cells = cells;
  return r;
}

}  // namespace fastnav::peers
