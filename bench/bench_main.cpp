// wrenchcert_bench: exact analysis vs floating-point and exact baselines on
// generated families (bench/families.cpp).  Modes:
//
//   wrenchcert_bench [google-benchmark flags]   every benchmark, GB defaults
//   wrenchcert_bench --smoke [GB flags]         facet check + one iteration
//                                               of each benchmark (<= 40 generators)
//   wrenchcert_bench --check [--canonical]      facet counts of the three hull
//                                               methods, z1 vs GLPK, one run each
//   wrenchcert_bench --results FILE [--budget S] [--only REGEX] [--quick]
//                                               calibrated runs, memory, FILE
//   wrenchcert_bench --memory-child FAMILY METHOD   (internal: one run, in a child)
//   wrenchcert_bench --profile FAMILY METHOD [N]    one warm-up run, then N runs
//                                               (default 10) measured under
//                                               valgrind --tool=callgrind
//                                               --collect-atstart=no
//
// Benchmark names are METHOD/FAMILY with METHOD one of parse, analyze, full,
// hull, glpk_z1, qhull, cddlib, and quality (analyze with the grasp and
// balance measures; not in the RESULTS.md tables).  Any facet-count disagreement is printed as
// "FACET COUNT MISMATCH" and makes the exit status 3.
#include "baselines.h"
#include "families.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/report.h"
#include "tools/seed_float_lp.h"

#include <benchmark/benchmark.h>
#include <glpk.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace wb = wrenchcert_bench;
namespace wc = wrenchcert;

namespace {

enum class Method { parse, analyze, full, hull, glpk_z1, qhull, cddlib, quality };
const std::vector<Method> kMethods{Method::parse, Method::analyze, Method::full, Method::hull,
                                   Method::glpk_z1, Method::qhull, Method::cddlib};
const char* name_of(Method m) {
  switch (m) {
    case Method::parse: return "parse";
    case Method::analyze: return "analyze";
    case Method::full: return "full";
    case Method::hull: return "hull";
    case Method::glpk_z1: return "glpk_z1";
    case Method::qhull: return "qhull";
    case Method::cddlib: return "cddlib";
    case Method::quality: return "quality";
  }
  return "?";
}

// Everything a method needs, prepared once per family outside the timings.
struct Prepared {
  wb::FamilySpec spec;
  std::string json;
  wc::Model model;
  wc::WrenchData data;
  wb::VRep vrep;
  wb::DVRep dvrep;
  wc::internal::FloatWrenchData fdata;
};

// The limits a family is parsed with: the defaults, or raised (as a user
// would with --max-contacts etc.) for the families that exceed them.
wc::InputLimits limits_of(const wb::FamilySpec& f) {
  wc::InputLimits l;
  if (f.raised_limits) {
    l.max_contacts = 1u << 16;
    l.max_generators = 1u << 17;
  }
  return l;
}

Prepared& prepared(const wb::FamilySpec& f) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[f.name];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->spec = f;
    slot->json = wb::case_json(f);
    slot->model = wc::parse_case(slot->json, f.name + ".json", limits_of(f));
    slot->data = wc::wrench_data(slot->model);
    slot->vrep = wb::v_representation(slot->data);
    slot->dvrep = wb::to_double(slot->vrep);
    slot->fdata = wc::internal::to_float(slot->model, slot->data);
  }
  return *slot;
}

// One execution of a method; returns a number that depends on the result so
// that nothing is optimised away.
long run_once(const Prepared& p, Method m) {
  switch (m) {
    case Method::parse: {
      wc::Model model = wc::parse_case(p.json, p.spec.name + ".json", limits_of(p.spec));
      return static_cast<long>(model.contacts.size());
    }
    case Method::analyze: {
      wc::Analysis a = wc::analyze(p.model);
      return static_cast<long>(a.polyhedron->facets.size());
    }
    case Method::full: {
      wc::Analysis a = wc::analyze(p.model);
      nlohmann::json cert = wc::make_certificate(p.model, a, p.json);
      return static_cast<long>(a.polyhedron->facets.size() + cert.size());
    }
    case Method::hull: {
      wc::Polyhedron P = wc::build_polyhedron(p.data);
      return static_cast<long>(P.facets.size());
    }
    case Method::glpk_z1: {
      wc::FloatLpResult r = wc::internal::float_z1(p.fdata);
      return static_cast<long>(r.status);
    }
    case Method::qhull: return wb::qhull_facets(p.dvrep).facets;
    case Method::cddlib: return wb::cdd_facets(p.vrep).facets;
    case Method::quality: {
      wc::AnalyzeOptions options;
      options.quality = true;
      wc::Analysis a = wc::analyze(p.model, options);
      return static_cast<long>(a.quality->gws_l1 ? a.quality->gws_l1->facets.size() : 0);
    }
  }
  return 0;
}

