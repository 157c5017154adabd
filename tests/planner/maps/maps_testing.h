#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "planner/contact/grasp_model.h"
#include "planner/maps/full_maps.h"

namespace microdex::test {

/// A disk of `radius_um` as a dense closed curve of `points` points.
inline ObjectShape DiskShape(double radius_um, int points) {
  ObjectShape shape{.name = "test_disk", .kind = ContourKind::kCurve, .points_um = {}};
  for (int i = 0; i < points; ++i) {
    shape.points_um.push_back(Rotate({radius_um, 0}, 2 * std::numbers::pi * i / points));
  }
  return shape;
}

/// Calls `f(set)` for every strictly increasing k-set of {0 .. samples-1}, k <= 3.
template <typename F>
void ForEachSortedSet(int samples, int k, F&& f) {
  std::vector<int> set(k);
  if (k == 1) {
    for (set[0] = 0; set[0] < samples; ++set[0]) f(set);
  } else if (k == 2) {
    for (set[1] = 1; set[1] < samples; ++set[1]) {
      for (set[0] = 0; set[0] < set[1]; ++set[0]) f(set);
    }
  } else {
    for (set[2] = 2; set[2] < samples; ++set[2]) {
      for (set[1] = 1; set[1] < set[2]; ++set[1]) {
        for (set[0] = 0; set[0] < set[1]; ++set[0]) f(set);
      }
    }
  }
}

/// Expects `maps` to equal GraspModel's InM, InD (every member) and InI on every set
/// of every k <= maps.max_k, reporting at most a few mismatches of each kind.
inline void ExpectMapsEqualModel(const FullMaps& maps, const GraspModel& model) {
  ASSERT_EQ(maps.samples, model.samples());
  for (int k = 1; k <= maps.max_k; ++k) {
    int m_wrong = 0, d_wrong = 0, i_wrong = 0;
    ForEachSortedSet(model.samples(), k, [&](const std::vector<int>& set) {
      if (maps.InM(set) != model.InM(set) && ++m_wrong <= 3) {
        ADD_FAILURE() << "M_" << k << " differs on " << testing::PrintToString(set);
      }
      if (maps.InI(set) != model.InI(set) && ++i_wrong <= 3) {
        ADD_FAILURE() << "I_" << k << " differs on " << testing::PrintToString(set);
      }
      for (int removed = 0; removed < k; ++removed) {
        if (maps.InD(set, removed) != model.InD(set, removed) && ++d_wrong <= 3) {
          ADD_FAILURE() << "D_" << k << " differs on " << testing::PrintToString(set)
                        << " removing member " << removed;
        }
      }
    });
    EXPECT_EQ(m_wrong, 0) << "k = " << k;
    EXPECT_EQ(d_wrong, 0) << "k = " << k;
    EXPECT_EQ(i_wrong, 0) << "k = " << k;
  }
}

}  // namespace microdex::test
