// wrenchcert_bench: exact analysis vs floating-point and exact baselines on
// generated families (bench/families.cpp).  Modes:
//
//   wrenchcert_bench [google-benchmark flags]   every benchmark, GB defaults
//   wrenchcert_bench --smoke [GB flags]         facet check + one iteration
//                                               of each benchmark (<= 40 generators,
//                                               not the heavy families), a row
//                                               stopped by --max-facets
//   wrenchcert_bench --check [--canonical]      facet counts of the five hull
//                                               methods, z1 vs GLPK, one run each
//   wrenchcert_bench --results FILE [--budget S] [--only REGEX] [--quick]
//                    [--anchor-timeout S] [--throughput N]
//                                               calibrated runs, memory, the
//                                               throughput family (N cases per
//                                               contact count, default 5000), FILE
//   wrenchcert_bench --memory-child FAMILY METHOD   (internal: one run, in a child)
//   wrenchcert_bench --profile-throughput CONTACTS ROUTE N   the same for N throughput
//                                               cases (ROUTE verdict_first, analyze, full)
//   wrenchcert_bench --profile FAMILY METHOD [N]    one warm-up run, then N runs
//                                               (default 10) measured under
//                                               valgrind --tool=callgrind
//                                               --collect-atstart=no
//
// Benchmark names are METHOD/FAMILY with METHOD one of parse, analyze, full,
// verdict_first (analyze with measures verdict,z1,internal_force: no hull),
// hull, glpk_z1, qhull, cddlib, lrs, normaliz, and quality (analyze with the
// grasp and balance measures; not in the RESULTS.md tables).  A family that
// a limit refuses (an InputError naming a --max-* option) is a row too: its
// methods measure the time until the refusal, which is what the user waits.  Any facet-count
// disagreement among wrenchcert, qhull, cddlib, lrs and Normaliz is printed
// as "FACET COUNT MISMATCH" and makes the exit status 3; --results then stops
// before any timing (RESULTS.md is not rewritten).  The same holds for a
// throughput case whose verdict-first and hull routes disagree.
#include "baselines.h"
#include "families.h"
#include "throughput.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/measures.h"
#include "wrenchcert/report.h"
#include "tools/seed_float_lp.h"

#include <benchmark/benchmark.h>
#include <glpk.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#ifdef WRENCHCERT_WITH_MIMALLOC
#include <mimalloc.h>
#endif
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include <cstdlib>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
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
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace wb = wrenchcert_bench;
namespace wc = wrenchcert;

namespace {

enum class Method { parse, analyze, full, verdict_first, hull, glpk_z1, qhull, cddlib, lrs, normaliz, quality };
const std::vector<Method> kMethods{Method::parse,   Method::analyze, Method::full,   Method::verdict_first,
                                   Method::hull,    Method::glpk_z1, Method::qhull,  Method::cddlib,
                                   Method::lrs,     Method::normaliz};
// The exact facet enumerations (anchors): run first in a child process with
// a time limit, since one of them can take minutes on the larger families.
const std::vector<Method> kAnchors{Method::cddlib, Method::lrs, Method::normaliz};
bool is_anchor(Method m) { return std::find(kAnchors.begin(), kAnchors.end(), m) != kAnchors.end(); }
const char* name_of(Method m) {
  switch (m) {
    case Method::parse: return "parse";
    case Method::analyze: return "analyze";
    case Method::full: return "full";
    case Method::verdict_first: return "verdict_first";
    case Method::hull: return "hull";
    case Method::glpk_z1: return "glpk_z1";
    case Method::qhull: return "qhull";
    case Method::cddlib: return "cddlib";
    case Method::lrs: return "lrs";
    case Method::normaliz: return "normaliz";
    case Method::quality: return "quality";
  }
  return "?";
}

// Everything a method needs, prepared once per family outside the timings.
struct Prepared {
  wb::FamilySpec spec;
  std::string json;
  /// parse_case refused the text (a limit, e.g. --max-number-work): only
  /// `parse` runs (its time is the time to the refusal); the rest is empty.
  bool refused_at_parse = false;
  std::string parse_refusal;  ///< InputError::expected() of that refusal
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
  if (f.max_facets > 0) l.max_facets = f.max_facets;
  if (f.max_contacts > 0) l.max_contacts = f.max_contacts;
  return l;
}

// The verdict-first route's options (measures.h): no hull, no z.
wc::AnalyzeOptions verdict_first_options(const wb::FamilySpec& f) {
  wc::AnalyzeOptions o = wc::analyze_options(limits_of(f));
  o.measures = wc::parse_measures("verdict,z1,internal_force");
  return o;
}

// A limit's refusal as the tables show it: the option it names (the first
// "--max-..." in the message; written generically, so that a new limit needs
// no change here) and the message's first 60 characters (UTF-8 safe).
struct Refusal {
  std::string option, text;
};
Refusal refusal_of(const std::string& message) {
  Refusal r;
  static const std::regex option_re("--max-[a-z]+(-[a-z]+)*");
  std::smatch m;
  if (std::regex_search(message, m, option_re)) r.option = m.str();
  std::size_t cut = std::min<std::size_t>(message.size(), 60);
  while (cut > 0 && cut < message.size() && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;
  r.text = message.substr(0, cut) + (cut < message.size() ? "…" : "");
  return r;
}

// The analysis options that go with those limits (--max-generators).
wc::AnalyzeOptions options_of(const wb::FamilySpec& f) { return wc::analyze_options(limits_of(f)); }

Prepared& prepared(const wb::FamilySpec& f) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[f.name];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->spec = f;
    slot->json = wb::case_json(f);
    try {
      slot->model = wc::parse_case(slot->json, f.name + ".json", limits_of(f));
    } catch (const wc::InputError& e) {
      slot->refused_at_parse = true;
      slot->parse_refusal = e.expected();
      return *slot;
    }
    slot->data = wc::wrench_data(slot->model);
    slot->vrep = wb::v_representation(slot->data);
    slot->dvrep = wb::to_double(slot->vrep);
    slot->fdata = wc::internal::to_float(slot->model, slot->data);
  }
  return *slot;
}