double seconds_of(const Prepared& p, Method m) {
  auto t0 = std::chrono::steady_clock::now();
  long r = run_once(p, m);
  benchmark::DoNotOptimize(r);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --- facet counts and z1 ---------------------------------------------------
struct CheckRow {
  std::string family;
  int generators = 0, points = 0, rays = 0;
  int exact = -1, qhull = -1, cdd = -1;
  std::string verdict, z1_exact, z1_glpk, note;
  bool mismatch = false;
  std::map<Method, double> first_seconds;  // one untimed run, for calibration
};

CheckRow check_family(const wb::FamilySpec& f, bool canonical, bool time_all, double cdd_skip_generators) {
  Prepared& p = prepared(f);
  CheckRow row;
  row.family = f.name;
  row.points = static_cast<int>(p.vrep.points.size());
  row.rays = static_cast<int>(p.vrep.rays.size());
  row.generators = row.points + row.rays;
  auto t0 = std::chrono::steady_clock::now();
  wc::Analysis a = wc::analyze(p.model);
  row.first_seconds[Method::analyze] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.exact = static_cast<int>(a.polyhedron->facets.size());
  row.verdict = wc::to_string(a.stability->verdict);
  const auto& z1 = a.stability->z1;
  if (z1.infinite) row.z1_exact = "inf";
  else if (z1.squared) row.z1_exact = wc::measure_decimal(z1, 7);

  t0 = std::chrono::steady_clock::now();
  wc::FloatLpResult lp = wc::internal::float_z1(p.fdata);
  row.first_seconds[Method::glpk_z1] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (lp.status == wc::FloatStatus::optimal) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.7g", lp.value);
    row.z1_glpk = buf;
    if (z1.squared && !z1.infinite) {
      double ze = z1.sign * std::sqrt(wc::to_double(*z1.squared));
      if (std::fabs(ze - lp.value) > 1e-6 * std::max(1.0, std::fabs(ze)))
        row.note += "z1 differs from GLPK by " + std::to_string(ze - lp.value) + "; ";
    }
  } else {
    row.z1_glpk = wc::to_string(lp.status);
  }

  // P = R^n (force closure): the cone is not pointed, so the sliced-cone
  // qhull baseline does not apply, and cddlib's enumeration of a whole space
  // is only run on the small ones.
  const bool whole = a.polyhedron->whole_space();
  if (whole) {
    row.note += "P = R^n (force closure): qhull baseline not applicable; ";
    if (row.generators > 128) cdd_skip_generators = 0;
  } else {
    t0 = std::chrono::steady_clock::now();
    wb::HullCount q = wb::qhull_facets(p.dvrep);
    row.first_seconds[Method::qhull] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (q.ok) row.qhull = q.facets;
    else row.note += "qhull: " + q.note + "; ";
  }

  if (row.generators <= cdd_skip_generators) {
    t0 = std::chrono::steady_clock::now();
    wb::HullCount c = canonical ? wb::cdd_facets_canonical(p.vrep) : wb::cdd_facets(p.vrep);
    row.first_seconds[Method::cddlib] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (c.ok) row.cdd = c.facets;
    else row.note += "cddlib: " + c.note + "; ";
    if (!c.note.empty() && c.ok) row.note += "cddlib: " + c.note + "; ";
  }
  if (time_all)
    for (Method m : {Method::parse, Method::full, Method::hull}) row.first_seconds[m] = seconds_of(p, m);

  // qhull rounds the input to double: on many-digit inputs its merged facet
  // count is reported, not counted as a mismatch (cddlib is the exact anchor).
  const bool float_can_merge = f.digits > 17;
  if (float_can_merge && !whole && row.qhull != row.exact)
    row.note += "qhull (double input) finds " + std::to_string(row.qhull) + " facets; ";
  row.mismatch = (!whole && !float_can_merge && row.qhull != row.exact) || (row.cdd >= 0 && row.cdd != row.exact) ||
                 (row.cdd < 0 && row.generators <= cdd_skip_generators);
  if (row.mismatch)
    std::fprintf(stderr,
                 "\n!!!!!!!!!! FACET COUNT MISMATCH on %s: wrenchcert %d, qhull %d, cddlib %d !!!!!!!!!!\n\n",
                 f.name.c_str(), row.exact, row.qhull, row.cdd);
  return row;
}

