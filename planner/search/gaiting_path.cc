#include "planner/search/gaiting_path.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace microdex {
namespace internal {
namespace {

// std::hypot is several times slower, and no coordinate here is near overflow.
double Length(Vec2 v) { return std::sqrt(v.x * v.x + v.y * v.y); }

}  // namespace

// The signed distance to the contour (negative inside) at the nodes of a square
// object-frame grid, exact near the object and a lower bound (|q| - L_c) where it
// cannot matter. It depends on the contour, the grid and the thresholds only, not on
// the rotation, so one instance serves every query of a plan.
class ObjectDistanceGrid {
 public:
  ObjectDistanceGrid(const Contour& contour, double half_extent_um, double cell_um,
                     double exact_within_um)
      : lc_um_(contour.characteristic_length_um()),
        origin_um_(-half_extent_um),
        cell_um_(cell_um),
        side_(static_cast<int>(std::floor(2 * half_extent_um / cell_um)) + 1),
        distance_um_(static_cast<std::size_t>(side_) * side_) {
    for (int iy = 0; iy < side_; ++iy) {
      for (int ix = 0; ix < side_; ++ix) {
        const Vec2 q = Node(ix, iy);
        const double bound = Norm(q) - lc_um_;
        double& d = distance_um_[static_cast<std::size_t>(iy) * side_ + ix];
        if (bound >= exact_within_um) {
          d = bound;
        } else {
          d = contour.Contains(q) ? -contour.DistanceTo(q) : contour.DistanceTo(q);
        }
      }
    }
  }

  int side() const { return side_; }
  double cell_um() const { return cell_um_; }
  Vec2 Node(int ix, int iy) const {
    return {origin_um_ + ix * cell_um_, origin_um_ + iy * cell_um_};
  }
  double NodeDistance(int index) const { return distance_um_[index]; }

  // A lower bound of the signed distance at any q: the distance is 1-Lipschitz.
  double LowerBound(Vec2 q) const {
    double best = Length(q) - lc_um_;
    const int ix0 =
        std::clamp(static_cast<int>(std::floor((q.x - origin_um_) / cell_um_)), 0, side_ - 2);
    const int iy0 =
        std::clamp(static_cast<int>(std::floor((q.y - origin_um_) / cell_um_)), 0, side_ - 2);
    for (int iy = iy0; iy <= iy0 + 1; ++iy) {
      for (int ix = ix0; ix <= ix0 + 1; ++ix) {
        best = std::max(best, distance_um_[static_cast<std::size_t>(iy) * side_ + ix] -
                                  Length(q - Node(ix, iy)));
      }
    }
    return best;
  }

 private:
  double lc_um_;
  double origin_um_;
  double cell_um_;
  int side_;
  std::vector<double> distance_um_;
};

namespace {

constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kLinkCells = 3;

std::size_t HashPoints(const std::vector<Vec2>& points) {
  std::size_t h = 1469598103934665603ull;
  const auto mix = [&h](double v) {
    h ^= std::bit_cast<std::uint64_t>(v);
    h *= 1099511628211ull;
  };
  for (const Vec2& p : points) {
    mix(p.x);
    mix(p.y);
  }
  return h;
}

double SegmentPointDistance(Vec2 a, Vec2 b, Vec2 q) {
  const Vec2 ab = b - a, aq = q - a;
  const double len_sq = Dot(ab, ab);
  const double f = len_sq > 0 ? std::clamp(Dot(aq, ab) / len_sq, 0.0, 1.0) : 0.0;
  return Length(aq - f * ab);
}

}  // namespace

// What a GaitingCache keeps: the last few distance grids, each under the identity of
// its contour and layout, and the last few searches.
constexpr std::size_t kCachedGrids = 4;
constexpr std::size_t kCachedSearches = 4;

struct GridKey {
  std::size_t contour_hash;
  std::size_t points;
  double half_extent_um;
  double cell_um;
  double exact_within_um;
  friend bool operator==(const GridKey&, const GridKey&) = default;
};

// The identity of a gaiting space: everything its free space depends on.
struct SpaceKey {
  const ObjectDistanceGrid* grid;
  int finger;
  double theta_rad;
  std::vector<Vec2> others;
  double object_clear_um;
  double finger_clear_um;
  bool unlimited;
  Vec2 region_min_um;
  Vec2 region_max_um;
  Vec2 object_position_um;
  friend bool operator==(const SpaceKey&, const SpaceKey&) = default;
};

// An A* search from one source over one gaiting space, kept between queries: the
// searches of a plan mostly start at a finger's home with the same engaged fingers.
// Settled nodes keep exact distances whatever the heuristic was, so a query for
// another goal re-keys the open list with its own heuristic and goes on.
struct SourceSearch {
  static constexpr std::uint8_t kKnown = 1, kFree = 2, kSettled = 4;
  static constexpr int kFromSource = -2;

