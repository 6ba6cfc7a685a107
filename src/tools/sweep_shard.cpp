// Sharded sweeps: the grid pass, the refine pass and their merges
// (docs/scale-out.md#sweeps).
#include "wrenchcert/sweep_shard.h"

#include "tools/parallel.h"
#include "tools/sweep_refine.h"
#include "wrenchcert/fixtures.h"

#include <map>
#include <mutex>

namespace wrenchcert {

using nlohmann::json;

namespace {

// Our own files carry exact values of any size; the bound only keeps a
// damaged file from asking for unbounded work.
constexpr std::size_t kMaxDigits = 100000000;

const std::vector<std::pair<MeasureBasis, const char*>>& basis_names() {
  static const std::vector<std::pair<MeasureBasis, const char*>> names = {
      {MeasureBasis::not_computed, "not_computed"},
      {MeasureBasis::empty_polyhedron, "empty_polyhedron"},
      {MeasureBasis::whole_space, "whole_space"},
      {MeasureBasis::facets_metric, "facets_metric"},
      {MeasureBasis::facets_cross_polytope, "facets_cross_polytope"},
      {MeasureBasis::no_rational_factor, "no_rational_factor"},
      {MeasureBasis::origin_on_facet, "origin_on_facet"},
      {MeasureBasis::lower_dimensional_with_origin, "lower_dimensional_with_origin"},
      {MeasureBasis::nearest_point_qp, "nearest_point_qp"},
      {MeasureBasis::nearest_point_lp, "nearest_point_lp"},
      {MeasureBasis::irrational_weights, "irrational_weights"}};
  return names;
}

[[noreturn]] void bad(const std::string& file, const std::string& where, const std::string& what) {
  throw InputError(file, where, what);
}

Rational exact(const json& j, const std::string& file, const std::string& where) {
  if (j.is_string())
    if (auto q = parse_rational(j.get<std::string>(), kMaxDigits)) return *q;
  bad(file, where, "an exact rational string");
}

const json& at(const json& j, const char* key, const std::string& file, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) bad(file, where + "/" + key, "required field is missing");
  return j.at(key);
}

std::uint64_t count(const json& j, const char* key, const std::string& file, const std::string& where) {
  const json& v = at(j, key, file, where);
  if (!v.is_number_unsigned()) bad(file, where + "/" + key, "an integer >= 0");
  return v.get<std::uint64_t>();
}

json parameters_json(const std::vector<SweepParameter>& ps) {
  json a = json::array();
  for (const auto& p : ps) a.push_back({{"name", p.name}, {"from", to_string(p.from)}, {"to", to_string(p.to)}, {"steps", p.steps}});
  return a;
}

std::vector<SweepParameter> parameters_from(const json& a, const std::string& file) {
  if (!a.is_array() || a.empty() || a.size() > 2) bad(file, "/options/parameters", "1 or 2 sweep parameters");
  std::vector<SweepParameter> ps;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = "/options/parameters/" + std::to_string(i);
    SweepParameter p;
    const json& name = at(a[i], "name", file, w);
    if (!name.is_string()) bad(file, w + "/name", "a string");
    p.name = name.get<std::string>();
    p.from = exact(at(a[i], "from", file, w), file, w + "/from");
    p.to = exact(at(a[i], "to", file, w), file, w + "/to");
    const std::uint64_t steps = count(a[i], "steps", file, w);
    if (steps < 2 || steps > 10000 || !(p.from < p.to)) bad(file, w, "a sweep parameter (from < to, 2 <= steps <= 10000)");
    p.steps = static_cast<int>(steps);
    ps.push_back(p);
  }
  return ps;
}

std::vector<std::string_view> lines_of(const ShardText& f) {
  std::vector<std::string_view> out;
  std::string_view t = f.text;
  while (!t.empty()) {
    const auto nl = t.find('\n');
    if (nl == std::string_view::npos) bad(f.name, "", "a complete file (its last line has no newline)");
    out.push_back(t.substr(0, nl));
    t.remove_prefix(nl + 1);
  }
  return out;
}

