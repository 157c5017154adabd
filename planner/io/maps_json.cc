#include "planner/io/maps_json.h"

#include <string>

#include "planner/io/config_file.h"
#include "planner/maps/combinatorics.h"

namespace microdex {
namespace {

// {"k": value(k)} for k = first .. max_k.
template <typename Fn>
nlohmann::json PerK(int first, int max_k, Fn value) {
  nlohmann::json out = nlohmann::json::object();
  for (int k = first; k <= max_k; ++k) out[std::to_string(k)] = value(k);
  return out;
}

nlohmann::json ShareToJson(const D3Share& share) {
  return {{"compatible", share.compatible},
          {"removable", share.removable},
          {"fraction", share.fraction()}};
}

// docs/model.md section 5, reported sizes: D_k from k = 2; fractions over C(S, k).
void AddStats(const MapsStats& stats, int samples, int max_k, int removed_sample,
              double removed_s_um, nlohmann::json& out) {
  const MapSizes& sizes = stats.sizes;
  const auto fraction = [samples](std::uint64_t count, int k) {
    const std::uint64_t sets = Binomial(samples, k);
    return sets == 0 ? 0.0 : static_cast<double>(count) / static_cast<double>(sets);
  };
  out["M"] = PerK(1, max_k, [&](int k) { return sizes.M[k]; });
  out["D"] = PerK(2, max_k, [&](int k) { return sizes.D[k]; });
  out["I"] = PerK(1, max_k, [&](int k) { return sizes.I[k]; });
  out["fractions"] = {
      {"M", PerK(1, max_k, [&](int k) { return fraction(sizes.M[k], k); })},
      {"D", PerK(2, max_k, [&](int k) { return fraction(sizes.D[k], k); })},
      {"I", PerK(1, max_k, [&](int k) { return fraction(sizes.I[k], k); })}};
  out["seconds"] = stats.seconds;
  nlohmann::json share = {{"all", ShareToJson(stats.total_share)}};
  if (removed_sample >= 0) {
    share["removed_sample"] = removed_sample;
    share["removed_s_um"] = removed_s_um;
    share["slice"] = ShareToJson(stats.slice_share);
  }
  out["d3_share"] = share;
}

}  // namespace

nlohmann::json MapsToJson(const MapsReport& report) {
  nlohmann::json out = {{"object", report.object},
                        {"object_name", report.object_name},
                        {"params", ParamsToJson(report.params)},
                        {"samples", report.samples},
                        {"step_um", report.step_um},
                        {"admissible_samples", report.admissible_samples},
                        {"vertex_samples", report.vertex_samples}};
  AddStats(report.maps, report.samples, report.max_k, report.d3_removed_sample,
           report.d3_removed_s_um, out);
  if (report.non_sticky) {
    nlohmann::json non_sticky;
    AddStats(*report.non_sticky, report.samples, report.max_k, report.d3_removed_sample,
             report.d3_removed_s_um, non_sticky);
    out["non_sticky"] = non_sticky;
  }
  if (!report.images.empty()) {
    nlohmann::json images = nlohmann::json::object();
    for (const auto& [kind, path] : report.images) images[kind] = path;
    out["images"] = images;
  }
  return out;
}

}  // namespace microdex
