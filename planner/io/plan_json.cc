#include "planner/io/plan_json.h"

#include <stdexcept>
#include <string>

#include "planner/io/json_values.h"

namespace microdex {
namespace {

using internal::DescribeJson;
using internal::ReadNumber;
using internal::ReadPoint;
using nlohmann::json;

constexpr PlanStatus kStatuses[] = {PlanStatus::kFound, PlanStatus::kNoPath,
                                    PlanStatus::kInvalidStart, PlanStatus::kTimeout,
                                    PlanStatus::kCancelled};
constexpr StepAction kActions[] = {StepAction::kStart, StepAction::kRoll, StepAction::kAdd,
                                   StepAction::kRemove};

json Point(Vec2 p) { return json::array({p.x, p.y}); }

json Points(const std::vector<std::optional<Vec2>>& points) {
  json out = json::array();
  for (const std::optional<Vec2>& p : points) out.push_back(p ? Point(*p) : json(nullptr));
  return out;
}

const json& At(const json& object, const std::string& where, const std::string& key) {
  if (!object.is_object()) {
    throw std::invalid_argument(where + " must be an object, got " + DescribeJson(object));
  }
  const auto it = object.find(key);
  if (it == object.end()) throw std::invalid_argument(where + " lacks \"" + key + "\"");
  return *it;
}

long long ReadInteger(const std::string& key, const json& value) {
  if (!value.is_number_integer()) {
    throw std::invalid_argument(key + " must be an integer, got " + DescribeJson(value));
  }
  return value.get<long long>();
}

std::string ReadString(const std::string& key, const json& value) {
  if (!value.is_string()) {
    throw std::invalid_argument(key + " must be a string, got " + DescribeJson(value));
  }
  return value.get<std::string>();
}

const json& ReadArray(const std::string& key, const json& value) {
  if (!value.is_array()) {
    throw std::invalid_argument(key + " must be an array, got " + DescribeJson(value));
  }
  return value;
}

template <typename Enum, std::size_t N>
Enum ReadName(const std::string& key, const json& value, const Enum (&all)[N]) {
  const std::string name = ReadString(key, value);
  for (Enum e : all) {
    if (ToString(e) == name) return e;
  }
  throw std::invalid_argument(key + " has an unknown value \"" + name + "\"");
}

std::vector<std::optional<Vec2>> ReadPoints(const std::string& key, const json& value) {
  std::vector<std::optional<Vec2>> points;
  for (const json& p : ReadArray(key, value)) {
    points.push_back(p.is_null() ? std::nullopt : std::optional<Vec2>(ReadPoint(key, p)));
  }
  return points;
}

PlanStep ReadStep(const std::string& where, const json& in) {
  const auto at = [&](const std::string& key) -> const json& { return At(in, where, key); };
  const auto name = [&](const std::string& key) { return where + "." + key; };
  PlanStep step;
  step.action = ReadName(name("action"), at("action"), kActions);
  step.finger =
      at("finger").is_null() ? -1 : static_cast<int>(ReadInteger(name("finger"), at("finger")));
  step.rotation_index = static_cast<int>(ReadInteger(name("rotation_index"), at("rotation_index")));
  step.rotation_deg = ReadNumber(name("rotation_deg"), at("rotation_deg"));
  const json& contacts = ReadArray(name("contacts"), at("contacts"));
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string cw = name("contacts") + "[" + std::to_string(i) + "]";
    PlanContact c;
    c.finger = static_cast<int>(ReadInteger(cw + ".finger", At(contacts[i], cw, "finger")));
    c.sample = static_cast<int>(ReadInteger(cw + ".sample", At(contacts[i], cw, "sample")));
    c.s_um = ReadNumber(cw + ".s_um", At(contacts[i], cw, "s_um"));
    step.contacts.push_back(c);
  }
  step.fingers_object_um = ReadPoints(name("fingers_object_um"), at("fingers_object_um"));
  step.fingers_world_um = ReadPoints(name("fingers_world_um"), at("fingers_world_um"));
  for (const json& p : ReadArray(name("path_world_um"), at("path_world_um"))) {
    step.path_world_um.push_back(ReadPoint(name("path_world_um"), p));
  }
  step.cost_um = ReadNumber(name("cost_um"), at("cost_um"));
  return step;
}

}  // namespace