json parse_line(const ShardText& f, std::string_view line, std::size_t number) {
  try {
    return json::parse(line);
  } catch (const json::exception&) {
    bad(f.name, "line " + std::to_string(number), "a JSON line");
  }
}

ShardHeader spec_header(const std::string& kind, const SweepSpec& spec, const ShardText& spec_file, const Shard& shard,
                        const InputLimits& limits) {
  ShardHeader h;
  h.kind = kind;
  h.tool_version = version();
  h.input_name = spec_file.name;
  h.input_hash = fnv1a64_hex(spec_file.text);
  h.input_bytes = spec_file.text.size();
  h.shard = shard;
  h.options = {{"limits", limits_json(limits)}, {"parameters", parameters_json(spec.parameters)}};
  return h;
}

std::size_t grid_count(const std::vector<SweepParameter>& ps) {
  return static_cast<std::size_t>(ps[0].steps) * (ps.size() == 2 ? static_cast<std::size_t>(ps[1].steps) : 1);
}

// A complete grid map: its header and a SweepResult with parameters and grid.
std::pair<ShardHeader, SweepResult> read_grid_map(const ShardText& grid) {
  ShardHeader h = read_shard_text_header(grid);
  if (h.kind != "sweep-grid") bad(grid.name, "/kind", "a sweep grid map (kind sweep-grid), not a " + h.kind + " shard");
  if (h.shard.n != 1)
    bad(grid.name, "/shard", "the whole grid map (merge the grid shards first), not shard " + to_string(h.shard));
  SweepResult r;
  r.parameters = parameters_from(h.options.value("parameters", json()), grid.name);
  const std::size_t n = grid_count(r.parameters);
  if (h.items != n) bad(grid.name, "/input/items", std::to_string(n) + " grid points");
  auto lines = lines_of(grid);
  if (lines.size() != n + 1) bad(grid.name, "", std::to_string(n) + " point lines after the header");
  r.grid.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    json p = parse_line(grid, lines[i + 1], i + 2);
    const std::string w = "line " + std::to_string(i + 2);
    if (count(p, "index", grid.name, w) != i) bad(grid.name, w + "/index", "point " + std::to_string(i));
    r.grid[i] = sample_from_json(at(p, "sample", grid.name, w), grid.name, w + "/sample");
  }
  return {h, r};
}

// Boundary cells in row-major order: the ordinal of each task's cell.
std::vector<std::size_t> cell_ordinals(const SweepResult& r, const std::vector<internal::BoundaryTask>& tasks,
                                       std::size_t* cells) {
  std::vector<std::size_t> ord(tasks.size());
  std::size_t n = 0;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (t > 0 && internal::cell_index(r, tasks[t]) != internal::cell_index(r, tasks[t - 1])) ++n;
    ord[t] = n;
  }
  *cells = tasks.empty() ? 0 : n + 1;
  return ord;
}

}  // namespace

json sample_to_json(const SweepSample& s) {
  json j;
  json values = json::array();
  for (const auto& v : s.values) values.push_back(to_string(v));
  j["values"] = values;
  j["internal_force"] = to_string(s.internal_force);
  if (!s.has_stability) {
    j["stability"] = nullptr;
    j["z"] = nullptr;
    return j;
  }
  j["stability"] = to_string(s.stability);
  const char* basis = "not_computed";
  for (const auto& [b, name] : basis_names())
    if (b == s.z.basis) basis = name;
  j["z"] = {{"sign", s.z.sign},
            {"infinite", s.z.infinite},
            {"squared", s.z.squared ? json(to_string(*s.z.squared)) : json(nullptr)},
            {"value", s.z.value ? json(to_string(*s.z.value)) : json(nullptr)},
            {"basis", basis}};
  return j;
}

