// The C++ side of bench/python_overhead.py: the calls the Python module
// makes, timed in C++ on the same cases (bench/families.cpp).
//
//   wrenchcert_python_overhead OUT_DIR REPS FAMILY...
//
// writes OUT_DIR/FAMILY.json (the family's case text, for the Python side)
// and prints one JSON object per line and family with the median seconds of
// REPS runs of
//   analyze    analyze(model) on the parsed case;
//   roundtrip  load_case(file) + analyze + to_json(...).dump(2), what
//              `wrenchcert.analyze(path).to_json()` does.
#include "families.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

double median_seconds(int reps, const std::function<std::size_t()>& run) {
  std::vector<double> t;
  volatile std::size_t sink = 0;  // keeps the results used
  for (int i = 0; i < reps; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    sink = sink + run();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: wrenchcert_python_overhead OUT_DIR REPS FAMILY...\n";
    return 64;
  }
  const std::string out_dir = argv[1];
  const int reps = std::max(1, std::atoi(argv[2]));
  const auto families = wrenchcert_bench::all_families();
  for (int a = 3; a < argc; ++a) {
    const std::string name = argv[a];
    auto f = std::find_if(families.begin(), families.end(), [&](const auto& s) { return s.name == name; });
    if (f == families.end() || f->raised_limits) {
      std::cerr << "unknown family (or one that needs raised limits): " << name << "\n";
      return 64;
    }
    const std::string path = out_dir + "/" + name + ".json";
    std::ofstream(path) << wrenchcert_bench::case_json(*f);
    const wrenchcert::Model model = wrenchcert::load_case(path);
    const double analyze = median_seconds(reps, [&] { return wrenchcert::analyze(model).internal_force.columns.size(); });
    const double roundtrip = median_seconds(reps, [&] {
      wrenchcert::Model m = wrenchcert::load_case(path);
      wrenchcert::Analysis r = wrenchcert::analyze(m);
      return (wrenchcert::to_json(m, r).dump(2) + "\n").size();
    });
    std::cout << nlohmann::json{{"family", name}, {"analyze", analyze}, {"roundtrip", roundtrip}}.dump() << std::endl;
  }
  return 0;
}
