#include "device/core/stage_settle.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace microdex::device {

void MoveAndSettle(StageDriver& driver, std::span<const Vec2> targets_um, double step_s,
                   int max_steps) {
  std::vector<FingerTarget> setpoints;
  for (const Vec2& t : targets_um) setpoints.push_back({t, false});
  driver.Command(setpoints);
  std::vector<Vec2> previous = driver.Read();
  for (int i = 0; i < max_steps; ++i) {
    driver.Update(step_s);
    const std::vector<Vec2> now = driver.Read();
    double moved = 0;
    for (size_t f = 0; f < now.size(); ++f) moved = std::max(moved, Norm(now[f] - previous[f]));
    if (moved == 0 && i > 0) return;
    previous = now;
  }
  throw std::runtime_error("the stage did not settle after " + std::to_string(max_steps) +
                           " steps");
}

}  // namespace microdex::device
