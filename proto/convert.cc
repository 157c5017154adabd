#include "proto/convert.h"

#include <stdexcept>
#include <string>

namespace microdex {
namespace {

using nlohmann::json;

v1::Point PointToProto(Vec2 p) {
  v1::Point message;
  message.set_x_um(p.x);
  message.set_y_um(p.y);
  return message;
}

Vec2 PointFromProto(const v1::Point& message) { return {message.x_um(), message.y_um()}; }

json PointJson(const v1::Point& p) { return json::array({p.x_um(), p.y_um()}); }

json WrenchJson(const v1::Wrench& w) {
  return json::array({w.fx_un(), w.fy_un(), w.torque_un_um()});
}

v1::Wrench WrenchToProto(const Vec3& w) {
  v1::Wrench message;
  message.set_fx_un(w.x);
  message.set_fy_un(w.y);
  message.set_torque_un_um(w.z);
  return message;
}

json HandJson(const v1::Hand& hand) {
  if (hand.has_custom()) {
    json bases = json::array();
    for (const v1::FingerBase& base : hand.custom().bases()) {
      bases.push_back({{"home_um", PointJson(base.home_um())},
                       {"region_min_um", PointJson(base.region_min_um())},
                       {"region_max_um", PointJson(base.region_max_um())}});
    }
    return {{"bases", bases}};
  }
  return hand.preset();
}

void FingerPositionsToProto(const std::vector<std::optional<Vec2>>& positions,
                            google::protobuf::RepeatedPtrField<v1::FingerPosition>* out) {
  for (const std::optional<Vec2>& p : positions) {
    v1::FingerPosition* position = out->Add();
    if (p) *position->mutable_centre_um() = PointToProto(*p);
  }
}

std::vector<std::optional<Vec2>> FingerPositionsFromProto(
    const google::protobuf::RepeatedPtrField<v1::FingerPosition>& positions) {
  std::vector<std::optional<Vec2>> out;
  out.reserve(positions.size());
  for (const v1::FingerPosition& p : positions) {
    out.push_back(p.has_centre_um() ? std::optional<Vec2>(PointFromProto(p.centre_um()))
                                    : std::nullopt);
  }
  return out;
}

v1::PlanStatus StatusToProto(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound: return v1::PLAN_STATUS_FOUND;
    case PlanStatus::kNoPath: return v1::PLAN_STATUS_NO_PATH;
    case PlanStatus::kInvalidStart: return v1::PLAN_STATUS_INVALID_START;
    case PlanStatus::kTimeout: return v1::PLAN_STATUS_TIMEOUT;
    case PlanStatus::kCancelled: return v1::PLAN_STATUS_CANCELLED;
  }
  return v1::PLAN_STATUS_UNSPECIFIED;
}

PlanStatus StatusFromProto(v1::PlanStatus status) {
  switch (status) {
    case v1::PLAN_STATUS_FOUND: return PlanStatus::kFound;
    case v1::PLAN_STATUS_NO_PATH: return PlanStatus::kNoPath;
    case v1::PLAN_STATUS_INVALID_START: return PlanStatus::kInvalidStart;
    case v1::PLAN_STATUS_TIMEOUT: return PlanStatus::kTimeout;
    case v1::PLAN_STATUS_CANCELLED: return PlanStatus::kCancelled;
    default: break;
  }
  throw std::invalid_argument("plan status must be specified, got " + std::to_string(status));
}

v1::StepAction ActionToProto(StepAction action) {
  switch (action) {
    case StepAction::kStart: return v1::STEP_ACTION_START;
    case StepAction::kRoll: return v1::STEP_ACTION_ROLL;
    case StepAction::kAdd: return v1::STEP_ACTION_ADD;
    case StepAction::kRemove: return v1::STEP_ACTION_REMOVE;
  }
  return v1::STEP_ACTION_UNSPECIFIED;
}

StepAction ActionFromProto(v1::StepAction action) {
  switch (action) {
    case v1::STEP_ACTION_START: return StepAction::kStart;
    case v1::STEP_ACTION_ROLL: return StepAction::kRoll;
    case v1::STEP_ACTION_ADD: return StepAction::kAdd;
    case v1::STEP_ACTION_REMOVE: return StepAction::kRemove;
    default: break;
  }
  throw std::invalid_argument("step action must be specified, got " + std::to_string(action));
}

}  // namespace

