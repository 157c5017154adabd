#include "planner/search/coverage_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace microdex::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The rotation step of direction index `di`.
int Dir(int di) { return di == 0 ? 1 : -1; }

}  // namespace

CoverageBound::CoverageBound(std::span<const std::uint8_t> admissible, int fingers, int t_min,
                             int t_max, int goal, StepCosts costs, const ReachesFn& reaches,
                             const MayGaitFn& may_gait)
    : admissible_(admissible.begin(), admissible.end()),
      samples_(static_cast<int>(admissible.size())),
      fingers_(fingers),
      t_min_(t_min),
      t_max_(t_max),
      goal_(goal),
      costs_(costs),
      reaches_(reaches) {
  const std::int64_t range = static_cast<std::int64_t>(t_max) - t_min + 1;
  per_finger_ = static_cast<bool>(reaches) &&
                std::int64_t{fingers} * 2 * range * samples_ <= kMaxTableEntries;
  if (per_finger_) {
    // Walk each rolling line from the grid's far end back: a valid contact rolls one
    // step more than the contact it rolls onto, none past the bound.
    steps_.assign(static_cast<std::size_t>(fingers) * 2 * range * samples_, -1);
    for (int f = 0; f < fingers; ++f) {
      for (int di = 0; di < 2; ++di) {
        const int dir = Dir(di);
        const int first = dir > 0 ? t_max : t_min;
        for (int t = first; t_min <= t && t <= t_max; t -= dir) {
          std::int32_t* row = &steps_[static_cast<std::size_t>(Index(f, di, t)) * samples_];
          const std::int32_t* next =
              t == first ? nullptr : &steps_[static_cast<std::size_t>(Index(f, di, t + dir)) * samples_];
          for (int j = 0; j < samples_; ++j) {
            if (!Valid(f, j, t)) continue;
            const int onto = ((j - dir) % samples_ + samples_) % samples_;
            row[j] = next != nullptr && next[onto] >= 0 ? next[onto] + 1 : 0;
          }
        }
      }
    }
  } else {
    // Without travel regions: per direction, how many admissible samples follow a
    // sample in the rolling direction (capped at S); the bound clips at query time.
    steps_.assign(2 * static_cast<std::size_t>(samples_), -1);
    for (int di = 0; di < 2; ++di) {
      const int dir = Dir(di);
      std::int32_t* row = &steps_[static_cast<std::size_t>(di) * samples_];
      int blocked = -1;
      for (int j = 0; j < samples_; ++j) {
        if (!admissible_[j]) blocked = j;
      }
      for (int j = 0; j < samples_; ++j) row[j] = admissible_[j] ? samples_ : -1;
      if (blocked < 0) continue;
      for (int i = 1; i <= samples_; ++i) {  // against the rolling direction
        const int j = ((blocked + dir * i) % samples_ + samples_) % samples_;
        if (!admissible_[j]) continue;
        const int onto = ((j - dir) % samples_ + samples_) % samples_;
        row[j] = admissible_[onto] ? std::min(samples_, row[onto] + 1) : 0;
      }
    }
  }
  if (per_finger_) may_gait_ = may_gait;
  for (int di = 0; di < 2; ++di) {
    const int dir = Dir(di);
    std::vector<std::int32_t>& furthest = furthest_[di];
    furthest.assign(range, 0);
    for (int t = t_min; t <= t_max; ++t) {
      int best = t;
      for (int f = 0; f < (per_finger_ ? fingers : 1); ++f) {
        for (int j = 0; j < samples_; ++j) {
          if (!admissible_[j]) continue;
          const int end = t + dir * Steps(f, di, j, t);
          best = dir > 0 ? std::max(best, end) : std::min(best, end);
        }
      }
      furthest[t - t_min] = best;
    }
  }
  add_order_.resize(per_finger_ ? static_cast<std::size_t>(fingers) * 2 * range : 2);
  bytes_ = steps_.capacity() * sizeof(std::int32_t) +
           (furthest_[0].capacity() + furthest_[1].capacity()) * sizeof(std::int32_t) +
           add_order_.capacity() * sizeof(std::vector<int>);
}

