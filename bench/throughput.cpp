#include "throughput.h"

#include "families.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/measures.h"

#include <benchmark/benchmark.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <functional>
#include <optional>
#include <vector>

namespace wrenchcert_bench {

namespace wc = wrenchcert;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

using Outcome = RouteOutcome;

ThroughputRoute timed(const std::vector<std::string>& cases, const std::function<long(std::size_t)>& body) {
  ThroughputRoute r;
  r.cases = static_cast<int>(cases.size());
  const double c0 = thread_cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    long x = body(i);
    benchmark::DoNotOptimize(x);
  }
  r.cpu_seconds = thread_cpu_seconds() - c0;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

// The loop in forked children: after each case the child writes the case
// index and its thread CPU time so far; the parent kills a child that stays
// silent for `stall` seconds and restarts after the stalled case.
ThroughputRoute timed_watched(const std::vector<std::string>& cases, const std::function<long(std::size_t)>& body,
                              double stall) {
  ThroughputRoute r;
  const auto w0 = std::chrono::steady_clock::now();
  std::size_t start = 0;
  while (start < cases.size()) {
    int fd[2];
    if (pipe(fd) != 0) break;
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
      close(fd[0]);
      close(fd[1]);
      break;
    }
    if (pid == 0) {
      close(fd[0]);
      const double c0 = thread_cpu_seconds();
      for (std::size_t i = start; i < cases.size(); ++i) {
        long x = body(i);
        benchmark::DoNotOptimize(x);
        const double rec[2] = {static_cast<double>(i), thread_cpu_seconds() - c0};
        if (write(fd[1], rec, sizeof rec) != static_cast<ssize_t>(sizeof rec)) _exit(1);
      }
      _exit(0);
    }
    close(fd[1]);
    double last_cpu = 0;
    long last = static_cast<long>(start) - 1;
    bool stalled = false;
    std::string pending;
    for (;;) {
      pollfd pfd{fd[0], POLLIN, 0};
      int k = poll(&pfd, 1, static_cast<int>(stall * 1000));
      if (k == 0) {
        stalled = true;
        break;
      }
      if (k < 0) continue;
      char buf[4096];
      ssize_t got = read(fd[0], buf, sizeof buf);
      if (got <= 0) break;
      pending.append(buf, static_cast<std::size_t>(got));
      while (pending.size() >= 2 * sizeof(double)) {
        double rec[2];
        std::memcpy(rec, pending.data(), sizeof rec);
        pending.erase(0, sizeof rec);
        last = static_cast<long>(rec[0]);
        last_cpu = rec[1];
      }
    }
    close(fd[0]);
    if (stalled) kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    r.cpu_seconds += last_cpu;
    r.cases += static_cast<int>(last + 1 - static_cast<long>(start));
    if (!stalled && last + 1 < static_cast<long>(cases.size())) {  // the child died: count it as stalled there
      stalled = true;
    }
    if (!stalled) break;
    r.stalled.push_back(static_cast<int>(last + 1));
    start = static_cast<std::size_t>(last + 2);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

}  // namespace

RouteOutcome route_outcome(const wc::Analysis& a) {
  RouteOutcome o;
  if (a.stability) {
    o.verdict = a.stability->verdict;
    o.z1_sign = a.stability->z1.sign;
    o.z1_infinite = a.stability->z1.infinite;
    o.z1_squared = a.stability->z1.squared;
  }
  o.internal_force = a.internal_force.verdict;
  return o;
}

ThroughputResult run_throughput(int contacts, int count, double stall_seconds) {
  ThroughputResult out;
  out.contacts = contacts;
  out.cases = count;
  const std::vector<std::string> cases = throughput_cases(contacts, count, 1000u + static_cast<unsigned>(contacts));
  auto name = [&](std::size_t i) { return "throughput_" + std::to_string(contacts) + "_" + std::to_string(i) + ".json"; };

  // Untimed warm-up on a few cases: the process-wide memo tables (circle
  // points, GLPK's environment) are filled outside the measurement.
  for (std::size_t i = 0; i < cases.size() && i < 5; ++i) {
    wc::Model m = wc::parse_case(cases[i], name(i));
    wc::Analysis a = wc::analyze(m);
    benchmark::DoNotOptimize(a);
  }

  wc::AnalyzeOptions verdict_first;
  verdict_first.measures = wc::parse_measures("verdict,z1,internal_force");
  std::vector<Outcome> first(cases.size());
  out.verdict_first = timed(cases, [&](std::size_t i) {
    wc::Model m = wc::parse_case(cases[i], name(i));
    wc::Analysis a = wc::analyze(m, verdict_first);
    first[i] = route_outcome(a);
    return static_cast<long>(a.internal_force.verdict);
  });
  std::vector<Outcome> hull(cases.size());
  out.analyze = timed(cases, [&](std::size_t i) {
    wc::Model m = wc::parse_case(cases[i], name(i));
    wc::Analysis a = wc::analyze(m);
    hull[i] = route_outcome(a);
    return static_cast<long>(a.polyhedron ? a.polyhedron->facets.size() : 0);
  });
  out.full = timed_watched(cases, [&](std::size_t i) {
    wc::Model m = wc::parse_case(cases[i], name(i));
    wc::Analysis a = wc::analyze(m);
    nlohmann::json cert = wc::make_certificate(m, a, cases[i]);
    return static_cast<long>(cert.size());
  }, stall_seconds);

  for (std::size_t i = 0; i < cases.size(); ++i) {
    ++out.verdicts[wc::to_string(hull[i].verdict)];
    ++out.internal_force[wc::to_string(hull[i].internal_force)];
    if (!(first[i] == hull[i]) && out.disagreement.empty())
      out.disagreement = name(i) + ": the verdict-first route gives " + wc::to_string(first[i].verdict) + " / " +
                         wc::to_string(first[i].internal_force) + ", the hull route " + wc::to_string(hull[i].verdict) +
                         " / " + wc::to_string(hull[i].internal_force) + " (or z1 differs)";
  }
  return out;
}

}  // namespace wrenchcert_bench