StartSpec StartFromProto(const v1::StartSpec& message) {
  StartSpec start;
  switch (message.mode()) {
    case v1::START_MODE_BEST: start.mode = StartMode::kBest; break;
    case v1::START_MODE_RANDOM: start.mode = StartMode::kRandom; break;
    case v1::START_MODE_EXPLICIT: start.mode = StartMode::kExplicit; break;
    default:
      throw std::invalid_argument("start mode must be best, random or explicit, got " +
                                  std::to_string(message.mode()));
  }
  start.seed = message.seed();
  for (const v1::GraspContact& c : message.contacts()) {
    start.contacts.push_back({c.finger(), c.sample()});
  }
  return start;
}

v1::StartSpec StartToProto(const StartSpec& start) {
  v1::StartSpec message;
  message.set_mode(start.mode == StartMode::kBest     ? v1::START_MODE_BEST
                   : start.mode == StartMode::kRandom ? v1::START_MODE_RANDOM
                                                      : v1::START_MODE_EXPLICIT);
  message.set_seed(start.seed);
  for (const StartContact& c : start.contacts) {
    v1::GraspContact* contact = message.add_contacts();
    contact->set_finger(c.finger);
    contact->set_sample(c.sample);
  }
  return message;
}

ObjectShape ShapeFromProto(const v1::ObjectShape& message) {
  ObjectShape shape;
  shape.name = message.name();
  switch (message.kind()) {
    case v1::CONTOUR_KIND_POLYGON: shape.kind = ContourKind::kPolygon; break;
    case v1::CONTOUR_KIND_CURVE: shape.kind = ContourKind::kCurve; break;
    default:
      throw std::invalid_argument("object kind must be polygon or curve, got " +
                                  std::to_string(message.kind()));
  }
  shape.points_um.reserve(message.points_um_size());
  for (const v1::Point& p : message.points_um()) shape.points_um.push_back(PointFromProto(p));
  return shape;
}

v1::ObjectShape ShapeToProto(const ObjectShape& shape) {
  v1::ObjectShape message;
  message.set_name(shape.name);
  message.set_kind(shape.kind == ContourKind::kPolygon ? v1::CONTOUR_KIND_POLYGON
                                                       : v1::CONTOUR_KIND_CURVE);
  for (Vec2 p : shape.points_um) *message.add_points_um() = PointToProto(p);
  return message;
}

json ParamsToConfigJson(const v1::Params& m) {
  json config = json::object();
  if (m.has_fingers()) config["fingers"] = m.fingers();
  if (m.has_radius_um()) config["radius_um"] = m.radius_um();
  if (m.has_mu()) config["mu"] = m.mu();
  if (m.has_pull_off_un()) config["pull_off_uN"] = m.pull_off_un();
  if (m.adhesion() == v1::ADHESION_NOMINAL) config["adhesion"] = "nominal";
  if (m.adhesion() == v1::ADHESION_WORST_CASE) config["adhesion"] = "worst_case";
  if (!v1::Adhesion_IsValid(m.adhesion())) {
    throw std::invalid_argument("adhesion must be ADHESION_NOMINAL (1) or ADHESION_WORST_CASE (2), got " +
                                std::to_string(m.adhesion()));
  }
  if (m.has_step_um()) config["step_um"] = m.step_um();
  if (m.has_gap_um()) config["gap_um"] = m.gap_um();
  if (m.has_corner_deg()) config["corner_deg"] = m.corner_deg();
  if (m.has_corner_clearance_um()) config["corner_clearance_um"] = m.corner_clearance_um();
  if (m.has_min_margin()) config["min_margin"] = m.min_margin();
  if (m.has_w_ext()) config["w_ext"] = WrenchJson(m.w_ext());
  if (m.has_w_sub()) config["w_sub"] = WrenchJson(m.w_sub());
  if (m.has_cost_add_um()) config["cost_add_um"] = m.cost_add_um();
  if (m.has_cost_readd_um()) config["cost_readd_um"] = m.cost_readd_um();
  if (m.has_cost_remove_um()) config["cost_remove_um"] = m.cost_remove_um();
  if (m.has_hand()) config["hand"] = HandJson(m.hand());
  if (m.has_object_position_um()) config["object_position_um"] = PointJson(m.object_position_um());
  return config;
}

v1::FingerBase FingerBaseToProto(const FingerBase& base) {
  v1::FingerBase message;
  *message.mutable_home_um() = PointToProto(base.home_um);
  *message.mutable_region_min_um() = PointToProto(base.region_min_um);
  *message.mutable_region_max_um() = PointToProto(base.region_max_um);
  return message;
}