json PlanToJson(const Plan& plan) {
  json out = {
      {"status", ToString(plan.status)},
      {"cost_um", plan.cost_um},
      {"goal_index", plan.goal_index},
      {"rotation_step_deg", plan.rotation_step_deg},
      {"rotation_deg_requested", plan.rotation_deg_requested},
      {"rotation_deg_reached", plan.rotation_deg_reached},
      {"samples", plan.samples},
      {"step_um", plan.step_um},
      {"roll_steps", plan.roll_steps},
      {"add_steps", plan.add_steps},
      {"readd_steps", plan.readd_steps},
      {"remove_steps", plan.remove_steps},
      {"gaiting_steps", plan.gaiting_steps},
      {"min_margin", plan.min_margin},
      {"max_contact_drift_um", plan.max_contact_drift_um},
      {"expansions", plan.expansions},
      {"seconds", plan.seconds},
  };
  if (!plan.stop_reason.empty()) out["stop_reason"] = plan.stop_reason;
  if (!plan.reason.empty()) out["reason"] = plan.reason;
  json steps = json::array();
  for (const PlanStep& step : plan.steps) {
    json contacts = json::array();
    for (const PlanContact& c : step.contacts) {
      contacts.push_back({{"finger", c.finger}, {"sample", c.sample}, {"s_um", c.s_um}});
    }
    json path = json::array();
    for (Vec2 p : step.path_world_um) path.push_back(Point(p));
    steps.push_back({
        {"action", ToString(step.action)},
        {"finger", step.finger < 0 ? json(nullptr) : json(step.finger)},
        {"rotation_index", step.rotation_index},
        {"rotation_deg", step.rotation_deg},
        {"contacts", std::move(contacts)},
        {"fingers_object_um", Points(step.fingers_object_um)},
        {"fingers_world_um", Points(step.fingers_world_um)},
        {"path_world_um", std::move(path)},
        {"cost_um", step.cost_um},
    });
  }
  out["steps"] = std::move(steps);
  return out;
}

Plan PlanFromJson(const json& in) {
  const std::string where = "plan";
  const auto at = [&](const std::string& key) -> const json& { return At(in, where, key); };
  const auto integer = [&](const std::string& key) { return ReadInteger(key, at(key)); };
  const auto number = [&](const std::string& key) { return ReadNumber(key, at(key)); };
  Plan plan;
  plan.status = ReadName("status", at("status"), kStatuses);
  plan.cost_um = number("cost_um");
  plan.goal_index = static_cast<int>(integer("goal_index"));
  plan.rotation_step_deg = number("rotation_step_deg");
  plan.rotation_deg_requested = number("rotation_deg_requested");
  plan.rotation_deg_reached = number("rotation_deg_reached");
  plan.samples = static_cast<int>(integer("samples"));
  plan.step_um = number("step_um");
  plan.roll_steps = static_cast<int>(integer("roll_steps"));
  plan.add_steps = static_cast<int>(integer("add_steps"));
  plan.readd_steps = static_cast<int>(integer("readd_steps"));
  plan.remove_steps = static_cast<int>(integer("remove_steps"));
  plan.gaiting_steps = static_cast<int>(integer("gaiting_steps"));
  plan.min_margin = number("min_margin");
  plan.max_contact_drift_um = number("max_contact_drift_um");
  const json& expansions = at("expansions");
  if (!expansions.is_number_unsigned()) {
    throw std::invalid_argument("expansions must be a non-negative integer, got " +
                                DescribeJson(expansions));
  }
  plan.expansions = expansions.get<std::uint64_t>();
  plan.seconds = number("seconds");
  if (in.contains("stop_reason")) plan.stop_reason = ReadString("stop_reason", in["stop_reason"]);
  if (in.contains("reason")) plan.reason = ReadString("reason", in["reason"]);
  const json& steps = ReadArray("steps", at("steps"));
  for (std::size_t i = 0; i < steps.size(); ++i) {
    plan.steps.push_back(ReadStep("steps[" + std::to_string(i) + "]", steps[i]));
  }
  return plan;
}

Plan ParsePlanJson(std::string_view text) {
  return PlanFromJson(internal::ParseJson(text, "plan JSON"));
}

}  // namespace microdex