SweepSample sample_from_json(const json& j, const std::string& file, const std::string& where) {
  SweepSample s;
  const json& values = at(j, "values", file, where);
  if (!values.is_array()) bad(file, where + "/values", "an array of exact values");
  for (std::size_t i = 0; i < values.size(); ++i) s.values.push_back(exact(values[i], file, where + "/values/" + std::to_string(i)));
  const json& inf = at(j, "internal_force", file, where);
  if (inf == to_string(InternalForceVerdict::may)) s.internal_force = InternalForceVerdict::may;
  else if (inf == to_string(InternalForceVerdict::never)) s.internal_force = InternalForceVerdict::never;
  else bad(file, where + "/internal_force", "never or may");
  const json& st = at(j, "stability", file, where);
  if (st.is_null()) return s;
  s.has_stability = true;
  bool known = false;
  for (Verdict v : {Verdict::stable, Verdict::unstable_equilibrium, Verdict::non_equilibrium, Verdict::infeasible})
    if (st == to_string(v)) s.stability = v, known = true;
  if (!known) bad(file, where + "/stability", "a stability verdict");
  const json& z = at(j, "z", file, where);
  const std::string zw = where + "/z";
  const json& sign = at(z, "sign", file, zw);
  if (!sign.is_number_integer() || sign.get<int>() < -1 || sign.get<int>() > 1) bad(file, zw + "/sign", "-1, 0 or 1");
  s.z.sign = sign.get<int>();
  const json& infinite = at(z, "infinite", file, zw);
  if (!infinite.is_boolean()) bad(file, zw + "/infinite", "true or false");
  s.z.infinite = infinite.get<bool>();
  if (!at(z, "squared", file, zw).is_null()) s.z.squared = exact(z["squared"], file, zw + "/squared");
  if (!at(z, "value", file, zw).is_null()) s.z.value = exact(z["value"], file, zw + "/value");
  known = false;
  for (const auto& [b, name] : basis_names())
    if (at(z, "basis", file, zw) == name) s.z.basis = b, known = true;
  if (!known) bad(file, zw + "/basis", "a measure basis name");
  return s;
}

ShardHeader read_shard_text_header(const ShardText& file) {
  const auto nl = file.text.find('\n');
  json j;
  try {
    j = json::parse(file.text.substr(0, nl));
  } catch (const json::exception&) {
    bad(file.name, "line 1", "a wrenchcert shard file (its first line is the JSON header)");
  }
  return read_shard_header(j, file.name);
}

std::string sweep_grid_shard(const SweepSpec& spec, const ShardText& spec_file, const Shard& shard,
                             const SweepOptions& options) {
  ShardHeader h = spec_header("sweep-grid", spec, spec_file, shard, options.limits);
  const std::size_t n = grid_count(spec.parameters);
  h.items = n;
  const std::size_t s1 = spec.parameters.size() == 2 ? static_cast<std::size_t>(spec.parameters[1].steps) : 1;
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(shard.k); i < n; i += static_cast<std::size_t>(shard.n)) mine.push_back(i);
  std::vector<SweepSample> samples(mine.size());
  std::mutex m;
  std::size_t done = 0;
  internal::parallel_for(mine.size(), internal::resolve_jobs(options.jobs), [&](std::size_t t) {
    const std::size_t idx = mine[t];
    samples[t] = sample_at(spec, internal::grid_values(spec, static_cast<int>(idx / s1), static_cast<int>(idx % s1)), options.limits);
    std::lock_guard<std::mutex> lock(m);
    if (options.progress) options.progress(++done, mine.size());
  });
  std::string text = to_json(h).dump() + "\n";
  for (std::size_t t = 0; t < mine.size(); ++t)
    text += json{{"index", mine[t]}, {"sample", sample_to_json(samples[t])}}.dump() + "\n";
  return text;
}