  SpaceKey key;
  Vec2 source;
  std::shared_ptr<const ObjectDistanceGrid> grid;  // keeps `key.grid` alive
  std::vector<double> dist_um;
  std::vector<int> parent;
  std::vector<std::uint8_t> status;
  std::vector<std::pair<double, int>> open;  // (g + h, node), a min-heap under std::greater
  Vec2 keyed_for;                            // the goal whose heuristic `open` holds
};

}  // namespace internal

struct GaitingCache::Entries {
  // The most recently used first.
  std::vector<std::pair<internal::GridKey, std::shared_ptr<const internal::ObjectDistanceGrid>>>
      grids;
  std::vector<std::unique_ptr<internal::SourceSearch>> searches;

  // The grid of `key`, built from `contour` when it is not among the recent ones.
  std::shared_ptr<const internal::ObjectDistanceGrid> Grid(const Contour& contour,
                                                           const internal::GridKey& key) {
    for (std::size_t i = 0; i < grids.size(); ++i) {
      if (grids[i].first == key) {
        std::rotate(grids.begin(), grids.begin() + i, grids.begin() + i + 1);
        return grids.front().second;
      }
    }
    auto grid = std::make_shared<const internal::ObjectDistanceGrid>(
        contour, key.half_extent_um, key.cell_um, key.exact_within_um);
    grids.insert(grids.begin(), {key, grid});
    if (grids.size() > internal::kCachedGrids) grids.pop_back();
    return grid;
  }
};

GaitingCache::GaitingCache() : entries_(std::make_unique<Entries>()) {}

GaitingCache::~GaitingCache() = default;

