#include "planner/search/initial_grasp.h"

#include <array>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace microdex {
namespace {

constexpr int kRandomAttempts = 4096;

// An unbiased draw in [0, n).
std::uint64_t Below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

std::string SetText(std::span<const int> set) {
  std::string text = "{";
  for (std::size_t i = 0; i < set.size(); ++i) {
    text += (i > 0 ? ", " : "") + std::to_string(set[i]);
  }
  return text + "}";
}

}  // namespace

StartCheck CheckExplicitStart(const LazyMaps& maps, const HandModel& hand,
                              std::span<const StartContact> contacts) {
  const GraspModel& model = maps.model();
  const SampledContour& sampled = model.sampled();
  const int fingers = hand.fingers();
  if (contacts.empty()) throw std::invalid_argument("an explicit start needs at least one finger");
  StartCheck check;
  std::vector<int> set;
  for (const StartContact& c : contacts) {
    if (c.finger < 0 || c.finger >= fingers || c.finger >= kMaxPlanFingers) {
      throw std::invalid_argument("unknown finger " + std::to_string(c.finger) +
                                  " in start (the hand has fingers 0 to " +
                                  std::to_string(fingers - 1) + ")");
    }
    if (c.sample < 0 || c.sample >= sampled.size()) {
      throw std::invalid_argument("start sample " + std::to_string(c.sample) + " of finger " +
                                  std::to_string(c.finger) + " is out of range [0, " +
                                  std::to_string(sampled.size()) + ")");
    }
    if (check.state.sample[c.finger] >= 0) {
      throw std::invalid_argument("start names finger " + std::to_string(c.finger) + " twice");
    }
    check.state.sample[c.finger] = c.sample;
    set.push_back(c.sample);
  }
  const auto fail = [&](std::string reason) {
    check.reason = std::move(reason);
    return check;
  };
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const StartContact& c = contacts[i];
    const Sample& s = sampled.sample(c.sample);
    const std::string who =
        "finger " + std::to_string(c.finger) + " at sample " + std::to_string(c.sample);
    if (s.vertex) return fail(who + " is on a vertex sample");
    if (!s.admissible) return fail(who + " is not admissible (its disc would enter the object)");
    for (std::size_t j = 0; j < i; ++j) {
      const StartContact& o = contacts[j];
      if (o.sample == c.sample) {
        return fail("fingers " + std::to_string(o.finger) + " and " + std::to_string(c.finger) +
                    " both touch sample " + std::to_string(c.sample));
      }
      if (!model.DiscsClear(o.sample, c.sample)) {
        return fail("the discs of fingers " + std::to_string(o.finger) + " and " +
                    std::to_string(c.finger) + " overlap");
      }
    }
    if (!hand.Reaches(c.finger, s.centre_um, 0.0)) {
      return fail(who + " lies outside its travel region");
    }
  }
  const std::string k = std::to_string(set.size());
  if (set.size() < 2) return fail("an initial grasp needs at least 2 fingers (I_1 is empty)");
  if (set.size() > static_cast<std::size_t>(PolarCone::kMaxCuts / 3) || !maps.InI(set)) {
    return fail("the grasp " + SetText(set) + " is not in I_" + k);
  }
  return check;
}

std::optional<GraphState> DrawRandomStart(const LazyMaps& maps, const HandModel& hand,
                                          std::uint64_t seed) {
  const GraspModel& model = maps.model();
  const SampledContour& sampled = model.sampled();
  const int samples = sampled.size();
  const int fingers = hand.fingers();
  const bool named = !hand.unlimited();
  const auto valid = [&](int fa, int a, int fb, int b) {
    if (a == b || !sampled.sample(a).admissible || !sampled.sample(b).admissible ||
        !model.DiscsClear(a, b)) {
      return false;
    }
    const std::array<int, 2> set{a, b};
    return maps.InI(set) && hand.Reaches(fa, sampled.sample(a).centre_um, 0.0) &&
           hand.Reaches(fb, sampled.sample(b).centre_um, 0.0);
  };
  const auto state = [](int fa, int a, int fb, int b) {
    GraphState s;
    s.sample[fa] = a;
    s.sample[fb] = b;
    return s;
  };
  // Rejection from uniform ordered draws is uniform over (named) grasps; when grasps
  // are rare, enumerate them instead.
  std::mt19937_64 rng(seed);
  for (int attempt = 0; attempt < kRandomAttempts; ++attempt) {
    const int a = static_cast<int>(Below(rng, samples));
    const int b = static_cast<int>(Below(rng, samples));
    const int fa = named ? static_cast<int>(Below(rng, fingers)) : 0;
    const int fb = named ? static_cast<int>(Below(rng, fingers)) : 1;
    if (fa != fb && valid(fa, a, fb, b)) return state(fa, a, fb, b);
  }
  std::vector<std::array<int, 4>> all;
  for (int a = 0; a < samples; ++a) {
    for (int b = 0; b < samples; ++b) {
      for (int fa = 0; fa < (named ? fingers : 1); ++fa) {
        for (int fb = named ? fa + 1 : 1; fb < (named ? fingers : 2); ++fb) {
          if (valid(fa, a, fb, b)) all.push_back({fa, a, fb, b});
        }
      }
    }
  }
  if (all.empty()) return std::nullopt;
  const std::array<int, 4>& pick = all[Below(rng, all.size())];
  return state(pick[0], pick[1], pick[2], pick[3]);
}

}  // namespace microdex
