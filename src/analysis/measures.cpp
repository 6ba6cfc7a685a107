#include "wrenchcert/measures.h"

#include "wrenchcert/error.h"

namespace wrenchcert {

Measures no_measures() {
  Measures m;
  m.polyhedron = m.verdict = m.z = m.z1 = m.internal_force = false;
  return m;
}

Measures parse_measures(std::string_view list) {
  const char* names = "polyhedron, verdict, z, z1, internal_force, all";
  Measures m = no_measures();
  bool any = false;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string_view::npos) end = list.size();
    std::string_view name = list.substr(start, end - start);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    if (name == "polyhedron") m.polyhedron = true;
    else if (name == "verdict") m.verdict = true;
    else if (name == "z") m.z = true;
    else if (name == "z1") m.z1 = true;
    else if (name == "internal_force") m.internal_force = true;
    else if (name == "all") m = Measures{};
    else if (name.empty()) throw UsageError("--measures", "an empty name in the list (expected names from: " + std::string(names) + ")");
    else throw UsageError("--measures", "unknown measure '" + std::string(name) + "' (expected names from: " + names + ")");
    any = true;
    start = end + 1;
  }
  if (!any) throw UsageError("--measures", std::string("expected a comma-separated list of: ") + names);
  return m;
}

std::string to_string(const Measures& m) {
  if (m.is_all()) return "all";
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : ",") + std::string(name);
  };
  add(m.polyhedron, "polyhedron");
  add(m.verdict, "verdict");
  add(m.z, "z");
  add(m.z1, "z1");
  add(m.internal_force, "internal_force");
  return s;
}

}  // namespace wrenchcert
