#pragma once

#include <cstdint>
#include <vector>

#include "planner/geometry/sampling.h"
#include "planner/maps/full_maps.h"

namespace microdex {

/// The share of D_3 among M_2 (the paper's section V.C.1, Fig. 11 vs 12): over the
/// pairs {a, b} in M_2 and third samples i with {a, b, i} in M_3 ("compatible"), how
/// many have ({a, b, i}, i) in D_3 ("removable").
struct D3Share {
  std::uint64_t compatible = 0;
  std::uint64_t removable = 0;
  /// removable / compatible, 0 when nothing is compatible.
  double fraction() const;
};

/// The share of D_3 among M_2 per removed sample i and over all i.
struct D3ShareTable {
  std::vector<D3Share> per_sample;
  D3Share total;
};

/// Counts `D3ShareTable` over the sets of M_3.
/// @throws std::invalid_argument when `maps` lacks M_3.
D3ShareTable ComputeD3Share(const FullMaps& maps);

/// The removed sample that a D_3 slice shows by default: the sample with the most
/// removable pairs in `table` (ties: the lowest index); when D_3 is empty, the first
/// admissible sample from a quarter of the perimeter on; -1 when no sample is
/// admissible.
int DefaultD3RemovedSample(const D3ShareTable& table, const SampledContour& sampled);

}  // namespace microdex