namespace internal {

GaitingSpace::GaitingSpace(const SampledContour& sampled, const HandModel& hand, int finger,
                           double theta_rad, std::span<const Vec2> other_centres_object_um,
                           double clearance_um, GaitingCache& cache)
    : cache_(*cache.entries_),
      sampled_(sampled),
      hand_(hand),
      finger_(finger),
      theta_rad_(theta_rad),
      cos_(std::cos(theta_rad)),
      sin_(std::sin(theta_rad)),
      others_(other_centres_object_um.begin(), other_centres_object_um.end()) {
  if (finger < 0 || finger >= hand.fingers()) {
    throw std::invalid_argument("finger must be in [0, " + std::to_string(hand.fingers()) +
                                "), got " + std::to_string(finger));
  }
  if (!(clearance_um >= 0) || !std::isfinite(clearance_um)) {
    throw std::invalid_argument(fmt::format("clearance_um must be non-negative, got {:g}", clearance_um));
  }
  const double r = sampled.radius_um();
  const Contour& contour = sampled.contour();
  object_clear_um_ = r + clearance_um;
  finger_clear_um_ = 2 * r + clearance_um;
  // The grid holds the object with room to pass around it, and every home.
  double half_extent = contour.characteristic_length_um() + 4 * r + 2 * clearance_um;
  for (int f = 0; f < hand.fingers(); ++f) {
    const Vec2 home = hand.HomeWorld(f) - hand.object_position_um();
    half_extent = std::max(half_extent, Norm(home) + 2 * r + clearance_um);
  }
  const double max_side = std::floor(std::sqrt(static_cast<double>(kMaxGridCells))) - 1;
  const double cell = std::max(r / 2, 2 * half_extent / max_side);
  const GridKey key{HashPoints(contour.points()), contour.points().size(), half_extent, cell,
                    object_clear_um_ + 2 * cell};
  grid_ = cache_.Grid(contour, key);
}

GaitingSpace::~GaitingSpace() = default;

int GaitingSpace::side() const { return grid_->side(); }

double GaitingSpace::cell_um() const { return grid_->cell_um(); }

Vec2 GaitingSpace::Node(int index) const {
  return grid_->Node(index % grid_->side(), index / grid_->side());
}

double GaitingSpace::ObjectDistanceLowerBound(Vec2 q) const { return grid_->LowerBound(q); }

bool GaitingSpace::InRegion(Vec2 q) const {
  if (hand_.unlimited()) return true;
  const Vec2 world{cos_ * q.x - sin_ * q.y, sin_ * q.x + cos_ * q.y};
  return hand_.ReachesWorld(finger_, world + hand_.object_position_um());
}

bool GaitingSpace::ClearOfFingers(Vec2 q, double margin_um) const {
  const double limit = finger_clear_um_ + margin_um;
  return std::all_of(others_.begin(), others_.end(), [&](Vec2 o) {
    const Vec2 d = q - o;
    return d.x * d.x + d.y * d.y >= limit * limit;
  });
}

bool GaitingSpace::NodeFree(int index) const {
  const double margin = cell_um() / kSqrt2;
  const Vec2 q = Node(index);
  return grid_->NodeDistance(index) >= object_clear_um_ + margin && ClearOfFingers(q, margin) &&
         InRegion(q);
}

bool GaitingSpace::PointFree(Vec2 q) const {
  const Contour& contour = sampled_.contour();
  return InRegion(q) && ClearOfFingers(q, 0) && !contour.Contains(q) &&
         contour.DistanceTo(q) >= object_clear_um_;
}

bool GaitingSpace::SegmentFree(Vec2 a, Vec2 b) const {
  // The region is convex, so both ends in it suffice.
  if (!InRegion(a) || !InRegion(b)) return false;
  for (Vec2 o : others_) {
    if (SegmentPointDistance(a, b, o) < finger_clear_um_) return false;
  }
  // Sphere tracing: every point within LB(p) - clearance of p is free, since the
  // signed distance is 1-Lipschitz. Steps shorter than a quarter cell count as a
  // collision, which bounds the work on a segment that grazes the object.
  const double length = Length(b - a);
  const double min_step = cell_um() / 4;
  const Vec2 direction = length > 0 ? (1.0 / length) * (b - a) : Vec2{};
  for (double t = 0;;) {
    const double step = ObjectDistanceLowerBound(a + t * direction) - object_clear_um_;
    if (step < min_step) return false;
    t += step;
    if (t >= length) return true;
  }
}

std::pair<int, int> GaitingSpace::NearestCell(Vec2 q) const {
  const Vec2 origin = Node(0);
  return {static_cast<int>(std::lround((q.x - origin.x) / cell_um())),
          static_cast<int>(std::lround((q.y - origin.y) / cell_um()))};
}

std::vector<std::pair<int, double>> GaitingSpace::Links(Vec2 q) const {
  std::vector<std::pair<int, double>> links;
  const int n = side();
  const auto [cx, cy] = NearestCell(q);
  for (int iy = std::max(0, cy - kLinkCells); iy <= std::min(n - 1, cy + kLinkCells); ++iy) {
    for (int ix = std::max(0, cx - kLinkCells); ix <= std::min(n - 1, cx + kLinkCells); ++ix) {
      const int index = iy * n + ix;
      const Vec2 node = Node(index);
      if (NodeFree(index) && SegmentFree(q, node)) links.emplace_back(index, Length(node - q));
    }
  }
  return links;
}

std::optional<std::vector<Vec2>> GaitingSpace::GridPath(Vec2 a, Vec2 b) const {
  if (!PointFree(a) || !PointFree(b)) return std::nullopt;
  const std::vector<std::pair<int, double>> goal_links = Links(b);
  if (goal_links.empty()) return std::nullopt;
  SourceSearch& search = SearchFrom(a);
  AimAt(search, b);
  const int last_node = SearchToward(search, b, goal_links);
  if (last_node < 0) return std::nullopt;
  return TracePath(search, last_node, a, b);
}

SourceSearch& GaitingSpace::SearchFrom(Vec2 a) const {
  const FingerBase& base = hand_.bases()[finger_];
  SpaceKey key{grid_.get(),        finger_,
               theta_rad_,         others_,
               object_clear_um_,   finger_clear_um_,
               hand_.unlimited(),  base.region_min_um,
               base.region_max_um, hand_.object_position_um()};
  std::vector<std::unique_ptr<SourceSearch>>& searches = cache_.searches;
  auto it = std::find_if(searches.begin(), searches.end(), [&](const auto& entry) {
    return entry->source == a && entry->key == key;
  });
  if (it != searches.end()) {
    std::rotate(searches.begin(), it, it + 1);
    return *searches.front();
  }
  auto search = std::make_unique<SourceSearch>();
  const std::size_t nodes = static_cast<std::size_t>(side()) * side();
  search->key = std::move(key);
  search->source = a;
  search->grid = grid_;
  search->dist_um.assign(nodes, std::numeric_limits<double>::infinity());
  search->parent.assign(nodes, -1);
  search->status.assign(nodes, 0);
  for (const auto& [i, length] : Links(a)) {
    search->dist_um[i] = length;
    search->parent[i] = SourceSearch::kFromSource;
    search->open.emplace_back(length, i);
  }
  search->keyed_for = Vec2{std::numeric_limits<double>::quiet_NaN(), 0};
  searches.insert(searches.begin(), std::move(search));
  if (searches.size() > kCachedSearches) searches.pop_back();
  return *searches.front();
}

void GaitingSpace::AimAt(SourceSearch& search, Vec2 b) const {
  if (search.keyed_for == b) return;
  for (auto& entry : search.open) {
    entry.first = search.dist_um[entry.second] + Length(Node(entry.second) - b);
  }
  std::make_heap(search.open.begin(), search.open.end(), std::greater<>());
  search.keyed_for = b;
}

int GaitingSpace::SearchToward(SourceSearch& search, Vec2 b,
                               const std::vector<std::pair<int, double>>& goal_links) const {
  // docs/model.md section 7: A* on the grid, Euclidean costs and heuristic. It stops when
  // no open node can improve the best way into the goal found so far: a link costs
  // exactly the heuristic of its node.
  const auto heuristic = [&](int i) { return Length(Node(i) - b); };
  std::vector<std::pair<double, int>>& open = search.open;
  double best = std::numeric_limits<double>::infinity();
  int best_node = -1;
  const auto consider = [&](int i) {
    for (const auto& [j, length] : goal_links) {
      if (j == i && search.dist_um[i] + length < best) {
        best = search.dist_um[i] + length;
        best_node = i;
      }
    }
  };
  for (const auto& link : goal_links) {
    if (search.status[link.first] & SourceSearch::kSettled) consider(link.first);
  }
  const int n = side();
  const auto [bx, by] = NearestCell(b);
  const double diagonal = cell_um() * kSqrt2;
  const auto free_node = [&](int i) {
    std::uint8_t& st = search.status[i];
    if (!(st & SourceSearch::kKnown)) {
      st |= SourceSearch::kKnown | (NodeFree(i) ? SourceSearch::kFree : 0);
    }
    return (st & SourceSearch::kFree) != 0;
  };
  while (!open.empty() && open.front().first < best) {
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const int u = open.back().second;
    open.pop_back();
    if (search.status[u] & SourceSearch::kSettled) continue;
    search.status[u] |= SourceSearch::kSettled;
    const int ux = u % n, uy = u / n;
    if (std::abs(ux - bx) <= kLinkCells && std::abs(uy - by) <= kLinkCells) consider(u);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || ux + dx < 0 || ux + dx >= n || uy + dy < 0 || uy + dy >= n) {
          continue;
        }
        const int v = u + dy * n + dx;
        if ((search.status[v] & SourceSearch::kSettled) || !free_node(v)) continue;
        const double next = search.dist_um[u] + (dx != 0 && dy != 0 ? diagonal : cell_um());
        if (next < search.dist_um[v]) {
          search.dist_um[v] = next;
          search.parent[v] = u;
          open.emplace_back(next + heuristic(v), v);
          std::push_heap(open.begin(), open.end(), std::greater<>());
        }
      }
    }
  }
  return best_node;
}