std::string sweep_refine_shard(const SweepSpec& spec, const ShardText& spec_file, const ShardText& grid,
                               const Shard& shard, const SweepOptions& options) {
  auto [gh, r] = read_grid_map(grid);
  const ShardHeader expected = spec_header("sweep-grid", spec, spec_file, Shard{}, options.limits);
  if (gh.input_hash != expected.input_hash || gh.input_bytes != expected.input_bytes)
    bad(grid.name, "/input", "the grid map of this spec (" + spec_file.name + ", hash " + expected.input_hash +
                                 "), not of another input (hash " + gh.input_hash + ")");
  if (gh.tool_version != version()) bad(grid.name, "/tool_version", std::string("a grid map written by wrenchcert ") + version());
  if (gh.options != expected.options)
    bad(grid.name, "/options", "a grid map computed with the same limits (" + expected.options.at("limits").dump() + ")");
  r.refine_width = spec.refine_width;
  const auto tasks = internal::boundary_tasks(r);
  std::size_t cells = 0;
  const auto ordinal = cell_ordinals(r, tasks, &cells);
  ShardHeader h = spec_header("sweep-refine", spec, spec_file, shard, options.limits);
  h.items = cells;
  h.options["refine_width"] = to_string(spec.refine_width);
  h.options["grid"] = {{"hash", fnv1a64_hex(grid.text)}, {"bytes", grid.text.size()}};

  std::vector<std::size_t> mine;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    if (shard.takes(ordinal[t])) mine.push_back(t);
  const std::vector<Rational> target = internal::refine_targets(spec);
  std::size_t total = 0, done = 0;
  for (auto t : mine) total += internal::bisection_steps(spec, target, tasks[t].axis);
  std::mutex m;
  auto tick = [&] {
    std::lock_guard<std::mutex> lock(m);
    if (options.progress) options.progress(++done, total);
  };
  std::vector<Boundary> found(mine.size());
  std::vector<std::size_t> analyses(mine.size());
  internal::parallel_for(mine.size(), internal::resolve_jobs(options.jobs), [&](std::size_t i) {
    found[i] = internal::refine_boundary(spec, r, tasks[mine[i]], target, options.limits, analyses[i], tick);
  });
  std::string text = to_json(h).dump() + "\n";
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const Boundary& b = found[i];
    text += json{{"cell_index", ordinal[mine[i]]},
                 {"cell", b.cell},
                 {"axis", b.axis},
                 {"kind", to_string(b.kind)},
                 {"lo", to_string(b.lo)},
                 {"hi", to_string(b.hi)},
                 {"lo_sample", sample_to_json(b.lo_sample)},
                 {"hi_sample", sample_to_json(b.hi_sample)},
                 {"analyses", analyses[i]}}
                .dump() +
            "\n";
  }
  return text;
}

std::string merge_sweep_grid(const std::vector<ShardText>& shards) {
  std::vector<ShardHeader> headers;
  std::vector<std::string> names;
  for (const auto& s : shards) {
    headers.push_back(read_shard_text_header(s));
    names.push_back(s.name);
    if (headers.back().kind != "sweep-grid") bad(s.name, "/kind", "a sweep grid shard, not a " + headers.back().kind + " shard");
  }
  const auto by_k = check_shard_set(headers, names);
  ShardHeader h = headers[0];
  const std::uint64_t n = h.shard.n;
  std::vector<std::vector<std::string_view>> lines(by_k.size());
  for (std::uint64_t k = 0; k < n; ++k) {
    const ShardText& f = shards[by_k[k]];
    lines[k] = lines_of(f);
    if (lines[k].size() != Shard{k, n}.count(h.items) + 1)
      bad(f.name, "", std::to_string(Shard{k, n}.count(h.items)) + " point lines after the header (shard " + to_string(Shard{k, n}) + ")");
  }
  h.shard = Shard{};
  std::string text = to_json(h).dump() + "\n";
  for (std::uint64_t i = 0; i < h.items; ++i) {
    const std::uint64_t k = i % n, row = i / n + 1;
    const ShardText& f = shards[by_k[k]];
    json p = parse_line(f, lines[k][row], row + 1);
    if (!p.is_object() || p.value("index", json()) != i)
      bad(f.name, "line " + std::to_string(row + 1), "the point with index " + std::to_string(i));
    text.append(lines[k][row]);
    text += '\n';
  }
  return text;
}

