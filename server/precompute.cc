#include "server/precompute.h"

#include <future>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "planner/io/builtin_objects.h"
#include "planner/io/config_file.h"
#include "planner/io/json_values.h"
#include "planner/io/object_file.h"
#include "proto/convert.h"

namespace microdex::server {

std::vector<PrecomputeJob> ReadPrecomputeList(const std::string& path) {
  const nlohmann::json list = internal::ReadJsonFile(path, "precompute list");
  if (!list.is_array()) {
    throw std::invalid_argument("precompute list '" + path + "' must be a JSON array");
  }
  std::vector<PrecomputeJob> jobs;
  for (size_t j = 0; j < list.size(); ++j) {
    const nlohmann::json& entry = list[j];
    const std::string where = "entry " + std::to_string(j) + " of precompute list '" + path + "'";
    if (!entry.is_object() || !entry.contains("object") || !entry.at("object").is_string()) {
      throw std::invalid_argument(where + " needs \"object\": \"builtin:NAME\" or a file");
    }
    PrecomputeJob job;
    job.object = entry.at("object").get<std::string>();
    try {
      if (job.object.starts_with(kBuiltinPrefix)) {
        job.ref.set_builtin(job.object.substr(kBuiltinPrefix.size()));
      } else {
        *job.ref.mutable_shape() = ShapeToProto(ReadObjectFile(job.object));
      }
      const std::string config = entry.contains("config") ? entry.at("config").dump() : "{}";
      job.params = ParamsToProto(ApplyConfigJson(config, DefaultParamsFor(job.object)));
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

int Precompute(const std::vector<PrecomputeJob>& jobs, int shard_index, int shard_count,
               MapCache& cache, ProblemBuilder& problems, int threads, std::ostream& out) {
  int failed = 0;
  for (size_t j = static_cast<size_t>(shard_index); j < jobs.size(); j += shard_count) {
    const PrecomputeJob& job = jobs[j];
    out << "job " << j << " " << job.object << " ";
    try {
      const std::shared_ptr<const Problem> problem = problems.Build(job.ref, job.params);
      std::promise<MapOutcome> promise;
      std::future<MapOutcome> outcome = promise.get_future();
      // Get computes on this thread and writes the store before it returns.
      const std::uint64_t write_errors = cache.stats().disk_write_errors;
      cache.Get(MapCache::MakeTicket(problem->map_key(), nullptr,
                                     [&promise](MapOutcome o) { promise.set_value(std::move(o)); }),
                {problem->object_name(), problem->sampled().size()},
                MapsComputation(*problem, threads));
      const MapOutcome result = outcome.get();
      if (result.maps == nullptr) throw std::runtime_error(result.error);
      if (cache.stats().disk_write_errors != write_errors) {
        throw std::runtime_error("computed, but the store could not keep the maps");
      }
      out << problem->map_key() << " " << ToString(result.source) << "\n";
    } catch (const std::exception& e) {
      out << "failed: " << e.what() << "\n";
      ++failed;
    }
    out.flush();
  }
  return failed;
}

}  // namespace microdex::server
