#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "microdex/v1/microdex.pb.h"
#include "planner/experiment/experiment_spec.h"
#include "planner/maps/full_maps.h"
#include "planner/contact/params.h"
#include "planner/search/planner.h"

namespace microdex::soak {

/// One problem of the soak's traffic with its answers computed offline, in this
/// process, by the planning library alone: what every server answer must equal.
struct SoakProblem {
  std::string name;  ///< for the report
  v1::ObjectRef object;
  ModelParams params;
  PlanRequest request;
  v1::Plan plan;  ///< the offline plan as the server sends it, `seconds` cleared
  FullMaps maps;  ///< the offline full maps (k <= kMaxFullK)
};

/// A small study with its offline Experiment JSON, "timing" left out.
struct SoakStudy {
  ExperimentSpec spec;
  nlohmann::json report;
};

/// The soak's problems: small built-in and inline objects, maps of at most a few
/// hundred samples, so that a restarted server recomputes them in seconds.
std::vector<SoakProblem> MakeSoakProblems();

/// The soak's study: one object, one amplitude, two trials, the sticky condition.
SoakStudy MakeSoakStudy();

/// `plan` as the server sends it, with its wall time cleared (the one field that
/// differs between two runs).
v1::Plan Comparable(const Plan& plan);

/// An Experiment JSON without "timing" (the one member that differs between runs).
nlohmann::json WithoutTiming(nlohmann::json report);

}  // namespace microdex::soak