SweepResult merge_sweep(const ShardText& grid, const std::vector<ShardText>& refine_shards) {
  auto [gh, r] = read_grid_map(grid);
  std::vector<ShardHeader> headers;
  std::vector<std::string> names;
  for (const auto& s : refine_shards) {
    headers.push_back(read_shard_text_header(s));
    names.push_back(s.name);
    if (headers.back().kind != "sweep-refine")
      bad(s.name, "/kind", "a sweep refine shard, not a " + headers.back().kind + " shard");
  }
  const auto by_k = check_shard_set(headers, names);
  const ShardHeader& rh = headers[0];
  if (rh.input_hash != gh.input_hash || rh.input_bytes != gh.input_bytes)
    bad(names[0], "/input", "a refine shard of the spec of the grid map " + grid.name + " (hash " + gh.input_hash +
                                "), not of another spec (hash " + rh.input_hash + ")");
  const json grid_id = {{"hash", fnv1a64_hex(grid.text)}, {"bytes", grid.text.size()}};
  if (rh.options.value("grid", json()) != grid_id)
    bad(names[0], "/options/grid", "a refine shard of the grid map " + grid.name + " (hash " + grid_id["hash"].get<std::string>() +
                                       "); it was refined from another grid map");
  if (rh.tool_version != gh.tool_version) bad(names[0], "/tool_version", "the version of the grid map, " + gh.tool_version);
  json same = rh.options;
  same.erase("grid");
  same.erase("refine_width");
  if (same != gh.options) bad(names[0], "/options", "the limits and parameters of the grid map");
  r.refine_width = exact(rh.options.value("refine_width", json()), names[0], "/options/refine_width");
  const auto tasks = internal::boundary_tasks(r);
  std::size_t cells = 0;
  const auto ordinal = cell_ordinals(r, tasks, &cells);
  if (rh.items != cells) bad(names[0], "/input/items", std::to_string(cells) + " boundary cells (those of the grid map)");
  const std::uint64_t n = rh.shard.n;
  std::vector<std::vector<std::string_view>> lines(n);
  std::vector<std::size_t> next(n, 1);
  for (std::uint64_t k = 0; k < n; ++k) lines[k] = lines_of(refine_shards[by_k[k]]);
  r.boundaries.resize(tasks.size());
  r.analyses = r.grid.size();
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const std::uint64_t k = ordinal[t] % n;
    const ShardText& f = refine_shards[by_k[k]];
    const std::size_t row = next[k]++;
    const std::string w = "line " + std::to_string(row + 1);
    if (row >= lines[k].size()) bad(f.name, "", "a line for every boundary of its cells (the file ends early)");
    json b = parse_line(f, lines[k][row], row + 1);
    Boundary& out = r.boundaries[t];
    out.kind = tasks[t].kind;
    out.axis = tasks[t].axis;
    out.cell = {tasks[t].i0};
    if (r.parameters.size() == 2) out.cell.push_back(tasks[t].i1);
    if (count(b, "cell_index", f.name, w) != ordinal[t] || at(b, "cell", f.name, w) != out.cell ||
        at(b, "axis", f.name, w) != out.axis || at(b, "kind", f.name, w) != to_string(out.kind))
      bad(f.name, w, "the " + std::string(to_string(out.kind)) + " boundary along " +
                         r.parameters[static_cast<std::size_t>(out.axis)].name + " of boundary cell " + std::to_string(ordinal[t]));
    out.fixed = r.at(tasks[t].i0, tasks[t].i1).values;
    out.lo = exact(at(b, "lo", f.name, w), f.name, w + "/lo");
    out.hi = exact(at(b, "hi", f.name, w), f.name, w + "/hi");
    out.lo_sample = sample_from_json(at(b, "lo_sample", f.name, w), f.name, w + "/lo_sample");
    out.hi_sample = sample_from_json(at(b, "hi_sample", f.name, w), f.name, w + "/hi_sample");
    r.analyses += count(b, "analyses", f.name, w);
  }
  for (std::uint64_t k = 0; k < n; ++k)
    if (next[k] != lines[k].size())
      bad(refine_shards[by_k[k]].name, "line " + std::to_string(next[k] + 1), "no more lines (the shard has boundaries of no cell of it)");
  return r;
}

}  // namespace wrenchcert
