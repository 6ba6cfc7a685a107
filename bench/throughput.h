// The throughput family: many small spatial grasps analysed one after the
// other through the library API in one process (one thread), reported as
// cases per second per core (CPU time of the calling thread).
#pragma once

#include "wrenchcert/analyze.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wrenchcert_bench {

/// What the verdict-first and the hull route must agree on, exactly: the
/// stability verdict, z1 (sign, infinity, exact square) and the
/// internal-force verdict.
struct RouteOutcome {
  wrenchcert::Verdict verdict = wrenchcert::Verdict::infeasible;
  int z1_sign = 0;
  bool z1_infinite = false;
  std::optional<wrenchcert::Rational> z1_squared;
  wrenchcert::InternalForceVerdict internal_force = wrenchcert::InternalForceVerdict::never;
  bool operator==(const RouteOutcome& o) const {
    return verdict == o.verdict && z1_sign == o.z1_sign && z1_infinite == o.z1_infinite &&
           z1_squared == o.z1_squared && internal_force == o.internal_force;
  }
};
RouteOutcome route_outcome(const wrenchcert::Analysis& a);

struct ThroughputRoute {
  double cpu_seconds = 0;   ///< thread CPU time of the whole loop (the cases that finished)
  double wall_seconds = 0;
  double per_second() const { return cpu_seconds > 0 ? cases / cpu_seconds : 0; }
  int cases = 0;            ///< cases that finished
  /// Cases stopped by the watchdog (no result within the stall limit): they
  /// are named in RESULTS.md and left out of the rate, never silently.
  std::vector<int> stalled;
};

struct ThroughputResult {
  int contacts = 0;
  int cases = 0;
  /// Every case parsed from its JSON text inside the timed loop, then:
  ThroughputRoute verdict_first;  ///< analyze with measures verdict,z1,internal_force (no hull)
  ThroughputRoute analyze;        ///< analyze, every measure (exact hull)
  ThroughputRoute full;           ///< analyze + make_certificate (with its self-check), under a watchdog
  std::map<std::string, int> verdicts;            ///< stability verdict -> cases
  std::map<std::string, int> internal_force;      ///< internal-force verdict -> cases
  /// Empty when every case got the same stability verdict, z1 (exact) and
  /// internal-force verdict on the verdict-first and the hull route.
  std::string disagreement;
};

/// Generate `count` grasps with `contacts` contacts (families.h
/// throughput_cases, seed fixed per contact count) and run the three routes.
/// The full route runs in a forked child that reports after every case; a
/// case that reports nothing for `stall_seconds` is killed with its child,
/// recorded in `full.stalled`, and the loop goes on in a new child.
ThroughputResult run_throughput(int contacts, int count, double stall_seconds = 20);

}  // namespace wrenchcert_bench
