#include "planner/search/coverage_bound.h"

#include <algorithm>
#include <bit>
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
  const int rows = per_finger_ ? fingers : 1;
  for (int di = 0; di < 2; ++di) {
    const int dir = Dir(di);
    std::vector<std::int32_t>& furthest = furthest_[di];
    furthest.assign(static_cast<std::size_t>(rows) * range, 0);
    for (int f = 0; f < rows; ++f) {
      for (int t = t_min; t <= t_max; ++t) {
        int best = t;
        for (int j = 0; j < samples_; ++j) {
          if (!admissible_[j]) continue;
          const int end = t + dir * Steps(f, di, j, t);
          best = dir > 0 ? std::max(best, end) : std::min(best, end);
        }
        furthest[f * range + (t - t_min)] = best;
      }
    }
  }
  const std::size_t finger_masks = std::size_t{1} << fingers;
  stop_costs_.assign(finger_masks * (fingers + 1) * finger_masks * finger_masks,
                     std::numeric_limits<double>::quiet_NaN());
  add_order_.resize(per_finger_ ? static_cast<std::size_t>(fingers) * 2 * range : 2);
  bytes_ = steps_.capacity() * sizeof(std::int32_t) +
           (furthest_[0].capacity() + furthest_[1].capacity()) * sizeof(std::int32_t) +
           add_order_.capacity() * sizeof(std::vector<int>) + stop_costs_.capacity() * sizeof(double);
}

bool CoverageBound::Addable(int finger, int sample, int t) const {
  return Valid(finger, sample, t) && (!may_gait_ || may_gait_(finger, sample, t));
}