void print_check(const std::vector<CheckRow>& rows) {
  std::printf("%-22s %6s %7s %7s %7s  %-22s %-12s %-12s %s\n", "family", "gens", "exact", "qhull", "cddlib",
              "verdict", "z1 exact", "z1 GLPK", "note");
  for (const auto& r : rows)
    std::printf("%-22s %6d %7d %7d %7d  %-22s %-12s %-12s %s%s\n", r.family.c_str(), r.generators, r.exact, r.qhull,
                r.cdd, r.verdict.c_str(), r.z1_exact.c_str(), r.z1_glpk.c_str(),
                r.mismatch ? "MISMATCH " : "", r.note.c_str());
  std::fflush(stdout);
}

// --- benchmark registration ------------------------------------------------
struct Timing {
  std::vector<double> cpu_us, real_us;
  int iterations = 0;
};
std::map<std::string, Timing>& timings() {
  static std::map<std::string, Timing> t;
  return t;
}

class CapturingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      Timing& t = timings()[r.run_name.function_name];
      t.cpu_us.push_back(r.GetAdjustedCPUTime());
      t.real_us.push_back(r.GetAdjustedRealTime());
      t.iterations = static_cast<int>(r.iterations);
    }
  }
};

benchmark::internal::Benchmark* register_one(const wb::FamilySpec& f, Method m) {
  std::string name = std::string(name_of(m)) + "/" + f.name;
  return benchmark::RegisterBenchmark(name.c_str(),
                                      [f, m](benchmark::State& st) {
                                        const Prepared& p = prepared(f);
                                        for (auto _ : st) {
                                          long r = run_once(p, m);
                                          benchmark::DoNotOptimize(r);
                                        }
                                      })
      ->Unit(benchmark::kMicrosecond);
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : (v[k - 1] + v[k]) / 2;
}

std::string fmt_time(double us) {
  if (std::isnan(us)) return "—";
  char buf[64];
  if (us < 1000) std::snprintf(buf, sizeof buf, "%.3g µs", us);
  else if (us < 1e6) std::snprintf(buf, sizeof buf, "%.3g ms", us / 1e3);
  else std::snprintf(buf, sizeof buf, "%.3g s", us / 1e6);
  return buf;
}
std::string fmt_ratio(double r) {
  if (std::isnan(r)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, r < 10 ? "%.2f" : "%.0f", r);
  return buf;
}

// --- peak memory in a fresh child process ----------------------------------
long child_maxrss_kb(const std::string& family, const std::string& method) {
  std::string exe = "/proc/self/exe";
  std::vector<std::string> args{"wrenchcert_bench", "--memory-child", family, method};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof ru);
  if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return ru.ru_maxrss;
}

int memory_child(const std::string& family, const std::string& method) {
  if (family == "none") return 0;
  for (const auto& f : wb::all_families())
    if (f.name == family) {
      Prepared& p = prepared(f);
      for (Method m : kMethods)
        if (method == name_of(m)) {
          long r = run_once(p, m);
          benchmark::DoNotOptimize(r);
          return 0;
        }
    }
  return 1;
}

