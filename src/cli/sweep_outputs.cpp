#include "cli/sweep_outputs.h"

#include "core/printable.h"
#include "wrenchcert/error.h"

namespace wrenchcert::cli {

void SweepOutputs::add_to(internal::OutputPlan& plan) {
  if (files && out.empty()) throw UsageError("--out", "an empty prefix (it would write .json and .csv)");
  if (files) {
    plan.add_output("--out", out + ".json");
    plan.add_output("--out", out + ".csv");
  }
  if (!map.empty()) {
    map_format = picture_format_for_path(map);
    plan.add_output("--map", map);
  }
  if (!zmap.empty()) {
    zmap_format = picture_format_for_path(zmap);
    plan.add_output("--zmap", zmap);
  }
}

void SweepOutputs::write(const SweepResult& r) const {
  // Everything is computed before anything is written.
  std::string json_text = sweep_to_json(r, digits).dump(2) + "\n";
  if (!files && !map_format && !zmap_format) {
    internal::write_stdout(json_text);
    return;
  }
  std::string csv = files ? sweep_to_csv(r, digits) : std::string();
  std::string map_bytes = map_format ? draw_verdict_map(r, *map_format) : std::string();
  std::string zmap_bytes = zmap_format ? draw_z_map(r, *zmap_format) : std::string();
  std::string wrote;
  auto put = [&](const std::string& path, const std::string& bytes) {
    internal::write_file_atomic(path, bytes);
    wrote += (wrote.empty() ? "" : ", ") + internal::printable(path);
  };
  if (files) {
    put(out + ".json", json_text);
    put(out + ".csv", csv);
  }
  if (map_format) put(map, map_bytes);
  if (zmap_format) put(zmap, zmap_bytes);
  internal::write_stdout("sweep: " + std::to_string(r.grid.size()) + " grid points, " + std::to_string(r.boundaries.size()) +
                         " boundary intervals, " + std::to_string(r.analyses) + " analyses; wrote " + wrote + "\n");
}

}  // namespace wrenchcert::cli