std::vector<Vec2> GaitingSpace::TracePath(const SourceSearch& search, int last_node, Vec2 a,
                                          Vec2 b) const {
  std::vector<Vec2> path{b};
  for (int i = last_node; i != SourceSearch::kFromSource; i = search.parent[i]) {
    path.push_back(Node(i));
  }
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

std::optional<std::vector<Vec2>> GaitingSpace::FreePath(Vec2 a, Vec2 b) const {
  if (!PointFree(a) || !PointFree(b)) return std::nullopt;
  if (SegmentFree(a, b)) return std::vector<Vec2>{a, b};
  std::optional<std::vector<Vec2>> grid_path = GridPath(a, b);
  if (!grid_path) return std::nullopt;
  // Shortcuts: replacing a sub-path by a free chord never lengthens the path.
  const std::vector<Vec2>& p = *grid_path;
  std::vector<Vec2> path{p.front()};
  for (std::size_t i = 0; i + 1 < p.size();) {
    std::size_t j = i + 1;
    while (j + 1 < p.size() && SegmentFree(p[i], p[j + 1])) ++j;
    path.push_back(p[j]);
    i = j;
  }
  return path;
}

std::vector<std::uint8_t> GaitingSpace::ReachableFrom(Vec2 a) const {
  const int n = side();
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(n) * n, 0);
  if (!PointFree(a)) return reached;
  std::vector<int> stack;
  for (const auto& [i, length] : Links(a)) {
    if (!reached[i]) stack.push_back(i);
    reached[i] = 1;
  }
  while (!stack.empty()) {
    const int u = stack.back();
    stack.pop_back();
    const int ux = u % n, uy = u / n;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || ux + dx < 0 || ux + dx >= n || uy + dy < 0 || uy + dy >= n) {
          continue;
        }
        const int v = u + dy * n + dx;
        if (reached[v] || !NodeFree(v)) continue;
        reached[v] = 1;
        stack.push_back(v);
      }
    }
  }
  return reached;
}

