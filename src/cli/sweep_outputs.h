// The outputs of a finished sweep, shared by `sweep` and `merge` so that a
// merged sweep writes exactly what one `sweep` run writes
// (docs/sweep.md#outputs): PREFIX.json and PREFIX.csv with --out, the
// pictures with --map / --zmap, else the JSON on standard output.
#pragma once

#include "core/io.h"
#include "wrenchcert/draw.h"
#include "wrenchcert/sweep.h"

#include <optional>
#include <string>

namespace wrenchcert::cli {

struct SweepOutputs {
  std::string out, map, zmap;
  bool files = false;  ///< --out given
  int digits = 17;
  std::optional<PictureFormat> map_format, zmap_format;

  /// Register the outputs (UsageError for an empty prefix or a picture name
  /// not ending in .svg / .png); call before plan.validate().
  void add_to(internal::OutputPlan& plan);
  /// Format everything, then write it; the summary line as `sweep` prints it.
  void write(const SweepResult& r) const;
};

}  // namespace wrenchcert::cli