// The run through (j, t) is the stretch of its rolling line (j + t constant modulo S)
// where the contact stays valid. Walks it once, asking may_gait at each position, and
// keeps the answer for every contact of the run.
bool CoverageBound::Stuck(int finger, int sample, int t) {
  if (!may_gait_) return false;
  const int rotations = t_max_ - t_min_ + 1;
  const auto range = static_cast<std::size_t>(rotations);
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

double CoverageBound::StopCost(unsigned engaged, int last_removed, unsigned removes,
                               unsigned adds) {
  const std::size_t masks = std::size_t{1} << fingers_;
  double& memo =
      stop_costs_[((engaged * (fingers_ + 1) + (last_removed + 1)) * masks + removes) * masks + adds];
  if (!std::isnan(memo)) return memo;
  // Depth-first over the orders (at most five steps of each kind).
  const auto best = [&](auto&& self, unsigned now, unsigned removed, unsigned added,
                        int last) -> double {
    if (removed == removes && added == adds) return 0.0;
    double cost = kInfinity;
    for (int f = 0; f < fingers_; ++f) {
      const unsigned bit = 1u << f;
      if ((removes & ~removed & bit) != 0 && std::popcount(now) >= 3) {
        cost = std::min(cost, costs_.remove_um + self(self, now & ~bit, removed | bit, added, f));
      }
      // A finger to be removed is added back only after its remove.
      if ((adds & ~added & bit) != 0 && (now & bit) == 0 &&
          ((removes & bit) == 0 || (removed & bit) != 0)) {
        const double add = f == last ? costs_.readd_um : costs_.add_um;
        cost = std::min(cost, add + self(self, now | bit, removed, added | bit, -1));
      }
    }
    return cost;
  };
  memo = best(best, engaged, 0, 0, last_removed);
  return memo;
}

void CoverageBound::Fold(Ends& ends, int& last_removed) const {
  Ends folded;
  folded.fill(kFree);
  int k = 0;
  for (int f = 0; f < fingers_; ++f) {
    if (ends[f] != kFree) folded[k++] = ends[f];
  }
  std::sort(folded.begin(), folded.begin() + k);
  last_removed = last_removed >= 0 ? k : -1;
  ends = folded;
}

// At position p a stop removes the fingers of some set (at least those ending at p,
// which block the next roll) and adds some free or just-removed fingers, each with the
// end of its best run through p (a later end is never worse); then every finger rolls
// to the next end, where the next stop is. Doing a step later than needed never costs
// more and leaves ends at least as far (furthest is non-decreasing), except a re-add
// right after a remove, which the stop covers.
CoverageBound::Gaiting CoverageBound::FromStop(int di, int p, Ends ends, int last_removed,
                                               bool must_step) {
  const int dir = Dir(di);
  const int target = dir * goal_;
  if (!per_finger_) Fold(ends, last_removed);
  unsigned engaged = 0;
  unsigned forced = 0;
  int first = target;  // the first end of an engaged finger
  for (int f = 0; f < fingers_; ++f) {
    if (ends[f] == kFree) continue;
    engaged |= 1u << f;
    if (ends[f] == p) forced |= 1u << f;
    first = std::min(first, ends[f]);
  }
  if (first >= target && !must_step) return {};
  MemoKey key{};
  key[0] = (di << 4) | (must_step ? 8 : 0) | (last_removed + 1);
  key[1] = p;
  for (int f = 0; f < fingers_; ++f) key[2 + f] = ends[f];
  if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
  // The end each finger gets when added here; only those beyond p are worth adding.
  const int range = t_max_ - t_min_ + 1;
  Ends grown{};
  unsigned growing = 0;
  for (int f = 0; f < fingers_; ++f) {
    const int row = per_finger_ ? f : 0;
    grown[f] = std::min(target, dir * furthest_[di][row * range + (dir * p - t_min_)]);
    if (grown[f] > p) growing |= 1u << f;
  }
  Gaiting best{kInfinity, 0};
  if (forced == 0 && !must_step) best = FromStop(di, first, ends, -1, false);  // roll on
  const unsigned all = (1u << fingers_) - 1;
  const unsigned optional = engaged & ~forced;
  for (unsigned extra = optional;; extra = (extra - 1) & optional) {  // every subset
    const unsigned removes = forced | extra;
    const unsigned candidates = ((all & ~engaged) | removes) & growing;
    for (unsigned adds = candidates;; adds = (adds - 1) & candidates) {
      const int after = std::popcount(engaged & ~removes) + std::popcount(adds);
      if ((removes | adds) != 0 && after >= 2) {
        Gaiting option{StopCost(engaged, last_removed, removes, adds),
                       std::popcount(removes) + std::popcount(adds)};
        if (option.cost_um != kInfinity && option.cost_um <= best.cost_um) {
          Ends next = ends;
          int next_first = target;
          for (int f = 0; f < fingers_; ++f) {
            if ((removes >> f & 1u) != 0) next[f] = kFree;
            if ((adds >> f & 1u) != 0) next[f] = grown[f];
            if (next[f] != kFree) next_first = std::min(next_first, next[f]);
          }
          if (next_first < target) {
            const Gaiting rest = FromStop(di, next_first, next, -1, false);
            option.cost_um += rest.cost_um;
            option.steps += rest.steps;
          }
          if (option.Before(best)) best = option;
        }
      }
      if (adds == 0) break;
    }
    if (extra == 0) break;
  }
  memo_.emplace(key, best);
  bytes_ += sizeof(MemoKey) + sizeof(Gaiting) + 2 * sizeof(void*);
  return best;
}

CoverageBound::Gaiting CoverageBound::GaitingCost(int t, std::span<const int> ends,
                                                  int last_removed, std::optional<int> set_reach) {
  const int dir = goal_ > t ? 1 : -1;
  const int di = dir > 0 ? 0 : 1;
  const int target = dir * goal_;
  Ends positions;
  positions.fill(kFree);
  int first = target;
  for (int f = 0; f < fingers_; ++f) {
    if (ends[f] == kFree) continue;
    positions[f] = std::min(target, dir * ends[f]);
    first = std::min(first, positions[f]);
  }
  const int here = dir * t;
  if (!set_reach) return FromStop(di, here, positions, last_removed, false);
  // No finger rolls past its own end, so neither does the set. A first gaiting step
  // after a roll (forward or back) finds last_removed reset, and comes no cheaper than
  // at the stop; one right here keeps the re-add of the last removed finger cheap.
  const int stop = std::min(first, here + *set_reach);
  if (stop == here) return FromStop(di, here, positions, last_removed, true);
  const Gaiting later = FromStop(di, stop, positions, -1, true);
  if (last_removed < 0) return later;
  const Gaiting now = FromStop(di, here, positions, last_removed, true);
  return now.Before(later) ? now : later;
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