bool CoverageBound::Addable(int finger, int sample, int t) const {
  return Valid(finger, sample, t) && (!may_gait_ || may_gait_(finger, sample, t));
}

// The run through (j, t) is the stretch of its rolling line (j + t constant modulo S)
// where the contact stays valid. Walks it once, asking may_gait at each position, and
// keeps the answer for every contact of the run.
bool CoverageBound::Stuck(int finger, int sample, int t) {
  if (!may_gait_) return false;
  const std::size_t range = static_cast<std::size_t>(t_max_ - t_min_ + 1);
  if (stuck_.empty()) {
    stuck_.assign(static_cast<std::size_t>(fingers_) * range * samples_, kStuckUnknown);
    bytes_ += stuck_.capacity();
  }
  const auto at = [&](int j, int u) {
    return (finger * range + (u - t_min_)) * samples_ + j;
  };
  if (stuck_[at(sample, t)] != kStuckUnknown) return stuck_[at(sample, t)] != 0;
  // Toward +t the sample index falls by one a step.
  const auto on_line = [&](int u) { return ((sample - (u - t)) % samples_ + samples_) % samples_; };
  int first = t, last = t;
  while (first > t_min_ && Valid(finger, on_line(first - 1), first - 1)) --first;
  while (last < t_max_ && Valid(finger, on_line(last + 1), last + 1)) ++last;
  bool removable = false;
  for (int u = first; u <= last && !removable; ++u) removable = may_gait_(finger, on_line(u), u);
  // The goal lies toward +t from the run's contacts below it, toward -t from those above.
  for (int u = first; u <= last; ++u) {
    const bool reaches_goal = goal_ >= u ? last >= goal_ : first <= goal_;
    stuck_[at(on_line(u), u)] = !removable && !reaches_goal ? 1 : 0;
  }
  return stuck_[at(sample, t)] != 0;
}

int CoverageBound::Index(int finger, int di, int t) const {
  return (finger * 2 + di) * (t_max_ - t_min_ + 1) + (t - t_min_);
}

bool CoverageBound::Valid(int finger, int sample, int t) const {
  return admissible_[sample] && (!reaches_ || reaches_(finger, sample, t));
}

int CoverageBound::Steps(int finger, int di, int sample, int t) const {
  if (per_finger_) {
    return std::max(0, steps_[static_cast<std::size_t>(Index(finger, di, t)) * samples_ + sample]);
  }
  const int to_bound = di == 0 ? t_max_ - t : t - t_min_;
  return std::max(0, std::min(steps_[static_cast<std::size_t>(di) * samples_ + sample], to_bound));
}

bool CoverageBound::Gaiting::Before(const Gaiting& other) const {
  if (cost_um != other.cost_um) {
    if (std::isinf(cost_um) || std::isinf(other.cost_um)) return cost_um < other.cost_um;
    const double tolerance = 1e-9 * std::max(std::abs(cost_um), std::abs(other.cost_um));
    if (cost_um < other.cost_um - tolerance) return true;
    if (other.cost_um < cost_um - tolerance) return false;
  }
  return steps < other.steps;
}

std::size_t CoverageBound::MemoHash::operator()(const MemoKey& key) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::int32_t v : key) {
    h ^= static_cast<std::uint32_t>(v);
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
  }
  return static_cast<std::size_t>(h);
}

double CoverageBound::StopCost(int k, int removes, int adds, bool has_last_removed) const {
  // Depth-first over the orders (at most five of each kind).
  const auto best = [&](auto&& self, int done_removes, int done_adds, bool after_remove) -> double {
    if (done_removes == removes && done_adds == adds) return 0.0;
    const int engaged = k - done_removes + done_adds;
    double cost = kInfinity;
    if (done_removes < removes && engaged >= 3) {
      cost = costs_.remove_um + self(self, done_removes + 1, done_adds, true);
    }
    if (done_adds < adds && engaged < fingers_) {
      const double add = after_remove ? std::min(costs_.readd_um, costs_.add_um) : costs_.add_um;
      cost = std::min(cost, add + self(self, done_removes, done_adds + 1, false));
    }
    return cost;
  };
  return best(best, 0, 0, has_last_removed);
}