bool GaitingSpace::HasFreePath(Vec2 a, Vec2 b, const std::vector<std::uint8_t>& reached) const {
  // A link of b into a reached node (Links, tested in the order that finds one soonest),
  // else the straight segment.
  const int n = side();
  const auto [cx, cy] = NearestCell(b);
  for (int iy = std::max(0, cy - kLinkCells); iy <= std::min(n - 1, cy + kLinkCells); ++iy) {
    for (int ix = std::max(0, cx - kLinkCells); ix <= std::min(n - 1, cx + kLinkCells); ++ix) {
      const int index = iy * n + ix;
      if (reached[index] && SegmentFree(b, Node(index))) return true;
    }
  }
  return SegmentFree(a, b);
}

}  // namespace internal

namespace {

// The object part of the detach segment test below: the disc moving from c to a never
// enters the object. It does not depend on the rotation.
bool SegmentClearOfObject(const SampledContour& sampled, const internal::GaitingSpace& space,
                          Vec2 c, Vec2 a) {
  const double r = sampled.radius_um();
  const Contour& contour = sampled.contour();
  constexpr int kPieces = 32;
  const double limit = r * (1 - 1e-6);
  for (int i = 0; i <= kPieces; ++i) {
    const Vec2 p = c + (static_cast<double>(i) / kPieces) * (a - c);
    if (space.ObjectDistanceLowerBound(p) >= limit) continue;  // exact only where needed
    if (contour.Contains(p) || contour.DistanceTo(p) < limit) return false;
  }
  return true;
}

// docs/model.md section 7: the detach (or attach) segment c -> c + 2 r n. The disc may
// touch the object but never enter it, and never overlaps another finger's disc.
bool ContactSegmentFree(const SampledContour& sampled, const HandModel& hand,
                        const internal::GaitingSpace& space, int finger, double theta_rad, Vec2 c,
                        Vec2 a, std::span<const Vec2> others) {
  const double r = sampled.radius_um();
  if (!hand.Reaches(finger, c, theta_rad) || !hand.Reaches(finger, a, theta_rad)) return false;
  for (Vec2 o : others) {
    if (internal::SegmentPointDistance(a, c, o) < 2 * r * (1 - 1e-9)) return false;
  }
  return SegmentClearOfObject(sampled, space, c, a);
}

}  // namespace