// One execution of a method; returns a number that depends on the result so
// that nothing is optimised away.
long run_method(const Prepared& p, Method m) {
  switch (m) {
    case Method::parse: {
      wc::Model model = wc::parse_case(p.json, p.spec.name + ".json", limits_of(p.spec));
      return static_cast<long>(model.contacts.size());
    }
    case Method::analyze: {
      wc::Analysis a = wc::analyze(p.model, options_of(p.spec));
      return static_cast<long>(a.polyhedron->facets.size());
    }
    case Method::full: {
      wc::Analysis a = wc::analyze(p.model, options_of(p.spec));
      nlohmann::json cert = wc::make_certificate(p.model, a, p.json);
      return static_cast<long>(a.polyhedron->facets.size() + cert.size());
    }
    case Method::verdict_first: {
      wc::Analysis a = wc::analyze(p.model, verdict_first_options(p.spec));
      return static_cast<long>(a.stability ? a.stability->verdict : wc::Verdict::infeasible) +
             static_cast<long>(a.internal_force.verdict);
    }
    case Method::hull: {
      wc::Polyhedron P = wc::build_polyhedron(p.data, options_of(p.spec).hull);
      return static_cast<long>(P.facets.size());
    }
    case Method::glpk_z1: {
      wc::FloatLpResult r = wc::internal::float_z1(p.fdata);
      return static_cast<long>(r.status);
    }
    case Method::qhull: return wb::qhull_facets(p.dvrep).facets;
    case Method::cddlib: return wb::cdd_facets(p.vrep).facets;
    case Method::lrs: return wb::lrs_facets(p.vrep).facets;
    case Method::normaliz: return wb::normaliz_facets(p.vrep).facets;
    case Method::quality: {
      wc::AnalyzeOptions options = options_of(p.spec);
      options.quality = true;
      wc::Analysis a = wc::analyze(p.model, options);
      return static_cast<long>(a.quality->gws_l1 ? a.quality->gws_l1->facets.size() : 0);
    }
  }
  return 0;
}

// A refusal by a limit ends the run like a result does (the time until it
// is the user's wait); check_family records it, so the tables show it.
long run_once(const Prepared& p, Method m) {
  if (p.refused_at_parse && m != Method::parse) return 0;  // nothing was read
  try {
    return run_method(p, m);
  } catch (const wc::InputError&) {
    return -1;
  }
}

// CPU time of the calling thread: what Google Benchmark's medians report, so
// that a first run can stand as a measurement (results_mode).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double seconds_of(const Prepared& p, Method m) {
  const double c0 = thread_cpu_seconds();
  long r = run_once(p, m);
  benchmark::DoNotOptimize(r);
  return thread_cpu_seconds() - c0;
}

// --- exact anchors in a child process ------------------------------------

wb::HullCount anchor_count(const Prepared& p, Method m, bool canonical) {
  switch (m) {
    case Method::cddlib: return canonical ? wb::cdd_facets_canonical(p.vrep) : wb::cdd_facets(p.vrep);
    case Method::lrs: return wb::lrs_facets(p.vrep);
    case Method::normaliz: return wb::normaliz_facets(p.vrep);
    default: return {};
  }
}

struct AnchorRun {
  bool ran = false;        ///< finished within the time limit
  wb::HullCount count;
  double cpu_seconds = 0;  ///< CPU time of the child's run
  std::string note;
};

// One run of an anchor in a forked child (it only computes and writes its
// count and CPU time to a pipe); killed after `timeout` seconds.
AnchorRun run_anchor(const Prepared& p, Method m, bool canonical, double timeout) {
  AnchorRun out;
  int fd[2];
  if (pipe(fd) != 0) {
    out.note = "pipe failed";
    return out;
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    out.note = "fork failed";
    return out;
  }
  if (pid == 0) {
    close(fd[0]);
    const double c0 = thread_cpu_seconds();
    wb::HullCount c = anchor_count(p, m, canonical);
    const double t = thread_cpu_seconds() - c0;
    char buf[1024];
    int len = std::snprintf(buf, sizeof buf, "%d %d %d %.9f %s", c.ok ? 1 : 0, c.facets, c.raw_facets, t,
                            c.note.substr(0, 900).c_str());
    ssize_t w = write(fd[1], buf, static_cast<std::size_t>(std::max(len, 0)));
    (void)w;
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  const auto t0 = std::chrono::steady_clock::now();
  bool timed_out = false;
  for (;;) {
    double left = timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fd[0], POLLIN, 0};
    int r = poll(&pfd, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1);
    if (r <= 0) continue;
    char buf[1024];
    ssize_t n = read(fd[0], buf, sizeof buf);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (timed_out) {
    out.note = std::string(name_of(m)) + ": not finished within " + std::to_string(static_cast<int>(timeout)) + " s";
    return out;
  }
  int ok = 0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%d %d %d %lf %n", &ok, &out.count.facets, &out.count.raw_facets, &out.cpu_seconds,
                  &consumed) < 4) {
    out.note = std::string(name_of(m)) + ": child failed (status " + std::to_string(status) + ")";
    return out;
  }
  out.ran = true;
  out.count.ok = ok == 1;
  out.count.note = text.substr(static_cast<std::size_t>(consumed));
  return out;
}

// --- facet counts and z1 ---------------------------------------------------
struct CheckRow {
  std::string family;
  int generators = 0, points = 0, rays = 0;
  int exact = -1, qhull = -1;
  std::map<Method, int> anchor;  ///< facet count per anchor that ran (-1: failed)
  std::string verdict, z1_exact, z1_glpk, note;
  /// The option that stopped the exact hull route (or the reading), e.g.
  /// "--max-facets"; empty when it finished.  `refused` says it stopped.
  bool refused = false;
  std::string stopped;
  bool glpk_optimal = false;  ///< GLPK answered (optimal, infeasible, unbounded); a failure's time is no comparison
  bool mismatch = false;
  std::map<Method, double> first_seconds;  // one untimed run (thread CPU seconds), for calibration
};

// Anchors are skipped on a family when, in the same group, they already
// failed to finish on a family with at most as many generators.
struct AnchorLimits {
  double timeout = 40;
  std::map<std::pair<std::string, Method>, int> skip_from;  ///< (group, anchor) -> generators
};

std::string z1_text(const wc::Analysis& a) {
  if (!a.stability) return "";
  const auto& z1 = a.stability->z1;
  if (z1.infinite) return "inf";
  return z1.squared ? wc::measure_decimal(z1, 7) : "";
}

