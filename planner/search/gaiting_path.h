#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/geometry/vec.h"
#include "planner/search/hand_model.h"

namespace microdex {

/// One end of a gaiting move: a contact at `sample` (detach/attach along the normal
/// between c and c + 2 r n, docs/model.md section 7) or the finger's home.
struct GaitingEnd {
  bool is_contact;
  int sample;
};

namespace internal {
class GaitingSpace;
class ObjectDistanceGrid;
struct SourceSearch;
}  // namespace internal

/// What gaiting queries reuse, kept by their caller: the object's distance field on the
/// grid (it does not depend on the rotation) for the last few grids, and the last few
/// A* searches from a home, resumed by later queries with the same rotation, finger
/// and engaged fingers (the adds the graph search checks from one node). The queries
/// of one plan share one contour and hand, so one cache per plan serves them. Not safe
/// to use from two threads at once.
class GaitingCache {
 public:
  GaitingCache();
  ~GaitingCache();
  GaitingCache(const GaitingCache&) = delete;
  GaitingCache& operator=(const GaitingCache&) = delete;

 private:
  friend class internal::GaitingSpace;
  struct Entries;
  std::unique_ptr<Entries> entries_;
};

/// The free-space path of finger `finger` at object rotation theta from `from` to
/// `to`, avoiding the object and `other_centres_object_um` (engaged fingers), inside
/// the finger's travel region; world-frame waypoints including the detach/attach
/// segments; nullopt if none exists.
///
/// docs/model.md section 7. A contact end contributes `c` and `c + 2 r n`; the segment
/// between them may touch the object (its disc never enters it) and stays `2 r` from
/// the other centres. The free part keeps the centre at least `r + clearance_um`
/// from the object and `2 r + clearance_um` from every other centre, inside the
/// travel region; it is the straight segment when that is free, else an A* path on
/// an 8-connected grid in the object frame (Euclidean costs and heuristic) followed
/// by a shortcut pass that never lengthens it. The
/// grid is a square about the object origin that holds the object and every home
/// with a margin; its cell is `r / 2`, coarsened to at most
/// `internal::kMaxGridCells` nodes. `cache` keeps the work that later queries reuse
/// (see GaitingCache).
std::optional<std::vector<Vec2>> PlanGaitingPath(const SampledContour& sampled,
                                                 const HandModel& hand, int finger,
                                                 double theta_rad, GaitingEnd from, GaitingEnd to,
                                                 std::span<const Vec2> other_centres_object_um,
                                                 double clearance_um, GaitingCache& cache);

/// For every sample of `sampled`: whether finger `finger` alone (no other finger
/// engaged) has a gaiting path between its home and the sample at rotation `theta_rad`,
/// 1 or 0. The same answer as `PlanGaitingPath` from the home to each sample with no
/// other centres (and, as the free space is the same, from each sample to the home),
/// from one flood fill of the gaiting grid instead of one search per sample.
/// `detach_clear` keeps, per sample, whether its detach segment and detach point keep
/// clear of the object (1, 0, or `kDetachClearUnknown` before it is needed): that part
/// depends on neither the finger nor the rotation, so the calls of one plan share it.
std::vector<std::uint8_t> AloneGaitingPaths(const SampledContour& sampled, const HandModel& hand,
                                            int finger, double theta_rad, double clearance_um,
                                            std::vector<std::uint8_t>& detach_clear,
                                            GaitingCache& cache);

/// An entry of `AloneGaitingPaths`' `detach_clear` not computed yet.
inline constexpr std::uint8_t kDetachClearUnknown = 2;

/// The length of a polyline, in the units of its points.
double PathLength(std::span<const Vec2> path);

namespace internal {

/// The largest number of nodes of a gaiting grid.
inline constexpr int kMaxGridCells = 250000;

/// The free space of one gaiting query in the object frame (docs/model.md section 7) and
/// the grid that `PlanGaitingPath` searches: node `i` is at `Node(i)`, its 8
/// neighbours are the adjacent nodes. Tests use it to compare with a brute-force
/// search on the same graph.
class GaitingSpace {
 public:
  /// The free space of `finger` at rotation `theta_rad` with the other engaged
  /// centres `other_centres_object_um`; `sampled`, `hand` and `cache` must outlive it.
  /// @throws std::invalid_argument for a finger out of range or a negative clearance.
  GaitingSpace(const SampledContour& sampled, const HandModel& hand, int finger, double theta_rad,
               std::span<const Vec2> other_centres_object_um, double clearance_um,
               GaitingCache& cache);
  ~GaitingSpace();

  /// Nodes per side of the square grid.
  int side() const;
  double cell_um() const;
  Vec2 Node(int index) const;
  /// Whether node `index` is in the graph: every point within `cell / sqrt(2)` of it
  /// is free, so every edge between two free neighbours is free.
  bool NodeFree(int index) const;
  /// A lower bound of the signed distance from `q` to the object (negative inside),
  /// from the cached grid.
  double ObjectDistanceLowerBound(Vec2 q) const;
  /// `q` is free: exact distance to the object, other centres, travel region.
  bool PointFree(Vec2 q) const;
  /// Every point of the segment is free (conservative: may reject a free segment
  /// that grazes an obstacle).
  bool SegmentFree(Vec2 a, Vec2 b) const;
  /// The free nodes within 3 cells of `q` that a free segment joins to `q`, with the
  /// segment lengths: how an end off the grid enters it.
  std::vector<std::pair<int, double>> Links(Vec2 q) const;
  /// The shortest path from `a` to `b` over the links and the grid, both included;
  /// nullopt when there is none or an end is not free. An A* search from `a`, kept
  /// in the cache and resumed by the next query from `a` in the same space.
  std::optional<std::vector<Vec2>> GridPath(Vec2 a, Vec2 b) const;
  /// The straight segment if free, else `GridPath` shortened by shortcuts.
  std::optional<std::vector<Vec2>> FreePath(Vec2 a, Vec2 b) const;
  /// The nodes that `GridPath` from `a` can reach (1 per node, 0 else), all empty when
  /// `a` is not free.
  std::vector<std::uint8_t> ReachableFrom(Vec2 a) const;
  /// Whether `FreePath(a, b)` has a path, given `reached = ReachableFrom(a)`, for free
  /// points `a` and `b` (`PointFree`).
  bool HasFreePath(Vec2 a, Vec2 b, const std::vector<std::uint8_t>& reached) const;

 private:
  // The steps of GridPath: the cached search from `a` (a new one when none matches),
  // its open list keyed by the heuristic toward `b`, the A* run until no open node can
  // beat the best way into `b` (returning the last grid node of that way, -1 when
  // none), and the path that leads there.
  SourceSearch& SearchFrom(Vec2 a) const;
  void AimAt(SourceSearch& search, Vec2 b) const;
  int SearchToward(SourceSearch& search, Vec2 b,
                   const std::vector<std::pair<int, double>>& goal_links) const;
  std::vector<Vec2> TracePath(const SourceSearch& search, int last_node, Vec2 a, Vec2 b) const;

  std::pair<int, int> NearestCell(Vec2 q) const;
  bool InRegion(Vec2 q) const;
  bool ClearOfFingers(Vec2 q, double margin_um) const;

  GaitingCache::Entries& cache_;
  std::shared_ptr<const ObjectDistanceGrid> grid_;
  const SampledContour& sampled_;
  const HandModel& hand_;
  int finger_;
  double theta_rad_;
  double cos_, sin_;
  std::vector<Vec2> others_;
  double object_clear_um_;
  double finger_clear_um_;
};

}  // namespace internal
}  // namespace microdex