// Steady-state instruction counts: the warm-up run fills the process-wide
// memo tables (circle points, GLPK's environment) outside the measurement.
int profile_mode(const std::string& family, const std::string& method, int runs) {
  for (const auto& f : wb::all_families())
    if (f.name == family) {
      Prepared& p = prepared(f);
      for (Method m : kMethods)
        if (method == name_of(m)) {
          long r = run_once(p, m);
          benchmark::DoNotOptimize(r);
          auto t0 = std::chrono::steady_clock::now();
          CALLGRIND_TOGGLE_COLLECT;
          for (int i = 0; i < runs; ++i) {
            r = run_once(p, m);
            benchmark::DoNotOptimize(r);
          }
          CALLGRIND_TOGGLE_COLLECT;
          double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::printf("%s/%s: %d runs, %.1f us per run (wall)\n", name_of(m), family.c_str(), runs, 1e6 * s / runs);
          return 0;
        }
    }
  return 1;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string machine_description() {
  std::string cpu = "unknown";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  long mem_kb = 0;
  std::ifstream mi("/proc/meminfo");
  for (std::string line; std::getline(mi, line);)
    if (line.rfind("MemTotal:", 0) == 0) mem_kb = std::stol(line.substr(9));
  std::ostringstream os;
  os << "nproc " << ncpu << ", CPU \"" << cpu << "\", " << (mem_kb / 1024 / 1024) << " GiB RAM";
  return os.str();
}

const char* kEndMarker = "<!-- END OF GENERATED PART: text below this line is kept by bench/run -->";

int results_mode(const std::string& path, double budget, const std::string& only, bool quick) {
  std::regex only_re(only.empty() ? ".*" : only);
  std::vector<wb::FamilySpec> families;
  for (const auto& f : wb::all_families())
    if (std::regex_search(f.name, only_re)) families.push_back(f);

  // Peak memory first, in fresh children (nothing else running in them).
  std::map<std::string, long> rss_kb;
  long baseline_kb = child_maxrss_kb("none", "none");
  std::fprintf(stderr, "peak memory of one full exact analysis per family (child processes)...\n");
  for (const auto& f : families) rss_kb[f.name] = child_maxrss_kb(f.name, "full");

  std::fprintf(stderr, "facet check and calibration...\n");
  std::vector<CheckRow> rows;
  bool mismatch = false;
  for (const auto& f : families) {
    rows.push_back(check_family(f, false, true, 1e9));
    mismatch = mismatch || rows.back().mismatch;
  }
  print_check(rows);
  for (const auto& f : families)
    if (f.name == "spatial_12x8") rss_kb["cddlib/" + f.name] = child_maxrss_kb(f.name, "cddlib");

  // Repetitions from the first run's time: about `budget` seconds of
  // measurement per benchmark, at least 5 repetitions (3 for runs over 10 s).
  for (std::size_t i = 0; i < families.size(); ++i)
    for (Method m : kMethods) {
      double t = rows[i].first_seconds.count(m) ? rows[i].first_seconds.at(m) : 0;
      auto* b = register_one(families[i], m);
      if (t < 0.005) {
        b->MinTime(std::max(0.02, budget / 15))->Repetitions(9);
      } else {
        int reps = static_cast<int>(std::lround(budget / t));
        reps = std::clamp(reps, t > 10 ? (quick ? 1 : 3) : (quick ? 3 : 5), 15);
        b->Iterations(1)->Repetitions(reps);
      }
    }
  CapturingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  auto med = [&](Method m, const std::string& fam) {
    auto it = timings().find(std::string(name_of(m)) + "/" + fam);
    return it == timings().end() ? NAN : median(it->second.cpu_us);
  };
  auto reps_of = [&](Method m, const std::string& fam) {
    auto it = timings().find(std::string(name_of(m)) + "/" + fam);
    return it == timings().end() ? 0 : static_cast<int>(it->second.cpu_us.size());
  };

  std::ostringstream md;
  md << std::fixed << std::setprecision(1);
  md << "# wrenchcert benchmarks\n\n"
     << "Generated by `bench/run` (bench/bench_main.cpp); do not edit above the end marker.\n\n"
     << "* Machine: " << machine_description() << ". Shared with other jobs: treat ratios as more reliable than "
     << "absolute times.\n"
     << "* Libraries: GLPK " << glp_version() << ", qhull " << wb::qhull_version() << ", cddlib "
     << wb::cdd_version() << ". Build: Release (-O3 -DNDEBUG).\n"
     << "* Times are **medians of per-iteration CPU time** over the repetitions (Google Benchmark; fast cases "
     << "run many iterations per repetition, slow ones one). Repetitions per benchmark: " << (quick ? "3–15 (9 for the fast ones), 1 for runs over 10 s (--quick)" : "5–15 (9 for the fast ones), 3 for runs over 10 s") << "; the `reps` note in a cell says when fewer.\n"
     << "* Columns: `parse` = parse_case of the generated JSON; `analyze` = wrenchcert::analyze (wrench data, "
     << "exact hull, stability, internal force); **`full`** = analyze + make_certificate (the full exact "
     << "analysis); `hull` = build_polyhedron alone; `GLPK z1` = float_z1 (src/tools/seed_float_lp.h) on pre-converted data; "
     << "`qhull`, `cddlib` = facet enumeration of P from its V-representation (see below).\n"
     << "* Ratios: full/qhull, full/GLPK, cddlib/full. Peak RSS: ru_maxrss of a fresh child process that "
     << "prepares the family and runs one full analysis (a child that does nothing peaks at "
     << baseline_kb / 1024.0 << " MiB).\n\n";

  std::string group;
  for (std::size_t i = 0; i < families.size(); ++i) {
    const auto& f = families[i];
    const auto& r = rows[i];
    if (f.group != group) {
      group = f.group;
      md << "\n## " << group << "\n\n"
         << "| family | points+rays | facets exact / qhull / cddlib | verdict | parse | analyze | **full** | hull | "
            "GLPK z1 | qhull | cddlib | full/qhull | full/GLPK | cddlib/full | peak RSS |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    double full = med(Method::full, f.name), q = med(Method::qhull, f.name), g = med(Method::glpk_z1, f.name),
           c = med(Method::cddlib, f.name);
    char rss[32];
    std::snprintf(rss, sizeof rss, "%.1f MiB", rss_kb[f.name] / 1024.0);
    md << "| " << f.name << " | " << r.points << "+" << r.rays << " | " << r.exact << " / " << r.qhull << " / "
       << r.cdd << (r.mismatch ? " **MISMATCH**" : "") << " | " << r.verdict << " | "
       << fmt_time(med(Method::parse, f.name)) << " | " << fmt_time(med(Method::analyze, f.name)) << " | **"
       << fmt_time(full) << "**" << (reps_of(Method::full, f.name) < 5 ? " (" + std::to_string(reps_of(Method::full, f.name)) + " reps)" : "") << " | " << fmt_time(med(Method::hull, f.name)) << " | " << fmt_time(g) << " | "
       << fmt_time(q) << " | " << fmt_time(c) << (reps_of(Method::cddlib, f.name) < 5 ? " (" + std::to_string(reps_of(Method::cddlib, f.name)) + " reps)" : "")
       << " | " << fmt_ratio(full / q) << " | " << fmt_ratio(full / g) << " | " << fmt_ratio(c / full) << " | "
       << rss << " |\n";
  }

  // z1 cross-check.
  md << "\n## z1: exact vs GLPK\n\n| family | z1 exact (7 digits, from the exact value) | z1 GLPK | note |\n|---|---|---|---|\n";
  for (const auto& r : rows) md << "| " << r.family << " | " << r.z1_exact << " | " << r.z1_glpk << " | " << r.note << " |\n";

  // Targets.
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < families.size(); ++i)
      if (families[i].name == name) return static_cast<int>(i);
    return -1;
  };
  md << "\n## Targets\n\n";
  {
    std::string worst;
    double worst_ratio = 0;
    bool all = true;
    for (const auto& f : families)
      if (f.dimension == 3 && f.generators() <= 128 && f.shape == wb::Shape::cradle_or_bowl) {
        double r = med(Method::full, f.name) / med(Method::qhull, f.name);
        if (r > worst_ratio) { worst_ratio = r; worst = f.name; }
        all = all && r <= 2;
      }
    md << "* Full exact analysis within 2× of qhull for every spatial family up to 16×8: **"
       << (all ? "met" : "NOT met") << "** (worst full/qhull " << fmt_ratio(worst_ratio) << " at " << worst << ").\n";
  }
  if (int i = find("spatial_12x8"); i >= 0) {
    double r = med(Method::cddlib, "spatial_12x8") / med(Method::full, "spatial_12x8");
    md << "* At least 20× faster than cddlib-GMP at 12×8: **" << (r >= 20 ? "met" : "NOT met") << "** (cddlib/full "
       << fmt_ratio(r) << ").\n";
  }
  if (int i = find("planar_4"); i >= 0) {
    double t = med(Method::full, "planar_4");
    md << "* Planar 4-contact full analysis under 100 µs: **" << (t < 100 ? "met" : "NOT met") << "** ("
       << fmt_time(t) << ").\n";
  }
  {
    long worst = 0;
    for (const auto& f : families)
      if (f.contacts == 32 && f.edges == 8) worst = std::max(worst, rss_kb[f.name]);
    if (worst > 0)
      md << "* Peak memory under 256 MB at 32×8 (all 32×8 variants): **" << (worst < 256 * 1000 ? "met" : "NOT met")
         << "** (worst " << worst / 1024.0 << " MiB).\n";
  }
  // The cliff targets: common-but-hard inputs (force closure, many contacts, huge digits).
  for (auto [name, limit_us] : std::vector<std::pair<std::string, double>>{
           {"closure_64x8", 50e3}, {"closure_128x8", 150e3}, {"planar_random_256", 20e3},
           {"planar_random_1024", 100e3}, {"planar_random_40_digits1000", 2e6}})
    if (find(name) >= 0) {
      double t = med(Method::full, name);
      md << "* " << name << " full analysis within " << fmt_time(limit_us) << ": **" << (t <= limit_us ? "met" : "NOT met")
         << "** (" << fmt_time(t) << ").\n";
    }
  if (rss_kb.count("cddlib/spatial_12x8"))
    md << "* For comparison, cddlib's peak RSS at 12×8: " << rss_kb["cddlib/spatial_12x8"] / 1024.0 << " MiB.\n";
  if (mismatch) md << "\n**FACET COUNT MISMATCH in at least one family: see the tables.**\n";

  std::string old = read_file(path), tail;
  if (auto pos = old.find(kEndMarker); pos != std::string::npos) tail = old.substr(pos + std::strlen(kEndMarker));
  std::ofstream out(path);
  out << md.str() << "\n" << kEndMarker << tail;
  if (tail.empty()) out << "\n";
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return mismatch ? 3 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  auto has = [&](const std::string& flag) { return std::find(args.begin(), args.end(), flag) != args.end(); };
  auto value = [&](const std::string& flag) -> std::string {
    auto it = std::find(args.begin(), args.end(), flag);
    return it != args.end() && it + 1 != args.end() ? *(it + 1) : std::string();
  };
  try {
    if (has("--memory-child")) {
      auto it = std::find(args.begin(), args.end(), "--memory-child");
      if (args.end() - it < 3) return 2;
      return memory_child(*(it + 1), *(it + 2));
    }
    if (has("--profile")) {
      auto it = std::find(args.begin(), args.end(), "--profile");
      if (args.end() - it < 3) return 2;
      int runs = args.end() - it > 3 ? std::stoi(*(it + 3)) : 10;
      return profile_mode(*(it + 1), *(it + 2), runs);
    }
    if (has("--check")) {
      std::vector<CheckRow> rows;
      bool mismatch = false;
      std::regex only_re(value("--only").empty() ? ".*" : value("--only"));
      for (const auto& f : wb::all_families())
        if (std::regex_search(f.name, only_re)) {
          rows.push_back(check_family(f, has("--canonical"), false, 1e9));
          mismatch = mismatch || rows.back().mismatch;
          std::fprintf(stderr, "%s: analyze %.3g s, qhull %.3g s, cddlib %.3g s, glpk %.3g s\n", f.name.c_str(),
                       rows.back().first_seconds[Method::analyze], rows.back().first_seconds[Method::qhull],
                       rows.back().first_seconds[Method::cddlib], rows.back().first_seconds[Method::glpk_z1]);
        }
      print_check(rows);
      return mismatch ? 3 : 0;
    }
    if (has("--results")) {
      double budget = value("--budget").empty() ? 2.0 : std::stod(value("--budget"));
      std::vector<char*> gb_argv{argv[0]};
      int gb_argc = 1;
      benchmark::Initialize(&gb_argc, gb_argv.data());
      return results_mode(value("--results"), budget, value("--only"), has("--quick"));
    }
    const bool smoke = has("--smoke");
    // Remaining flags go to Google Benchmark.
    std::vector<char*> gb_argv{argv[0]};
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]) != "--smoke") gb_argv.push_back(argv[i]);
    int gb_argc = static_cast<int>(gb_argv.size());
    benchmark::Initialize(&gb_argc, gb_argv.data());
    bool mismatch = false;
    // Smoke: families up to 40 generators (every method stays within a few
    // seconds there); each benchmark once.
    for (const auto& f : wb::all_families()) {
      if (smoke && f.generators() > 40) continue;
      if (smoke) {
        CheckRow r = check_family(f, false, false, 1e9);
        mismatch = mismatch || r.mismatch;
      }
      for (Method m : kMethods) {
        auto* b = register_one(f, m);
        if (smoke) b->Iterations(1)->Repetitions(1);
      }
      if (!f.raised_limits) {
        auto* b = register_one(f, Method::quality);
        if (smoke) b->Iterations(1)->Repetitions(1);
      }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    if (mismatch) std::fprintf(stderr, "FACET COUNT MISMATCH (see above)\n");
    return mismatch ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wrenchcert_bench: %s\n", e.what());
    return 1;
  }
}