v1::Params ParamsToProto(const ModelParams& p) {
  v1::Params m;
  m.set_fingers(p.fingers);
  m.set_radius_um(p.radius_um);
  m.set_mu(p.mu);
  m.set_pull_off_un(p.pull_off_uN);
  m.set_adhesion(p.adhesion == AdhesionMode::kNominal ? v1::ADHESION_NOMINAL
                                                      : v1::ADHESION_WORST_CASE);
  m.set_step_um(p.step_um);
  m.set_gap_um(p.gap_um);
  m.set_corner_deg(p.corner_deg);
  m.set_corner_clearance_um(p.corner_clearance_um);
  m.set_min_margin(p.min_margin);
  *m.mutable_w_ext() = WrenchToProto(p.w_ext);
  *m.mutable_w_sub() = WrenchToProto(p.w_sub);
  m.set_cost_add_um(p.cost_add_um);
  m.set_cost_readd_um(p.cost_readd_um);
  m.set_cost_remove_um(p.cost_remove_um);
  if (p.hand.preset == "custom") {
    for (const FingerBase& base : p.hand.bases) {
      *m.mutable_hand()->mutable_custom()->add_bases() = FingerBaseToProto(base);
    }
  } else {
    m.mutable_hand()->set_preset(p.hand.preset);
  }
  *m.mutable_object_position_um() = PointToProto(p.object_position_um);
  return m;
}

v1::Plan PlanToProto(const Plan& plan) {
  v1::Plan m;
  m.set_status(StatusToProto(plan.status));
  m.set_stop_reason(plan.stop_reason);
  m.set_reason(plan.reason);
  m.set_cost_um(plan.cost_um);
  m.set_goal_index(plan.goal_index);
  m.set_rotation_step_deg(plan.rotation_step_deg);
  m.set_rotation_deg_requested(plan.rotation_deg_requested);
  m.set_rotation_deg_reached(plan.rotation_deg_reached);
  m.set_samples(plan.samples);
  m.set_step_um(plan.step_um);
  m.set_roll_steps(plan.roll_steps);
  m.set_add_steps(plan.add_steps);
  m.set_readd_steps(plan.readd_steps);
  m.set_remove_steps(plan.remove_steps);
  m.set_gaiting_steps(plan.gaiting_steps);
  m.set_min_margin(plan.min_margin);
  m.set_max_contact_drift_um(plan.max_contact_drift_um);
  m.set_expansions(plan.expansions);
  m.set_seconds(plan.seconds);
  for (const PlanStep& step : plan.steps) {
    v1::PlanStep* s = m.add_steps();
    s->set_action(ActionToProto(step.action));
    s->set_finger(step.finger);
    s->set_rotation_index(step.rotation_index);
    s->set_rotation_deg(step.rotation_deg);
    for (const PlanContact& c : step.contacts) {
      v1::PlanContact* contact = s->add_contacts();
      contact->set_finger(c.finger);
      contact->set_sample(c.sample);
      contact->set_s_um(c.s_um);
    }
    FingerPositionsToProto(step.fingers_object_um, s->mutable_fingers_object_um());
    FingerPositionsToProto(step.fingers_world_um, s->mutable_fingers_world_um());
    for (Vec2 p : step.path_world_um) *s->add_path_world_um() = PointToProto(p);
    s->set_cost_um(step.cost_um);
  }
  return m;
}

Plan PlanFromProto(const v1::Plan& m) {
  Plan plan;
  plan.status = StatusFromProto(m.status());
  plan.stop_reason = m.stop_reason();
  plan.reason = m.reason();
  plan.cost_um = m.cost_um();
  plan.goal_index = m.goal_index();
  plan.rotation_step_deg = m.rotation_step_deg();
  plan.rotation_deg_requested = m.rotation_deg_requested();
  plan.rotation_deg_reached = m.rotation_deg_reached();
  plan.samples = m.samples();
  plan.step_um = m.step_um();
  plan.roll_steps = m.roll_steps();
  plan.add_steps = m.add_steps();
  plan.readd_steps = m.readd_steps();
  plan.remove_steps = m.remove_steps();
  plan.gaiting_steps = m.gaiting_steps();
  plan.min_margin = m.min_margin();
  plan.max_contact_drift_um = m.max_contact_drift_um();
  plan.expansions = m.expansions();
  plan.seconds = m.seconds();
  plan.steps.reserve(m.steps_size());
  for (const v1::PlanStep& s : m.steps()) {
    PlanStep step;
    step.action = ActionFromProto(s.action());
    step.finger = s.finger();
    step.rotation_index = s.rotation_index();
    step.rotation_deg = s.rotation_deg();
    for (const v1::PlanContact& c : s.contacts()) {
      step.contacts.push_back({c.finger(), c.sample(), c.s_um()});
    }
    step.fingers_object_um = FingerPositionsFromProto(s.fingers_object_um());
    step.fingers_world_um = FingerPositionsFromProto(s.fingers_world_um());
    for (const v1::Point& p : s.path_world_um()) step.path_world_um.push_back(PointFromProto(p));
    step.cost_um = s.cost_um();
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace microdex
