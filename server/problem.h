#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "microdex/v1/microdex.pb.h"
#include "planner/contact/grasp_model.h"
#include "planner/geometry/contour.h"
#include "planner/geometry/sampling.h"
#include "planner/maps/lazy_maps.h"
#include "planner/search/hand_model.h"
#include "server/disk_store.h"
#include "server/map_cache.h"
#include "server/server_config.h"

namespace microdex::server {

/// A request over one of the server's limits (RESOURCE_EXHAUSTED).
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A request naming an object id that the server does not know (NOT_FOUND).
class NotFoundError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One object under one full set of parameters, validated and ready to plan: its
/// sampling, contact model, hand and map key. Shared by every request that names the
/// same object and parameters, together with the lazily evaluated maps over its full
/// maps, so that sets evaluated by one request are cached for the next.
class Problem {
 public:
  /// `sampled` samples `outline` (the object as given) or, for a placed problem, the
  /// outline turned by its placement; the hand is the outline's either way (a preset's
  /// bases follow from the object as given, as on the device).
  Problem(std::string object_name, std::string object_id, ModelParams params, const Contour& outline,
          std::shared_ptr<const SampledContour> sampled, std::string map_key, int max_k);

  const std::string& object_name() const { return object_name_; }
  const std::string& object_id() const { return object_id_; }
  const ModelParams& params() const { return params_; }
  const SampledContour& sampled() const { return *sampled_; }
  const std::shared_ptr<const GraspModel>& model() const { return model_; }
  const HandModel& hand() const { return hand_; }
  const std::string& map_key() const { return map_key_; }
  int max_k() const { return max_k_; }
  /// ObjectWarnings of the object under its parameters, worked out once.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The lazy maps over `full` (the full maps of `map_key`), made once per `full`.
  std::shared_ptr<const LazyMaps> Lazy(std::shared_ptr<const FullMaps> full) const;

 private:
  std::string object_name_;
  std::string object_id_;
  ModelParams params_;
  std::shared_ptr<const SampledContour> sampled_;
  std::shared_ptr<const GraspModel> model_;
  HandModel hand_;
  std::string map_key_;
  int max_k_;
  std::vector<std::string> warnings_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const FullMaps> lazy_full_;
  mutable std::shared_ptr<const LazyMaps> lazy_;
};

/// The computation of the full maps of `problem` (up to its max_k, on `threads`
/// threads) that the map cache runs on a miss.
MapCache::ComputeFn MapsComputation(const Problem& problem, int threads);

/// Turns the object and parameters of a request into a `Problem`: resolves built-in,
/// inline and registered objects, applies the parameters over the object's defaults
/// as the configuration file would (same defaults, same error messages), checks the
/// server's limits, and keeps the most recent problems. Thread-safe.
class ProblemBuilder {
 public:
  /// `disk` (may be null) persists registered objects across restarts.
  ProblemBuilder(ServerLimits limits, std::shared_ptr<const DiskStore> disk);

  /// The problem of `object` under `params`.
  /// @throws std::invalid_argument for malformed input, naming the value;
  /// LimitError over a limit; NotFoundError for an unknown object id.
  /// With `placed_rotation_deg` (not 0) the problem of the object as placed turned by it:
  /// its plans start from the outline turned by that much (an execution's, from the
  /// rotation the device measured); its object id and hand stay the outline's.
  std::shared_ptr<const Problem> Build(const v1::ObjectRef& object, const v1::Params& params,
                                       double placed_rotation_deg = 0);

  /// Validates and keeps `shape`; returns its contour, whose `ObjectId` names it.
  /// @throws std::invalid_argument or LimitError as Build does; LimitError when a new
  /// object would pass the limits of registered objects or of their points.
  std::shared_ptr<const Contour> Register(const ObjectShape& shape);

  /// Validates the built-in objects once, so that the first requests are fast.
  void PreloadBuiltins();

  /// Forgets the kept problems (after the cache is evicted).
  void Clear();

 private:
  struct Resolved {
    std::shared_ptr<const Contour> contour;
    std::string id;
    ModelParams defaults;
  };
  Resolved Resolve(const v1::ObjectRef& object);
  std::shared_ptr<const Contour> MakeContour(const ObjectShape& shape) const;

  const ServerLimits limits_;
  const std::shared_ptr<const DiskStore> disk_;
  std::mutex mutex_;
  std::unordered_map<std::string, Resolved> builtins_;
  std::unordered_map<std::string, std::shared_ptr<const Contour>> registered_;
  std::uint64_t registered_points_ = 0;  // of the contours in registered_
  std::list<std::string> lru_;  // problem keys, most recent first
  std::unordered_map<std::string,
                     std::pair<std::shared_ptr<const Problem>, std::list<std::string>::iterator>>
      problems_;
};

}  // namespace microdex::server