// The facets of the cyclic polytope C(c, d) (Gale's evenness condition):
// 2 C(c - m - 1, m) for d = 2m + 1, C(c - m, m) + C(c - m - 1, m - 1) for
// d = 2m; the cone over it (the cyclic matrix's P) has as many.
long cyclic_facets(long c, long d) {
  auto binom = [](long n, long k) {
    long r = 1;
    for (long i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
  };
  const long m = d / 2;
  return d % 2 ? 2 * binom(c - m - 1, m) : binom(c - m, m) + binom(c - m - 1, m - 1);
}

CheckRow check_family(const wb::FamilySpec& f, bool canonical, bool time_all, AnchorLimits& limits) {
  Prepared& p = prepared(f);
  CheckRow row;
  row.family = f.name;
  row.generators = f.generators();
  auto refuse = [&row](const std::string& where, const std::string& message) {
    Refusal r = refusal_of(message);
    row.refused = true;
    row.stopped = r.option;
    row.note += where + " stopped by a limit: \"" + r.text + "\"; ";
  };
  if (p.refused_at_parse) {
    refuse("reading", p.parse_refusal);
    row.first_seconds[Method::parse] = seconds_of(p, Method::parse);  // the time to the refusal
    return row;
  }
  row.points = static_cast<int>(p.vrep.points.size());
  row.rays = static_cast<int>(p.vrep.rays.size());
  row.generators = row.points + row.rays;

  // The hull route; a refusal is a result (its time is the time to it).
  std::optional<wc::Analysis> a;
  double c0 = thread_cpu_seconds();
  try {
    a = wc::analyze(p.model, options_of(f));
  } catch (const wc::InputError& e) {
    refuse("the exact hull route", e.expected());
  }
  row.first_seconds[Method::analyze] = thread_cpu_seconds() - c0;

  // The verdict-first route must agree with it exactly (verdict, z1,
  // internal-force verdict); where the hull stops it is the only answer.
  std::optional<wc::Analysis> vf;
  c0 = thread_cpu_seconds();
  try {
    vf = wc::analyze(p.model, verdict_first_options(f));
  } catch (const wc::InputError& e) {
    Refusal r = refusal_of(e.expected());
    row.note += "verdict-first route stopped by a limit: \"" + r.text + "\"; ";
  }
  row.first_seconds[Method::verdict_first] = thread_cpu_seconds() - c0;
  const bool route_mismatch = a && vf && !(wb::route_outcome(*a) == wb::route_outcome(*vf));
  if (route_mismatch) {
    row.note += "ROUTE DISAGREEMENT (verdict-first vs hull route); ";
    std::fprintf(stderr, "\n!!!!!!!!!! ROUTE DISAGREEMENT on %s: verdict-first %s / %s, hull route %s / %s (or z1) !!!!!!!!!!\n\n",
                 f.name.c_str(), wc::to_string(wb::route_outcome(*vf).verdict),
                 wc::to_string(wb::route_outcome(*vf).internal_force), wc::to_string(wb::route_outcome(*a).verdict),
                 wc::to_string(wb::route_outcome(*a).internal_force));
  }
  const wc::Analysis* answer = a ? &*a : vf ? &*vf : nullptr;
  if (a) row.exact = static_cast<int>(a->polyhedron->facets.size());
  if (answer && answer->stability)
    row.verdict = std::string(wc::to_string(answer->stability->verdict)) + (a ? "" : " (verdict-first)");
  if (answer) row.z1_exact = z1_text(*answer);

  c0 = thread_cpu_seconds();
  wc::FloatLpResult lp = wc::internal::float_z1(p.fdata);
  row.first_seconds[Method::glpk_z1] = thread_cpu_seconds() - c0;
  row.glpk_optimal = lp.status != wc::FloatStatus::failed;
  if (lp.status == wc::FloatStatus::optimal) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.7g", lp.value);
    row.z1_glpk = buf;
    const auto* z1 = answer && answer->stability ? &answer->stability->z1 : nullptr;
    if (z1 && z1->squared && !z1->infinite) {
      double ze = z1->sign * std::sqrt(wc::to_double(*z1->squared));
      if (std::fabs(ze - lp.value) > 1e-6 * std::max(1.0, std::fabs(ze)))
        row.note += "z1 differs from GLPK by " + std::to_string(ze - lp.value) + "; ";
    }
  } else {
    row.z1_glpk = wc::to_string(lp.status);
  }

  // P = R^n (force closure): the cone is not pointed, so the sliced-cone
  // qhull baseline does not apply.
  // P of lower dimension (two contacts: no moment about the line through
  // them): qhull needs a full-dimensional input; the anchors work in P's
  // affine hull like wrenchcert.
  const bool whole = a && a->polyhedron->whole_space();
  const bool flat = a && !a->polyhedron->equations.empty();
  if (!a) {
    row.note += "qhull not run (the exact hull stopped: whether P is full-dimensional and pointed is not known); ";
  } else if (whole) {
    row.note += "P = R^n (force closure): qhull baseline not applicable; ";
  } else if (flat) {
    row.note += "P has dimension " + std::to_string(a->polyhedron->dimension) +
                " < n: the sliced-cone qhull baseline needs a full-dimensional P; ";
  } else {
    c0 = thread_cpu_seconds();
    wb::HullCount q = wb::qhull_facets(p.dvrep);
    row.first_seconds[Method::qhull] = thread_cpu_seconds() - c0;
    if (q.ok) row.qhull = q.facets;
    else row.note += "qhull: " + q.note + "; ";
  }

  bool anchor_failed = false;
  if (!f.anchors) row.note += "exact anchors not run on this family (minutes each: bench/run's time); ";
  for (Method m : kAnchors) {
    if (!f.anchors) break;
    auto key = std::make_pair(f.group, m);
    if (auto it = limits.skip_from.find(key); it != limits.skip_from.end() && row.generators >= it->second) {
      row.note += std::string(name_of(m)) + " skipped (did not finish within " +
                  std::to_string(static_cast<int>(limits.timeout)) + " s on a smaller family); ";
      continue;
    }
    AnchorRun r = run_anchor(p, m, canonical, limits.timeout);
    if (!r.ran) {
      row.note += r.note + "; ";
      limits.skip_from[key] = row.generators;
      continue;
    }
    row.first_seconds[m] = r.cpu_seconds;
    if (r.count.ok) row.anchor[m] = r.count.facets;
    else {
      row.anchor[m] = -1;
      anchor_failed = true;
    }
    if (!r.count.note.empty()) row.note += std::string(name_of(m)) + ": " + r.count.note + "; ";
  }
  if (time_all)
    for (Method m : {Method::parse, Method::full, Method::hull}) row.first_seconds[m] = seconds_of(p, m);

  // qhull rounds the input to double, or meets angles too flat for it: on
  // many-digit and near-degenerate inputs its merged facet count is
  // reported, not counted as a mismatch (the exact anchors decide).
  const bool qhull_applies = a && !whole && !flat;
  if (f.qhull_unreliable() && qhull_applies && row.qhull >= 0 && row.qhull != row.exact)
    row.note += "qhull (double arithmetic) finds " + std::to_string(row.qhull) + " facets; ";
  row.mismatch = (qhull_applies && !f.qhull_unreliable() && row.qhull != row.exact) || anchor_failed;
  if (a)
    for (const auto& [m, c] : row.anchor) row.mismatch = row.mismatch || c != row.exact;
  else if (!row.anchor.empty())
    row.note += "the anchors' counts are not compared (the exact hull stopped); ";
  // The cyclic matrices' facet count is known in closed form.
  if (a && f.shape == wb::Shape::cyclic_matrix && row.exact != cyclic_facets(f.contacts, f.matrix_rows - 1)) {
    row.mismatch = true;
    row.note += "Gale's evenness condition gives " + std::to_string(cyclic_facets(f.contacts, f.matrix_rows - 1)) +
                " facets; ";
  }
  if (row.mismatch) {  // the facet counts
    std::string counts = "wrenchcert " + std::to_string(row.exact) + ", qhull " + std::to_string(row.qhull);
    for (const auto& [m, c] : row.anchor) counts += std::string(", ") + name_of(m) + " " + std::to_string(c);
    std::fprintf(stderr, "\n!!!!!!!!!! FACET COUNT MISMATCH on %s: %s !!!!!!!!!!\n\n", f.name.c_str(), counts.c_str());
  }
  row.mismatch = row.mismatch || route_mismatch;
  return row;
}

