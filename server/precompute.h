#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "microdex/v1/microdex.pb.h"
#include "server/map_cache.h"
#include "server/problem.h"

namespace microdex::server {

/// One map of a precompute list: an object and its parameters, as a request sends them.
struct PrecomputeJob {
  std::string object;  ///< "builtin:NAME" or an object file, as the CLI takes it
  v1::ObjectRef ref;
  v1::Params params;   ///< every parameter (the object's defaults under the job's config)
};

/// Reads a precompute list: a JSON array of {"object": "builtin:NAME" or an object
/// file path, "config": {configuration keys, optional}}, each resolved as the CLI's
/// `--object` and `--config` are, so that the maps get the keys that requests for the
/// same object and configuration look up.
/// @throws std::invalid_argument naming the file and the bad entry.
std::vector<PrecomputeJob> ReadPrecomputeList(const std::string& path);

/// Batch mode (Kubernetes Indexed Jobs, Slurm job arrays): computes through `cache`
/// (so into its store, skipping maps already there) the maps of the jobs j of `jobs`
/// with j mod `shard_count` == `shard_index`, on `threads` threads each, printing one
/// line per job to `out`: "job J OBJECT KEY TIER" or "job J OBJECT failed: WHY".
/// Returns the number of jobs that failed.
int Precompute(const std::vector<PrecomputeJob>& jobs, int shard_index, int shard_count,
               MapCache& cache, ProblemBuilder& problems, int threads, std::ostream& out);

}  // namespace microdex::server
