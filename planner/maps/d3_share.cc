#include "planner/maps/d3_share.h"

#include <array>
#include <stdexcept>
#include <string>

#include "planner/maps/combinatorics.h"

namespace microdex {

double D3Share::fraction() const {
  return compatible == 0 ? 0.0 : static_cast<double>(removable) / static_cast<double>(compatible);
}

D3ShareTable ComputeD3Share(const FullMaps& maps) {
  if (maps.max_k < 3) {
    throw std::invalid_argument("the share of D_3 among M_2 needs maps up to k = 3, got max_k = " +
                                std::to_string(maps.max_k));
  }
  const int s = maps.samples;
  D3ShareTable table;
  table.per_sample.resize(s);
  // Sets {a < b < c} in colex order: rank = C(c, 3) + C(b, 2) + a.
  for (int c = 2; c < s; ++c) {
    const std::uint64_t base_c = Binomial(c, 3);
    for (int b = 1; b < c; ++b) {
      const std::uint64_t base = base_c + Binomial(b, 2);
      for (int a = 0; a < b; ++a) {
        const std::uint64_t rank = base + a;
        if (!maps.M[3].Get(rank)) continue;
        // Member `position` removed leaves the pair `rest`.
        const std::array<int, 3> members = {a, b, c};
        const std::array<std::uint64_t, 3> rest = {Binomial(c, 2) + b, Binomial(c, 2) + a,
                                                   Binomial(b, 2) + a};
        for (int position = 0; position < 3; ++position) {
          if (!maps.M[2].Get(rest[position])) continue;
          D3Share& share = table.per_sample[members[position]];
          ++share.compatible;
          if (maps.D[3].Get(rank * 3 + position)) ++share.removable;
        }
      }
    }
  }
  for (const D3Share& share : table.per_sample) {
    table.total.compatible += share.compatible;
    table.total.removable += share.removable;
  }
  return table;
}

int DefaultD3RemovedSample(const D3ShareTable& table, const SampledContour& sampled) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(table.per_sample.size()); ++i) {
    if (table.per_sample[i].removable > 0 &&
        (best < 0 || table.per_sample[i].removable > table.per_sample[best].removable)) {
      best = i;
    }
  }
  if (best >= 0) return best;
  const int s = sampled.size();
  for (int k = 0; k < s; ++k) {
    const int i = (s / 4 + k) % s;
    if (sampled.sample(i).admissible) return i;
  }
  return -1;
}

}  // namespace microdex