std::optional<std::vector<Vec2>> PlanGaitingPath(const SampledContour& sampled,
                                                 const HandModel& hand, int finger,
                                                 double theta_rad, GaitingEnd from, GaitingEnd to,
                                                 std::span<const Vec2> other_centres_object_um,
                                                 double clearance_um, GaitingCache& cache) {
  const internal::GaitingSpace space(sampled, hand, finger, theta_rad, other_centres_object_um,
                                     clearance_um, cache);
  const double r = sampled.radius_um();
  // The contact centre (if any) and the point where the free part starts or ends.
  struct End {
    std::optional<Vec2> contact;
    Vec2 free;
  };
  const auto resolve = [&](GaitingEnd end) -> std::optional<End> {
    if (!end.is_contact) return End{std::nullopt, hand.ToObject(hand.HomeWorld(finger), theta_rad)};
    if (end.sample < 0 || end.sample >= sampled.size()) {
      throw std::invalid_argument("sample must be in [0, " + std::to_string(sampled.size()) +
                                  "), got " + std::to_string(end.sample));
    }
    const Sample& s = sampled.sample(end.sample);
    const Vec2 away = s.centre_um + 2 * r * s.normal;
    if (!ContactSegmentFree(sampled, hand, space, finger, theta_rad, s.centre_um, away,
                            other_centres_object_um)) {
      return std::nullopt;
    }
    return End{s.centre_um, away};
  };
  const std::optional<End> start = resolve(from), goal = resolve(to);
  if (!start || !goal) return std::nullopt;
  // Searches start at the home when there is one, so that the queries of one home
  // share their search (GaitingSpace::GridPath).
  const bool search_from_goal = from.is_contact && !to.is_contact;
  std::optional<std::vector<Vec2>> free = search_from_goal
                                              ? space.FreePath(goal->free, start->free)
                                              : space.FreePath(start->free, goal->free);
  if (!free) return std::nullopt;
  if (search_from_goal) std::reverse(free->begin(), free->end());

  std::vector<Vec2> object_path;
  if (start->contact) object_path.push_back(*start->contact);
  object_path.insert(object_path.end(), free->begin(), free->end());
  if (goal->contact) object_path.push_back(*goal->contact);
  std::vector<Vec2> world;
  for (Vec2 q : object_path) {
    const Vec2 w = hand.ToWorld(q, theta_rad);
    if (world.empty() || !(world.back() == w)) world.push_back(w);
  }
  return world;
}

std::vector<std::uint8_t> AloneGaitingPaths(const SampledContour& sampled, const HandModel& hand,
                                            int finger, double theta_rad, double clearance_um,
                                            std::vector<std::uint8_t>& detach_clear,
                                            GaitingCache& cache) {
  const internal::GaitingSpace space(sampled, hand, finger, theta_rad, {}, clearance_um, cache);
  const Vec2 home = hand.ToObject(hand.HomeWorld(finger), theta_rad);
  std::vector<std::uint8_t> has_path(sampled.size(), 0);
  if (!space.PointFree(home)) return has_path;
  const std::vector<std::uint8_t> reached = space.ReachableFrom(home);
  detach_clear.resize(sampled.size(), kDetachClearUnknown);
  const double r = sampled.radius_um();
  for (int j = 0; j < sampled.size(); ++j) {
    const Sample& s = sampled.sample(j);
    const Vec2 away = s.centre_um + 2 * r * s.normal;
    if (!hand.Reaches(finger, s.centre_um, theta_rad) || !hand.Reaches(finger, away, theta_rad)) {
      continue;
    }
    if (detach_clear[j] == kDetachClearUnknown) {
      const bool clear = SegmentClearOfObject(sampled, space, s.centre_um, away) &&
                         !sampled.contour().Contains(away) &&
                         sampled.contour().DistanceTo(away) >= r + clearance_um;
      detach_clear[j] = clear ? 1 : 0;
    }
    has_path[j] = detach_clear[j] == 1 && space.HasFreePath(home, away, reached);
  }
  return has_path;
}

double PathLength(std::span<const Vec2> path) {
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += Norm(path[i] - path[i - 1]);
  return length;
}

}  // namespace microdex