// At position p (ascending ends, capped at the target) a stop removes the r fingers
// that end first (at least those ending at p, which block the next roll) and adds m
// fingers that end at furthest(p) (no engaged finger ends beyond it); then every
// finger rolls to the next end, where the next stop is. Doing a step later than
// needed never costs more and leaves ends at least as far (furthest is
// non-decreasing), except a re-add right after a remove, which the stop covers.
CoverageBound::Gaiting CoverageBound::FromStop(int di, int p, const Ends& ends, int k,
                                               bool has_last_removed) {
  const int dir = Dir(di);
  const int target = dir * goal_;
  if (ends[0] >= target) return {};
  MemoKey key{};
  key[0] = (di << 4) | (has_last_removed ? 8 : 0) | k;
  key[1] = p;
  for (int i = 0; i < k; ++i) key[2 + i] = ends[i];
  if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
  int forced = 0;
  while (forced < k && ends[forced] == p) ++forced;
  const int grow = std::min(target, dir * furthest_[di][dir * p - t_min_]);
  const int most_adds = grow > p ? fingers_ : 0;
  Gaiting best{kInfinity, 0};
  for (int removes = forced; removes <= k; ++removes) {
    for (int adds = 0; adds <= most_adds; ++adds) {
      const int after = k - removes + adds;
      if (after < 2 || after > fingers_) continue;
      Gaiting option;
      if (removes == 0 && adds == 0) {
        option = FromStop(di, ends[0], ends, k, false);  // roll on to the first end
      } else {
        option = {StopCost(k, removes, adds, has_last_removed), removes + adds};
        if (option.cost_um == kInfinity || option.cost_um > best.cost_um) continue;
        Ends next{};
        int n = 0;
        for (int i = removes; i < k; ++i) next[n++] = ends[i];
        for (int i = 0; i < adds; ++i) next[n++] = grow;
        if (next[0] < target) {
          const Gaiting rest = FromStop(di, next[0], next, after, false);
          option.cost_um += rest.cost_um;
          option.steps += rest.steps;
        }
      }
      if (option.Before(best)) best = option;
    }
  }
  memo_.emplace(key, best);
  bytes_ += sizeof(MemoKey) + sizeof(double) + 2 * sizeof(void*);
  return best;
}

CoverageBound::Gaiting CoverageBound::GaitingCost(int t, std::span<const int> ends,
                                                  bool has_last_removed) {
  const int dir = goal_ > t ? 1 : -1;
  const int di = dir > 0 ? 0 : 1;
  const int target = dir * goal_;
  Ends positions{};
  const int k = static_cast<int>(ends.size());
  for (int i = 0; i < k; ++i) positions[i] = std::min(target, dir * ends[i]);
  std::sort(positions.begin(), positions.begin() + k);
  return FromStop(di, dir * t, positions, k, has_last_removed);
}

std::span<const int> CoverageBound::AddOrder(int finger, int di, int t) {
  std::vector<int>& order = add_order_[per_finger_ ? Index(finger, di, t) : di];
  if (order.empty()) {
    for (int j = 0; j < samples_; ++j) {
      if (per_finger_ ? Addable(finger, j, t) : admissible_[j] != 0) order.push_back(j);
    }
    // Without travel regions the row is the same for every t (Steps clips it), so
    // sort by the row itself: the order then holds for every t.
    const std::int32_t* row =
        &steps_[static_cast<std::size_t>(per_finger_ ? Index(finger, di, t) : di) * samples_];
    std::stable_sort(order.begin(), order.end(), [row](int a, int b) { return row[a] > row[b]; });
    bytes_ += order.capacity() * sizeof(int);
  }
  return order;
}

}  // namespace microdex::internal
