#include "server/problem.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/io/object_file.h"
#include "planner/maps/map_sizes.h"
#include "planner/io/object_warnings.h"
#include "proto/convert.h"
#include "server/map_key.h"
#include "server/sha256.h"

namespace microdex::server {
namespace {

// Problems kept for repeated requests.
constexpr size_t kMaxProblems = 256;

// Contour::Make with no limits of its own: the server checks its limits itself, so
// that a request over one gets RESOURCE_EXHAUSTED rather than INVALID_ARGUMENT.
ContourLimits Unlimited() {
  ContourLimits limits;
  limits.max_points = std::numeric_limits<int>::max();
  limits.max_perimeter_um = std::numeric_limits<double>::infinity();
  limits.max_samples = std::numeric_limits<int>::max();
  return limits;
}

// `contour` turned by `rotation_deg` about its origin (its centroid): the object as
// placed, whose plans start there. `contour` itself when 0.
Contour PlacedContour(const Contour& contour, double rotation_deg) {
  if (rotation_deg == 0) return contour;
  ObjectShape shape{contour.name(), contour.kind(), {}};
  for (const Vec2 p : contour.points()) shape.points_um.push_back(Rotate(p, rotation_deg * std::numbers::pi / 180.0));
  return Contour::Make(shape, Unlimited());
}

}  // namespace

Problem::Problem(std::string object_name, std::string object_id, ModelParams params, const Contour& outline,
                 std::shared_ptr<const SampledContour> sampled, std::string map_key, int max_k)
    : object_name_(std::move(object_name)),
      object_id_(std::move(object_id)),
      params_(std::move(params)),
      sampled_(std::move(sampled)),
      model_(std::make_shared<const GraspModel>(sampled_, params_)),
      hand_(params_.hand, params_.fingers, outline, params_.radius_um,
            params_.object_position_um),
      map_key_(std::move(map_key)),
      max_k_(max_k),
      warnings_(ObjectWarnings(object_name_, sampled_->contour(), params_)) {}

std::shared_ptr<const LazyMaps> Problem::Lazy(std::shared_ptr<const FullMaps> full) const {
  std::lock_guard lock(mutex_);
  if (lazy_ == nullptr || lazy_full_ != full) {
    lazy_ = std::make_shared<const LazyMaps>(model_, full);
    lazy_full_ = std::move(full);
  }
  return lazy_;
}

MapCache::ComputeFn MapsComputation(const Problem& problem, int threads) {
  return [model = problem.model(), max_k = problem.max_k(), threads](
             const StopCondition& stop, const ProgressFn& report, FullMaps& out) {
    return ComputeFullMaps(*model, max_k, threads, stop, report, out);
  };
}

ProblemBuilder::ProblemBuilder(ServerLimits limits, std::shared_ptr<const DiskStore> disk)
    : limits_(limits), disk_(std::move(disk)) {}

std::shared_ptr<const Contour> ProblemBuilder::MakeContour(const ObjectShape& shape) const {
  if (static_cast<long long>(shape.points_um.size()) > limits_.max_points) {
    throw LimitError("the object has " + std::to_string(shape.points_um.size()) +
                     " points, more than the server's limit of " +
                     std::to_string(limits_.max_points));
  }
  auto contour = std::make_shared<const Contour>(Contour::Make(shape, Unlimited()));
  if (contour->perimeter_um() > limits_.max_perimeter_um) {
    throw LimitError("the object's perimeter is " + fmt::format("{:g}", contour->perimeter_um()) +
                     " um, more than the server's limit of " +
                     fmt::format("{:g}", limits_.max_perimeter_um) + " um");
  }
  return contour;
}

ProblemBuilder::Resolved ProblemBuilder::Resolve(const v1::ObjectRef& object) {
  switch (object.ref_case()) {
    case v1::ObjectRef::kBuiltin: {
      {
        std::lock_guard lock(mutex_);
        if (auto it = builtins_.find(object.builtin()); it != builtins_.end()) return it->second;
      }
      Resolved resolved;
      resolved.contour = MakeContour(BuiltinObject(object.builtin()));
      resolved.id = ObjectId(*resolved.contour);
      resolved.defaults = BuiltinScenarioParams(object.builtin());
      std::lock_guard lock(mutex_);
      builtins_.emplace(object.builtin(), resolved);
      return resolved;
    }
    case v1::ObjectRef::kShape: {
      Resolved resolved;
      resolved.contour = MakeContour(ShapeFromProto(object.shape()));
      resolved.id = ObjectId(*resolved.contour);
      return resolved;
    }
    case v1::ObjectRef::kObjectId: {
      const std::string& id = object.object_id();
      {
        std::lock_guard lock(mutex_);
        if (auto it = registered_.find(id); it != registered_.end()) {
          return {it->second, id, ModelParams{}};
        }
      }
      const std::optional<std::string> json =
          disk_ != nullptr ? disk_->LoadObject(id) : std::nullopt;
      if (!json) {
        throw NotFoundError("unknown object_id '" + id + "' (register the object first)");
      }
      const std::shared_ptr<const Contour> contour = Register(ParseObjectJson(*json));
      if (ObjectId(*contour) != id) {
        throw NotFoundError("the stored object '" + id + "' does not match its id");
      }
      return {contour, id, ModelParams{}};
    }
    case v1::ObjectRef::REF_NOT_SET: break;
  }
  throw std::invalid_argument("the request names no object (builtin, shape or object_id)");
}

std::shared_ptr<const Contour> ProblemBuilder::Register(const ObjectShape& shape) {
  std::shared_ptr<const Contour> contour = MakeContour(shape);
  const std::string id = ObjectId(*contour);
  bool added = false;
  {
    std::lock_guard lock(mutex_);
    if (registered_.count(id) == 0) {
      const std::uint64_t points = contour->points().size();
      if (static_cast<std::int64_t>(registered_.size()) >= limits_.max_registered_objects ||
          registered_points_ + points > static_cast<std::uint64_t>(limits_.max_registered_points)) {
        throw LimitError("the server holds " + std::to_string(registered_.size()) + " registered objects of " +
                         std::to_string(registered_points_) + " points, its limit is " +
                         std::to_string(limits_.max_registered_objects) + " objects of " +
                         std::to_string(limits_.max_registered_points) + " points");
      }
      registered_points_ += points;
      added = registered_.emplace(id, contour).second;
    }
  }
  if (added && disk_ != nullptr) disk_->StoreObject(id, ObjectToJson(shape));
  return contour;
}

std::shared_ptr<const Problem> ProblemBuilder::Build(const v1::ObjectRef& object,
                                                     const v1::Params& message, double placed_rotation_deg) {
  const Resolved resolved = Resolve(object);
  const ModelParams params = ApplyConfigJson(ParamsToConfigJson(message).dump(), resolved.defaults);
  if (!std::isfinite(placed_rotation_deg)) {
    throw std::invalid_argument("the placed rotation must be finite, got " + fmt::format("{:g}", placed_rotation_deg));
  }
  const std::string key = Sha256Hex(resolved.id + "\n" + ParamsToJson(params).dump() +
                                    (placed_rotation_deg == 0 ? "" : fmt::format("\nplaced {:a}", placed_rotation_deg)));
  {
    std::lock_guard lock(mutex_);
    if (auto it = problems_.find(key); it != problems_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.second);
      return it->second.first;
    }
  }
  const Contour contour = PlacedContour(*resolved.contour, placed_rotation_deg);
  const double samples = std::max(3.0, std::round(contour.perimeter_um() / params.step_um));
  if (samples > limits_.max_samples) {
    throw LimitError("step_um " + fmt::format("{:g}", params.step_um) + " gives " +
                     fmt::format("{:.0f}", samples) + " samples, more than the server's limit of " +
                     std::to_string(limits_.max_samples));
  }
  ContourLimits sample_limits = Unlimited();
  sample_limits.max_samples = limits_.max_samples;
  auto sampled = std::make_shared<const SampledContour>(contour, params, sample_limits);
  const std::string name = object.has_builtin() ? object.builtin()
                           : contour.name().empty() ? "object"
                                                    : contour.name();
  auto problem = std::make_shared<const Problem>(name, resolved.id, params, *resolved.contour, sampled,
                                                 MapKey(contour, params, kMaxFullK), kMaxFullK);
  const std::uint64_t bytes = FullMapsBytes(*problem->model(), kMaxFullK);
  if (bytes > limits_.max_map_bytes) {
    throw LimitError("step_um " + fmt::format("{:g}", params.step_um) + " gives " +
                     std::to_string(sampled->size()) + " samples, whose full maps need " +
                     fmt::format("{:.0f}", static_cast<double>(bytes) / (1 << 20)) +
                     " MiB, more than the server's limit of " +
                     fmt::format("{:.0f}", static_cast<double>(limits_.max_map_bytes) / (1 << 20)) +
                     " MiB");
  }
  std::lock_guard lock(mutex_);
  if (auto it = problems_.find(key); it != problems_.end()) return it->second.first;
  lru_.push_front(key);
  problems_.emplace(key, std::make_pair(problem, lru_.begin()));
  if (problems_.size() > kMaxProblems) {
    problems_.erase(lru_.back());
    lru_.pop_back();
  }
  return problem;
}

void ProblemBuilder::PreloadBuiltins() {
  for (const std::string& name : BuiltinObjectNames()) {
    v1::ObjectRef object;
    object.set_builtin(name);
    Resolve(object);
  }
}

void ProblemBuilder::Clear() {
  std::lock_guard lock(mutex_);
  problems_.clear();
  lru_.clear();
}

}  // namespace microdex::server