// The exact hull's facet count, or what stopped it.
std::string exact_text(const CheckRow& r) {
  if (!r.refused) return std::to_string(r.exact);
  return "stopped: " + (r.stopped.empty() ? std::string("refused (see the notes)") : r.stopped);
}

std::string anchor_text(const CheckRow& r, Method m) {
  auto it = r.anchor.find(m);
  return it == r.anchor.end() ? "—" : std::to_string(it->second);
}

void print_check(const std::vector<CheckRow>& rows) {
  std::printf("%-28s %6s %7s %7s %7s %7s %8s  %-22s %-12s %-12s %s\n", "family", "gens", "exact", "qhull", "cddlib",
              "lrs", "normaliz", "verdict", "z1 exact", "z1 GLPK", "note");
  for (const auto& r : rows)
    std::printf("%-28s %6d %7s %7d %7s %7s %8s  %-22s %-12s %-12s %s%s\n", r.family.c_str(), r.generators,
                exact_text(r).c_str(), r.qhull, anchor_text(r, Method::cddlib).c_str(), anchor_text(r, Method::lrs).c_str(),
                anchor_text(r, Method::normaliz).c_str(), r.verdict.c_str(), r.z1_exact.c_str(), r.z1_glpk.c_str(),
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

// The 1-minute load average when the run started (the benchmark itself then
// adds about 1), so that RESULTS.md says how busy the machine was.
double start_load = -1;

// Which malloc the benchmark's process runs on (the CMake option
// WRENCHCERT_MIMALLOC links mimalloc into the executables only).
std::string allocator_description() {
#ifdef WRENCHCERT_WITH_MIMALLOC
  const int v = mi_version();
  return "mimalloc " + std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10) +
         " (linked into the benchmark and the CLI; a process using the library gets its own malloc, and with "
         "glibc's the small cases take 1.3–1.5 times as long: docs/notes.md, \"The allocator\")";
#else
  return "the C library's malloc (mimalloc not linked)";
#endif
}

std::string load_description() {
  if (start_load < 0) return "load average unknown";
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << "1-minute load average " << start_load
    << " when the run started (the benchmark itself then adds about 1)";
  return o.str();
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

struct ResultsOptions {
  std::string path, only;
  double budget = 2;
  bool quick = false;
  double anchor_timeout = 40;
  int throughput_cases = 5000;
};

std::string fmt_rate(double r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", r);
  return buf;
}

int results_mode(const ResultsOptions& opt) {
  std::regex only_re(opt.only.empty() ? ".*" : opt.only);
  std::vector<wb::FamilySpec> families;
  for (const auto& f : wb::all_families())
    if (std::regex_search(f.name, only_re)) families.push_back(f);

  // Peak memory first, in fresh children, while this process is still small:
  // posix_spawn shares the parent's address space until exec, and Linux
  // counts the parent's high-water mark into the child's ru_maxrss.
  std::map<std::string, long> rss_kb;
  long baseline_kb = child_maxrss_kb("none", "none");
  std::fprintf(stderr, "peak memory of one full exact analysis per family (child processes)...\n");
  for (const auto& f : families) rss_kb[f.name] = child_maxrss_kb(f.name, "full");
  for (const auto& f : families)
    if (f.name == "spatial_12x8")
      for (Method m : kAnchors) rss_kb[std::string(name_of(m)) + "/" + f.name] = child_maxrss_kb(f.name, name_of(m));

  // The facet check: a disagreement stops the benchmark before any
  // timing (a fast wrong answer is not a result).
  std::fprintf(stderr, "facet check of all methods and calibration...\n");
  std::vector<CheckRow> rows;
  bool mismatch = false;
  AnchorLimits limits;
  limits.timeout = opt.anchor_timeout;
  for (const auto& f : families) {
    rows.push_back(check_family(f, false, true, limits));
    mismatch = mismatch || rows.back().mismatch;
  }
  print_check(rows);
  if (mismatch) {
    std::fprintf(stderr,
                 "wrenchcert_bench: FACET COUNT MISMATCH (see the table above): benchmark aborted, %s not written\n",
                 opt.path.c_str());
    return 3;
  }

  // The throughput family: its routes must agree on every case.
  std::vector<wb::ThroughputResult> throughput;
  if (opt.throughput_cases > 0)
    for (int contacts : {2, 3}) {
      std::fprintf(stderr, "throughput family: %d cases with %d contacts...\n", opt.throughput_cases, contacts);
      throughput.push_back(wb::run_throughput(contacts, opt.throughput_cases));
      if (!throughput.back().disagreement.empty()) {
        std::fprintf(stderr, "wrenchcert_bench: ROUTE DISAGREEMENT: %s: benchmark aborted, %s not written\n",
                     throughput.back().disagreement.c_str(), opt.path.c_str());
        return 3;
      }
    }

  // Repetitions from the first run's time (thread CPU seconds): about
  // `budget` seconds of measurement per benchmark.  A method whose first
  // run (an anchor's in its child) took over 10 s is not run again: that run
  // is its one measurement; runs over 2 s get 3 repetitions (1 with
  // --quick).  This bounds the slow families (long numbers, cyclic
  // matrices, the anchors on the large ones) to a few runs each.
  for (std::size_t i = 0; i < families.size(); ++i)
    for (Method m : kMethods) {
      if (!rows[i].first_seconds.count(m)) continue;  // not applicable, or skipped
      double t = rows[i].first_seconds.at(m);
      const std::string key = std::string(name_of(m)) + "/" + families[i].name;
      if (t > 10) {
        timings()[key].cpu_us.push_back(1e6 * t);
        continue;
      }
      auto* b = register_one(families[i], m);
      if (t < 0.005) {
        b->MinTime(std::max(0.02, opt.budget / 15))->Repetitions(9);
      } else if (t > 2) {
        b->Iterations(1)->Repetitions(opt.quick ? 1 : 3);
      } else {
        int reps = static_cast<int>(std::lround(opt.budget / t));
        reps = std::clamp(reps, opt.quick ? 3 : 5, 15);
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
  auto cell = [&](Method m, const std::string& fam) {
    std::string t = fmt_time(med(m, fam));
    int reps = reps_of(m, fam);
    if (reps > 0 && reps < 5) t += " (" + std::to_string(reps) + (reps == 1 ? " run)" : " reps)");
    return t;
  };

  std::ostringstream md;
  md << std::fixed << std::setprecision(1);
  md << "# wrenchcert benchmarks\n\n"
     << "Generated by `bench/run` (bench/bench_main.cpp); do not edit above the end marker.\n\n"
     << "* Machine: " << machine_description() << "; " << load_description()
     << ". Other jobs may share the cores: treat ratios as more reliable than absolute times.\n"
     << "* Libraries: GLPK " << glp_version() << ", qhull " << wb::qhull_version() << ", cddlib "
     << wb::cdd_version() << ", " << wb::lrs_version() << ", " << wb::normaliz_version()
     << " (one thread). Build: Release (-O3 -DNDEBUG). Allocator: " << allocator_description() << ".\n"
     << "* Times are **medians of per-iteration CPU time** of the measuring thread over the repetitions (Google "
     << "Benchmark; fast cases run many iterations per repetition, slow ones one). Repetitions per benchmark: "
     << (opt.quick ? "3–15 (9 for the fast ones), 1 for runs over 2 s (--quick)"
                   : "5–15 (9 for the fast ones), 3 for runs over 2 s")
     << "; a cell says when there were fewer. A method whose first run took over 10 s (CPU) has that run as its "
     << "one measurement (`1 run`). An exact anchor that did not finish within " << static_cast<int>(opt.anchor_timeout)
     << " s is killed, and not run on the larger families of its table (`—`, see the notes).\n"
     << "* Columns: `parse` = parse_case of the generated JSON; `analyze` = wrenchcert::analyze (wrench data, "
     << "exact hull, stability, internal force); **`full`** = analyze + make_certificate (the full exact "
     << "analysis with its certificate and the certificate's self-check); `verdict-first` = analyze with measures "
     << "`verdict,z1,internal_force` (include/wrenchcert/measures.h: exact LPs, no hull; its verdict, exact z1 and "
     << "internal-force verdict were checked equal to the hull route's); `hull` = build_polyhedron alone; "
     << "`GLPK z1` = float_z1 (src/tools/seed_float_lp.h) on pre-converted data; `qhull` (double), and the exact "
     << "anchors `cddlib` (GMP), `lrs` (GMP), `normaliz` (mpz) = facet enumeration of P from its V-representation "
     << "(see below).\n"
     << "* Facets: wrenchcert / qhull / cddlib / lrs / Normaliz; every family was checked to agree before the "
     << "timings (the benchmark stops on a disagreement; qhull's count is only reported on inputs of over 17 digits "
     << "and on the cyclic matrices, where double precision merges facets).\n"
     << "* A family that a limit refuses is a row too: `stopped: --max-…` in the facets column names the option "
     << "(the message's first 60 characters are in the notes), and `analyze`, `full` and `hull` are the times "
     << "until the refusal, which is what a user waits for it; the verdict is then the verdict-first route's.\n"
     << "* Ratios: full/qhull, full/GLPK (above 1: wrenchcert is slower), lrs/full, normaliz/full, cddlib/full "
     << "(above 1: wrenchcert is faster). Peak RSS: ru_maxrss of a fresh child process that prepares the family "
     << "and runs one full analysis (a child that does nothing peaks at " << baseline_kb / 1024.0 << " MiB).\n\n";

  std::string group;
  for (std::size_t i = 0; i < families.size(); ++i) {
    const auto& f = families[i];
    const auto& r = rows[i];
    if (f.group != group) {
      group = f.group;
      md << "\n## " << group << "\n\n"
         << "| family | points+rays | facets | verdict | parse | analyze | **full** | verdict-first | hull | GLPK z1 "
            "| qhull | cddlib | lrs | normaliz | full/qhull | full/GLPK | lrs/full | normaliz/full | cddlib/full "
            "| peak RSS |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    }
    const double full = med(Method::full, f.name);
    // On a stopped row `full` is the time to the refusal: no ratio.
    const double full_ratio = r.refused ? NAN : full;
    char rss[32];
    std::snprintf(rss, sizeof rss, "%.1f MiB", rss_kb[f.name] / 1024.0);
    const int full_reps = reps_of(Method::full, f.name);
    const std::string generators =
        prepared(f).refused_at_parse ? "—" : std::to_string(r.points) + "+" + std::to_string(r.rays);
    md << "| " << f.name << " | " << generators << " | " << exact_text(r) << " / "
       << (r.qhull >= 0 ? std::to_string(r.qhull) : "—") << " / " << anchor_text(r, Method::cddlib) << " / "
       << anchor_text(r, Method::lrs) << " / " << anchor_text(r, Method::normaliz) << " | " << r.verdict << " | "
       << cell(Method::parse, f.name) << " | " << cell(Method::analyze, f.name) << " | **"
       << fmt_time(full) << "**"
       << (full_reps > 0 && full_reps < 5 ? " (" + std::to_string(full_reps) + (full_reps == 1 ? " run)" : " reps)") : "")
       << " | " << cell(Method::verdict_first, f.name) << " | " << cell(Method::hull, f.name) << " | "
       << (r.glpk_optimal ? cell(Method::glpk_z1, f.name) : "GLPK " + r.z1_glpk) << " | "
       << cell(Method::qhull, f.name) << " | " << cell(Method::cddlib, f.name) << " | " << cell(Method::lrs, f.name)
       << " | " << cell(Method::normaliz, f.name) << " | " << fmt_ratio(full_ratio / med(Method::qhull, f.name)) << " | "
       << (r.glpk_optimal ? fmt_ratio(full_ratio / med(Method::glpk_z1, f.name)) : std::string("—")) << " | " << fmt_ratio(med(Method::lrs, f.name) / full_ratio)
       << " | " << fmt_ratio(med(Method::normaliz, f.name) / full_ratio) << " | "
       << fmt_ratio(med(Method::cddlib, f.name) / full_ratio) << " | " << rss << " |\n";
  }

  // Throughput.
  if (!throughput.empty()) {
    md << "\n## throughput (many small grasps, one process, one thread)\n\n"
       << "Spatial grasps with 2 or 3 contacts (bench/families.cpp `throughput_cases`: 4-edge pyramids, random "
          "rational contact points on a unit ball, fixed seeds 1002 and 1003), each parsed from its JSON text and "
          "analysed through the library API, one after the other. Rate = cases / CPU seconds of the thread, i.e. "
          "cases per second per core. `verdict-first` = analyze with measures `verdict,z1,internal_force` "
          "(include/wrenchcert/measures.h: exact LPs, no hull); `analyze` = every measure; `full` = analyze + "
          "make_certificate. Both routes gave the same stability verdict, z1 (exact) and internal-force verdict on "
          "every case.\n\n"
       << "The full route runs under a watchdog (a forked child reports after every case); a case with no result "
          "within 20 s is stopped, named in the last column and left out of the full rate.\n\n"
       << "| contacts | cases | verdicts (hull route) | internal force | verdict-first /s | analyze /s | **full /s** "
          "| verdict-first per case | full per case | full: stopped cases |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& t : throughput) {
      std::string v, k;
      for (const auto& [name, n] : t.verdicts) v += (v.empty() ? "" : ", ") + name + " " + std::to_string(n);
      for (const auto& [name, n] : t.internal_force) k += (k.empty() ? "" : ", ") + name + " " + std::to_string(n);
      md << "| " << t.contacts << " | " << t.cases << " | " << v << " | " << k << " | "
         << fmt_rate(t.verdict_first.per_second()) << " | " << fmt_rate(t.analyze.per_second()) << " | **"
         << fmt_rate(t.full.per_second()) << "** | " << fmt_time(1e6 * t.verdict_first.cpu_seconds / t.cases)
         << " | " << fmt_time(1e6 * t.full.cpu_seconds / std::max(1, t.full.cases)) << " | ";
      if (t.full.stalled.empty()) md << "none";
      for (std::size_t k = 0; k < t.full.stalled.size(); ++k)
        md << (k ? ", " : "") << "throughput_" << t.contacts << "_" << t.full.stalled[k];
      md << " |\n";
    }
  }

  // z1 cross-check and notes.
  md << "\n## z1: exact vs GLPK, and notes\n\n| family | z1 exact (7 digits, from the exact value) | z1 GLPK | note |\n|---|---|---|---|\n";
  for (const auto& r : rows) md << "| " << r.family << " | " << r.z1_exact << " | " << r.z1_glpk << " | " << r.note << " |\n";

  // Targets (issue 13).
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < families.size(); ++i)
      if (families[i].name == name) return static_cast<int>(i);
    return -1;
  };
  auto met = [](bool b) { return b ? "met" : "NOT met"; };
  md << "\n## Targets\n\n";
  for (auto [name, what, limit_us] : std::vector<std::tuple<std::string, std::string, double>>{
           {"planar_4", "Planar 4-contact", 40}, {"spatial_4x4", "Spatial 4×4", 500}, {"spatial_8x4", "Spatial 8×4", 1000}})
    if (find(name) >= 0) {
      double t = med(Method::full, name);
      md << "* " << what << " full analysis with certificate ≤ " << fmt_time(limit_us) << ": **" << met(t <= limit_us)
         << "** (" << fmt_time(t) << ").\n";
    }
  {
    std::string worst;
    double worst_ratio = 0;
    bool all = true, any = false;
    for (const auto& f : families)
      if (f.dimension == 3 && f.edges == 8 && f.contacts >= 6 && f.shape == wb::Shape::cradle_or_bowl) {
        double r = med(Method::full, f.name) / med(Method::qhull, f.name);
        if (std::isnan(r)) continue;
        any = true;
        if (r > worst_ratio) { worst_ratio = r; worst = f.name; }
        all = all && r <= 1.5;
      }
    if (any)
      md << "* full/qhull ≤ 1.5 on every spatial family from 6×8 up (the bowls; qhull does not apply to force "
            "closure): **" << met(all) << "** (worst " << fmt_ratio(worst_ratio) << " at " << worst << ").\n";
  }
  for (auto [name, factor] : std::vector<std::pair<std::string, double>>{{"spatial_12x8", 3}, {"closure_128x8", 10}})
    if (find(name) >= 0) {
      double l = med(Method::lrs, name) / med(Method::full, name);
      double n = med(Method::normaliz, name) / med(Method::full, name);
      const bool ok = !std::isnan(l) && !std::isnan(n) && l >= factor && n >= factor;
      md << "* ≥ " << factor << "× faster than lrs and Normaliz at " << name << ": **" << met(ok) << "** (lrs/full "
         << fmt_ratio(l) << ", normaliz/full " << fmt_ratio(n) << ").\n";
    }
  for (const auto& t : throughput) {
    if (t.contacts != 2) continue;
    md << "* Throughput ≥ 5000 two-contact grasps/s/core on the verdict-first route: **"
       << met(t.verdict_first.per_second() >= 5000) << "** (" << fmt_rate(t.verdict_first.per_second()) << ").\n"
       << "* Throughput ≥ 1000 two-contact grasps/s/core with the full analysis: **"
       << met(t.full.per_second() >= 1000) << "** (" << fmt_rate(t.full.per_second()) << ").\n";
  }
  {
    long worst = 0;
    std::string where;
    for (const auto& f : families)
      if (f.contacts == 32 && f.edges == 8 && f.shape == wb::Shape::cradle_or_bowl && rss_kb[f.name] > worst) {
        worst = rss_kb[f.name];
        where = f.name;
      }
    if (worst > 0)
      md << "* Peak memory (largest of the 32×8 bowls): " << worst / 1024.0 << " MiB at " << where
         << " (the issue's target is the previous table's figure or lower: compare with git history).\n";
  }
  // The cliff targets: common-but-hard inputs (force closure, many contacts, huge digits).
  for (auto [name, limit_us] : std::vector<std::pair<std::string, double>>{
           {"closure_64x8", 50e3}, {"closure_128x8", 150e3}, {"planar_random_256", 20e3},
           {"planar_random_1024", 100e3}, {"planar_random_40_digits1000", 2e6}})
    if (find(name) >= 0) {
      double t = med(Method::full, name);
      md << "* " << name << " full analysis within " << fmt_time(limit_us) << " (issue 12): **" << met(t <= limit_us)
         << "** (" << fmt_time(t) << ").\n";
    }
  {
    // Issue 12: every input within the default limits finishes (full
    // analysis) in <= 10 s and <= 1 GiB, or stops early naming a --max-*
    // option.  A stopped row's time is its time to the refusal.
    bool all = true, any = false;
    double slowest = 0;
    std::string where, stopped;
    for (std::size_t i = 0; i < families.size(); ++i) {
      const auto& f = families[i];
      const auto& r = rows[i];
      if (f.raised_limits || f.max_facets > 0) continue;
      const double t = med(prepared(f).refused_at_parse ? Method::parse : Method::full, f.name);
      if (std::isnan(t)) continue;
      any = true;
      if (t > slowest) { slowest = t; where = f.name; }
      all = all && t <= 10e6 && rss_kb[f.name] <= (1L << 20) && (!r.refused || !r.stopped.empty());
      if (r.refused) stopped += (stopped.empty() ? "" : ", ") + f.name + " (" + (r.stopped.empty() ? "?" : r.stopped) + ")";
    }
    if (any)
      md << "* Every family within the default limits finishes its full analysis within 10 s and 1 GiB, or stops "
            "naming the `--max-*` option that bounds it (issue 12): **" << met(all) << "** (slowest " << where << ", "
         << fmt_time(slowest) << "; stopped: " << (stopped.empty() ? "none" : stopped) << ").\n";
  }
  for (Method m : kAnchors)
    if (rss_kb.count(std::string(name_of(m)) + "/spatial_12x8"))
      md << "* For comparison, " << name_of(m) << "'s peak RSS at spatial_12x8: "
         << rss_kb[std::string(name_of(m)) + "/spatial_12x8"] / 1024.0 << " MiB (wrenchcert full: "
         << rss_kb["spatial_12x8"] / 1024.0 << " MiB).\n";

  std::string old = read_file(opt.path), tail;
  if (auto pos = old.find(kEndMarker); pos != std::string::npos) tail = old.substr(pos + std::strlen(kEndMarker));
  std::ofstream out(opt.path);
  out << md.str() << "\n" << kEndMarker << tail;
  if (tail.empty()) out << "\n";
  std::fprintf(stderr, "wrote %s\n", opt.path.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  {
    double load[1];
    if (getloadavg(load, 1) == 1) start_load = load[0];
  }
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
    if (has("--throughput-case")) {  // CONTACTS INDEX: print that case's JSON text
      auto it = std::find(args.begin(), args.end(), "--throughput-case");
      if (args.end() - it < 3) return 2;
      const int contacts = std::stoi(*(it + 1)), index = std::stoi(*(it + 2));
      std::printf("%s\n", wb::throughput_cases(contacts, index + 1, 1000u + static_cast<unsigned>(contacts)).back().c_str());
      return 0;
    }
    if (has("--throughput-trace")) {  // CONTACTS N: the full route case by case, each index printed first
      auto it = std::find(args.begin(), args.end(), "--throughput-trace");
      if (args.end() - it < 3) return 2;
      const int contacts = std::stoi(*(it + 1)), n = std::stoi(*(it + 2));
      const std::vector<std::string> cases = wb::throughput_cases(contacts, n, 1000u + static_cast<unsigned>(contacts));
      for (std::size_t i = 0; i < cases.size(); ++i) {
        std::fprintf(stderr, "start %zu\n", i);
        auto t0 = std::chrono::steady_clock::now();
        wc::Model m = wc::parse_case(cases[i], "throughput.json");
        wc::Analysis a = wc::analyze(m);
        auto t1 = std::chrono::steady_clock::now();
        nlohmann::json cert = wc::make_certificate(m, a, cases[i]);
        auto t2 = std::chrono::steady_clock::now();
        const double ta = std::chrono::duration<double>(t1 - t0).count(), tc = std::chrono::duration<double>(t2 - t1).count();
        if (ta + tc > 0.1) std::printf("case %zu: analyze %.3f s, certificate %.3f s\n", i, ta, tc);
        std::fflush(stdout);
      }
      return 0;
    }
    if (has("--profile-throughput")) {  // CONTACTS ROUTE N: callgrind-measured throughput loop
      auto it = std::find(args.begin(), args.end(), "--profile-throughput");
      if (args.end() - it < 4) return 2;
      const int contacts = std::stoi(*(it + 1)), n = std::stoi(*(it + 3));
      const std::string route = *(it + 2);
      const std::vector<std::string> cases = wb::throughput_cases(contacts, n, 1000u + static_cast<unsigned>(contacts));
      wc::AnalyzeOptions options;
      if (route == "verdict_first") options.measures = wc::parse_measures("verdict,z1,internal_force");
      auto one = [&](const std::string& text) {
        wc::Model m = wc::parse_case(text, "throughput.json");
        wc::Analysis a = wc::analyze(m, options);
        long r = static_cast<long>(a.internal_force.verdict);
        if (route == "full") r += static_cast<long>(wc::make_certificate(m, a, text).size());
        benchmark::DoNotOptimize(r);
      };
      one(cases.front());
      CALLGRIND_TOGGLE_COLLECT;
      for (const auto& c : cases) one(c);
      CALLGRIND_TOGGLE_COLLECT;
      return 0;
    }
    if (has("--profile")) {
      auto it = std::find(args.begin(), args.end(), "--profile");
      if (args.end() - it < 3) return 2;
      int runs = args.end() - it > 3 ? std::stoi(*(it + 3)) : 10;
      return profile_mode(*(it + 1), *(it + 2), runs);
    }
    AnchorLimits limits;
    if (!value("--anchor-timeout").empty()) limits.timeout = std::stod(value("--anchor-timeout"));
    if (has("--check")) {
      std::vector<CheckRow> rows;
      bool mismatch = false;
      std::regex only_re(value("--only").empty() ? ".*" : value("--only"));
      for (const auto& f : wb::all_families())
        if (std::regex_search(f.name, only_re)) {
          rows.push_back(check_family(f, has("--canonical"), false, limits));
          mismatch = mismatch || rows.back().mismatch;
          auto& t = rows.back().first_seconds;
          std::fprintf(stderr,
                       "%s: analyze %.3g s, verdict-first %.3g s, qhull %.3g s, cddlib %.3g s, lrs %.3g s, normaliz "
                       "%.3g s, glpk %.3g s\n",
                       f.name.c_str(), t[Method::analyze], t[Method::verdict_first], t[Method::qhull], t[Method::cddlib],
                       t[Method::lrs], t[Method::normaliz], t[Method::glpk_z1]);
        }
      print_check(rows);
      return mismatch ? 3 : 0;
    }
    if (has("--results")) {
      ResultsOptions opt;
      opt.path = value("--results");
      opt.only = value("--only");
      opt.quick = has("--quick");
      opt.anchor_timeout = limits.timeout;
      if (!value("--budget").empty()) opt.budget = std::stod(value("--budget"));
      if (!value("--throughput").empty()) opt.throughput_cases = std::stoi(value("--throughput"));
      std::vector<char*> gb_argv{argv[0]};
      int gb_argc = 1;
      benchmark::Initialize(&gb_argc, gb_argv.data());
      return results_mode(opt);
    }
    if (has("--throughput-only")) {  // the throughput family alone, printed
      int n = value("--throughput").empty() ? 5000 : std::stoi(value("--throughput"));
      for (int contacts : {2, 3}) {
        wb::ThroughputResult t = wb::run_throughput(contacts, n);
        std::printf("%d contacts, %d cases: verdict-first %.0f/s, analyze %.0f/s, full %.0f/s (CPU), %zu stopped%s%s\n",
                    contacts, n, t.verdict_first.per_second(), t.analyze.per_second(), t.full.per_second(),
                    t.full.stalled.size(), t.disagreement.empty() ? "" : "; ROUTE DISAGREEMENT: ", t.disagreement.c_str());
        for (int k : t.full.stalled) std::printf("  stopped: throughput_%d_%d\n", contacts, k);
        std::fflush(stdout);
        if (!t.disagreement.empty()) return 3;
      }
      return 0;
    }
    const bool smoke = has("--smoke");
    // Remaining flags go to Google Benchmark.
    std::vector<char*> gb_argv{argv[0]};
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]) != "--smoke") gb_argv.push_back(argv[i]);
    if (smoke)  // the throughput family's route agreement on a few cases
      for (int contacts : {2, 3}) {
        wb::ThroughputResult t = wb::run_throughput(contacts, 100);
        if (!t.disagreement.empty()) {
          std::fprintf(stderr, "ROUTE DISAGREEMENT: %s\n", t.disagreement.c_str());
          return 3;
        }
      }
    if (smoke) {  // rows stopped by a limit: the 6x8 bowl (403 facets) with --max-facets 50, --max-contacts 2
      std::vector<wb::FamilySpec> all = wb::all_families();
      auto it = std::find_if(all.begin(), all.end(), [](const wb::FamilySpec& f) { return f.name == "spatial_6x8"; });
      if (it == all.end()) return 1;
      wb::FamilySpec f = *it;
      f.name += "_max_facets50";
      f.max_facets = 50;
      f.anchors = false;
      CheckRow r = check_family(f, false, false, limits);
      print_check({r});
      if (!r.refused || r.stopped != "--max-facets" || r.verdict != "stable (verdict-first)" || r.mismatch ||
          run_once(prepared(f), Method::full) != -1) {
        std::fprintf(stderr, "wrenchcert_bench: the stopped row of %s is not reported as stopped by --max-facets\n",
                     f.name.c_str());
        return 1;
      }
      // A row refused while reading (as --max-number-work refuses long numbers).
      wb::FamilySpec g = *it;
      g.name += "_max_contacts2";
      g.max_contacts = 2;
      CheckRow q = check_family(g, false, false, limits);
      print_check({q});
      if (!q.refused || q.stopped != "--max-contacts" || run_once(prepared(g), Method::parse) != -1 ||
          run_once(prepared(g), Method::full) != 0) {
        std::fprintf(stderr, "wrenchcert_bench: the row of %s is not reported as stopped by --max-contacts\n",
                     g.name.c_str());
        return 1;
      }
    }
    int gb_argc = static_cast<int>(gb_argv.size());
    benchmark::Initialize(&gb_argc, gb_argv.data());
    bool mismatch = false;
    // Smoke: families up to 40 generators (every method stays within a few
    // seconds there; not the slow-by-design ones); each benchmark once.
    for (const auto& f : wb::all_families()) {
      if (smoke && (f.generators() > 40 || f.heavy)) continue;
      if (smoke) {
        CheckRow r = check_family(f, false, false, limits);
        mismatch = mismatch || r.mismatch;
      }
      for (Method m : kMethods) {
        if (is_anchor(m) && !f.anchors) continue;  // minutes each, without the results mode's time limit
        auto* b = register_one(f, m);
        if (smoke) b->Iterations(1)->Repetitions(1);
      }
      if (!f.raised_limits && !f.heavy && f.shape != wb::Shape::cyclic_matrix) {  // matrix mode has no quality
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
