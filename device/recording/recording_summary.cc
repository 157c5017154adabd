#include "device/recording/recording_summary.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace microdex::device {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The angle `a` brought into (-pi, pi].
double Wrap(double a) { return a - 2 * std::numbers::pi * std::ceil((a - std::numbers::pi) / (2 * std::numbers::pi)); }

// The tracked rotation of every frame that was tracked, unwrapped from the first.
std::vector<TimedPose> Tracked(const std::vector<RecordedPose>& poses, std::int64_t t0_ns) {
  std::vector<TimedPose> out;
  const RecordedPose* previous = nullptr;
  double rotation = 0;
  Vec2 start;
  for (const RecordedPose& p : poses) {
    if (!p.tracking_ok) continue;
    if (previous == nullptr) {
      start = p.pose_stage.position_um;
    } else {
      rotation += Wrap(p.pose_stage.theta_rad - previous->pose_stage.theta_rad);
    }
    previous = &p;
    out.push_back({static_cast<double>(p.stamp_ns - t0_ns) * 1e-9, rotation * kDegPerRad,
                   p.pose_stage.position_um - start});
  }
  return out;
}

// When goal `g` reached `t_s` on its clock, daemon time: the first feedback of it at or
// after `t_s` (the follower's clock lags the wall clock under load), else its end
// (its terminal status), else its start plus `t_s`.
std::int64_t WallTimeNs(const Recording& r, const RecordedGoal& g, double t_s) {
  for (const RecordedFeedback& f : r.feedback) {
    if (f.feedback.goal_id == g.goal_id && f.feedback.t_s >= t_s) return f.t_ns;
  }
  for (const RecordedStatus& s : r.statuses) {
    if (s.goal_id == g.goal_id && s.state != "accepted" && s.state != "executing") return s.t_ns;
  }
  return g.t_ns + static_cast<std::int64_t>(t_s * 1e9);
}

// The tracked rotation at time `t_s`: the first tracked frame at or after it, else the last.
double TrackedAt(const std::vector<TimedPose>& tracked, double t_s) {
  const auto it = std::find_if(tracked.begin(), tracked.end(), [&](const TimedPose& p) { return p.time_s >= t_s; });
  return (it == tracked.end() ? tracked.back() : *it).rotation_deg;
}

}  // namespace

RecordingSummary SummariseRecording(const Recording& r) {
  RecordingSummary s;
  s.header = r.header;
  s.end = r.end;
  s.goals = static_cast<int>(r.goals.size());
  const std::int64_t t0_ns = r.goals.empty() ? r.header.t_ns : r.goals.front().t_ns;
  s.duration_s = static_cast<double>(r.end.t_ns - t0_ns) * 1e-9;
  s.trace.tracked = Tracked(r.poses, t0_ns);
  if (s.trace.tracked.empty()) throw std::invalid_argument("the recording holds no tracked frame");
  s.tracked_final_deg = s.trace.tracked.back().rotation_deg;
  s.frames = static_cast<int>(r.poses.size());
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    s.frames_lost += !r.poses[i].tracking_ok;
    if (i > 0 && r.poses[i].frame > r.poses[i - 1].frame + 1) {
      s.frames_missing += static_cast<int>(r.poses[i].frame - r.poses[i - 1].frame - 1);
    }
  }
  for (const RecordedFeedback& f : r.feedback) {
    s.max_following_error_um = std::max(s.max_following_error_um, f.feedback.max_following_error_um);
  }
  for (const RecordedGoal& g : r.goals) {
    const double offset_s = static_cast<double>(g.t_ns - t0_ns) * 1e-9;
    for (std::size_t i = 0; i < g.planned.size(); ++i) {
      const RecordedPlan& p = g.planned[i];
      s.trace.planned.push_back({offset_s + p.t_s, p.rotation_deg, {0, 0}});
      const bool step_ends = i + 1 == g.planned.size() || g.planned[i + 1].step != p.step;
      if (!step_ends) continue;
      const double end_s = static_cast<double>(WallTimeNs(r, g, p.t_s) - t0_ns) * 1e-9;
      const double tracked = TrackedAt(s.trace.tracked, end_s);
      s.steps.push_back({g.goal_id, p.step, end_s, p.rotation_deg, tracked, tracked - p.rotation_deg});
    }
  }
  return s;
}

}  // namespace microdex::device
