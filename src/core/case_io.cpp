#include "wrenchcert/case_io.h"

#include "core/io.h"
#include "core/number_work.h"
#include "wrenchcert/pyramid.h"

#include <set>

namespace wrenchcert {

using nlohmann::json;
using internal::NumberWorkMeter;
using internal::generator_work;
using internal::number_bits;
using internal::vector_bits;

namespace {

// Typed access to a JSON node that remembers where it is, for error messages.
class Reader {
 public:
  Reader(const json& node, std::string path, const std::string& source, const InputLimits& limits)
      : node_(node), path_(std::move(path)), source_(source), limits_(limits) {}

  const json& node() const { return node_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& expected) const { throw InputError(source_, path_.empty() ? "/" : path_, expected); }

  bool has(const std::string& k) const { return node_.is_object() && node_.contains(k); }
  Reader at(const std::string& k) const {
    if (!has(k)) Reader(node_, path_ + "/" + k, source_, limits_).fail("required field is missing");
    return Reader(node_.at(k), path_ + "/" + k, source_, limits_);
  }
  Reader at(std::size_t i) const { return Reader(node_.at(i), path_ + "/" + std::to_string(i), source_, limits_); }

  void expect_object(const std::set<std::string>& allowed) const {
    if (!node_.is_object()) fail("expected an object, got " + describe_json(node_));
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (!allowed.count(it.key())) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Reader(it.value(), path_ + "/" + it.key(), source_, limits_).fail("unknown field \"" + it.key() + "\" (allowed here: " + list + ")");
      }
  }
  std::size_t array_size() const {
    if (!node_.is_array()) fail("expected an array, got " + describe_json(node_));
    return node_.size();
  }
  std::string str() const {
    if (!node_.is_string()) fail("expected a string, got " + describe_json(node_));
    return node_.get<std::string>();
  }
  Rational number() const { return read_rational(node_, source_, path_, limits_); }
  long integer(long lo, long hi) const {
    std::string expected = "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!node_.is_number() && !node_.is_string()) fail(expected + ", got " + describe_json(node_));
    Rational q = number();
    if (q.get_den() != 1 || q < lo || q > hi)
      fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + describe_json(node_));
    return q.get_num().get_si();
  }
  RVec vector(std::size_t len) const {
    std::size_t n = array_size();
    if (n != len) fail("expected an array of " + std::to_string(len) + " numbers, got " + std::to_string(n) + " entries");
    RVec v(len);
    for (std::size_t i = 0; i < len; ++i) v[i] = at(i).number();
    return v;
  }
  RMat matrix(std::size_t rows, std::size_t cols) const {  // cols == 0: any column count
    std::size_t r = array_size();
    if (r != rows) fail("expected a matrix with " + std::to_string(rows) + " rows, got " + std::to_string(r));
    RMat m;
    for (std::size_t i = 0; i < rows; ++i) {
      Reader row = at(i);
      std::size_t c = row.array_size();
      if (i == 0 && cols == 0) cols = c;
      if (c != cols || c == 0) row.fail("expected a row of " + std::to_string(cols) + " numbers, got " + std::to_string(c));
      if (i == 0) m = RMat(rows, cols);
      for (std::size_t j = 0; j < cols; ++j) m(i, j) = row.at(j).number();
    }
    return m;
  }
  const InputLimits& limits() const { return limits_; }

 private:
  const json& node_;
  std::string path_;
  const std::string& source_;
  const InputLimits& limits_;
};

int read_edges(const Reader& r, const InputLimits& limits) {
  long e = r.integer(1, 1L << 30);
  if (e > limits.max_edges)
    r.fail("a pyramid of " + std::to_string(e) + " edges exceeds the limit of " + std::to_string(limits.max_edges) +
           " edges per contact (--max-edges)");
  return static_cast<int>(e);
}

RMat read_inertia(const Reader& r, std::size_t n) {
  RMat m = r.matrix(n, n);
  if (!is_symmetric(m)) r.fail("expected a symmetric matrix (the inertia M must equal its transpose)");
  if (!is_positive_definite(m)) r.fail("expected a positive definite matrix (some leading principal minor is <= 0)");
  return m;
}

void read_contact_force_control(const Reader& c, Contact& ct, int d, const InputLimits& limits) {
  bool has_force = c.has("force"), has_j = c.has("jacobian"), has_t = c.has("torque");
  if (ct.kind != ContactKind::force_controlled) {
    if (has_force || has_j || has_t)
      c.fail("\"force\", \"jacobian\" and \"torque\" belong to force_controlled contacts only");
    return;
  }
  if (has_force && (has_j || has_t)) c.fail("give either \"force\" or \"jacobian\" + \"torque\", not both");
  if (has_force) {
    ct.force_shorthand = true;
    ct.jacobian = RMat::identity(static_cast<std::size_t>(d));
    ct.torque = c.at("force").vector(static_cast<std::size_t>(d));
    return;
  }
  if (!has_j || !has_t) c.fail("a force_controlled contact needs \"force\", or \"jacobian\" and \"torque\"");
  Reader j = c.at("jacobian");
  ct.jacobian = j.matrix(static_cast<std::size_t>(d), 0);
  if (ct.jacobian.cols > limits.max_joints)
    j.fail("at most " + std::to_string(limits.max_joints) + " joints are supported (--max-joints)");
  ct.torque = c.at("torque").vector(ct.jacobian.cols);
}

// Charges one contact's long-number work (core/number_work.h) and stops the
// reading before its pyramid is built once the case's total is over budget.
void charge_number_work(NumberWorkMeter& meter, const Reader& at, std::size_t generators, std::size_t bits, std::size_t n) {
  if (meter.charge(generator_work(generators, bits, n))) return;
  at.fail("the case's numbers are too long for its size: its exact work is estimated above " +
          std::to_string(meter.budget()) +
          " units (--max-number-work; about n^2 L^1.5 per generator, whose numbers have L 64-bit limbs); "
          "give the numbers with fewer digits, or use fewer contacts or edges, or raise --max-number-work");
}

// `meter` counts the work of the case's long numbers; `object_bits` are the
// bits of the reference point, which enters every contact's moment.
Contact read_contact(const Reader& c, int d, const Rational& default_mu, int default_edges, PyramidFit fit,
                     const InputLimits& limits, NumberWorkMeter& meter, std::size_t object_bits) {
  const std::size_t n = d == 2 ? 3 : 6;
  // The key sets are built once (they were a set of strings per object read).
  static const std::set<std::string> keys{"name", "kind", "position", "normal", "mu",
                                          "edges", "edge_vectors", "force", "jacobian", "torque"};
  c.expect_object(keys);
  Contact ct;
  ct.json_path = c.path();
  ct.name = c.has("name") ? c.at("name").str() : c.path().substr(1);
  std::string kind = c.at("kind").str();
  if (kind == "environment") ct.kind = ContactKind::environment;
  else if (kind == "position_controlled") ct.kind = ContactKind::position_controlled;
  else if (kind == "force_controlled") ct.kind = ContactKind::force_controlled;
  else c.at("kind").fail("expected one of \"environment\", \"position_controlled\", \"force_controlled\", got \"" + kind + "\"");
  ct.position = c.at("position").vector(static_cast<std::size_t>(d));
  ct.normal = c.at("normal").vector(static_cast<std::size_t>(d));
  if (is_zero(ct.normal)) c.at("normal").fail("expected a nonzero normal vector (pointing into the object)");
  if (c.has("edge_vectors")) {
    if (c.has("mu") || c.has("edges")) c.fail("\"edge_vectors\" replaces \"mu\"/\"edges\"; give one or the other");
    Reader ev = c.at("edge_vectors");
    std::size_t s = ev.array_size();
    if (s == 0) ev.fail("expected at least one edge vector");
    if (s > static_cast<std::size_t>(limits.max_edges))
      ev.fail("at most " + std::to_string(limits.max_edges) + " edges per contact (--max-edges)");
    std::size_t edge_bits = 0;
    for (std::size_t i = 0; i < s; ++i) {
      RVec e = ev.at(i).vector(static_cast<std::size_t>(d));
      edge_bits = std::max(edge_bits, vector_bits(e));
      if (dot(e, ct.normal) <= 0)
        ev.at(i).fail("expected an edge vector with a positive component along the normal (a contact can only push)");
      ct.edge_vectors.push_back(std::move(e));
    }
    charge_number_work(meter, c, s, vector_bits(ct.position) + object_bits + edge_bits, n);
    ct.explicit_edges = true;
    ct.edges = static_cast<int>(s);
    ct.mu = -1;  // not defined for explicit edges; never used
  } else {
    ct.mu = c.has("mu") ? c.at("mu").number() : default_mu;
    if (ct.mu < 0) (c.has("mu") ? c.at("mu") : c).fail("expected a friction coefficient mu >= 0");
    ct.edges = c.has("edges") ? read_edges(c.at("edges"), limits) : default_edges;
    if (d == 2 && ct.edges != 2) (c.has("edges") ? c.at("edges") : c).fail("planar friction cones have exactly 2 edges");
    if (d == 3 && ct.edges < 3) (c.has("edges") ? c.at("edges") : c).fail("spatial friction pyramids need at least 3 edges");
    charge_number_work(meter, c, static_cast<std::size_t>(ct.edges),
                       vector_bits(ct.position) + object_bits + vector_bits(ct.normal) + number_bits(ct.mu), n);
    PyramidEdges pe = friction_pyramid(ct.normal, ct.mu, ct.edges, fit);
    ct.edge_vectors = std::move(pe.edges);
    ct.edge_construction = std::move(pe.construction);
  }
  read_contact_force_control(c, ct, d, limits);
  if (ct.kind == ContactKind::force_controlled) {
    // The joint data enter every point this contact adds to P.
    std::size_t joint_bits = vector_bits(ct.torque);
    for (const auto& x : ct.jacobian.data) joint_bits += number_bits(x);
    charge_number_work(meter, c, ct.edge_vectors.size(), joint_bits, n);
  }
  return ct;
}

void read_matrix_mode(const Reader& root, Model& m) {
  Reader mx = root.at("matrix");
  mx.expect_object({"W0", "W", "Q_known", "inertia", "inertia_factor"});
  Reader w0 = mx.at("W0");
  std::size_t rows = w0.array_size();
  if (rows == 0 || rows > 64) w0.fail("expected a matrix with 1 to 64 rows (one per wrench component)");
  m.matrix_W0 = w0.matrix(rows, 0);
  if (m.matrix_W0.cols > root.limits().max_generators) w0.fail("more than " + std::to_string(root.limits().max_generators) + " columns (--max-generators)");
  m.wrench_dim = static_cast<int>(rows);
  if (mx.has("W")) {
    m.matrix_W = mx.at("W").matrix(rows, 0);
    if (m.matrix_W->cols > root.limits().max_generators) mx.at("W").fail("more than " + std::to_string(root.limits().max_generators) + " columns (--max-generators)");
  }
  // No long-number work bound here (core/number_work.h): matrix mode builds
  // no pyramids and no wrenches, and its hull has its own exact-work budget
  // (6 x 600 columns of 1000-digit integers: stopped by it in 1.4 s, or
  // decided in 0.5 s as force closure).
  RVec q(rows);
  if (mx.has("Q_known")) q = mx.at("Q_known").vector(rows);
  m.known_wrenches.push_back({"Q_known", q});
  m.inertia = mx.has("inertia") ? read_inertia(mx.at("inertia"), rows) : RMat::identity(rows);
  if (mx.has("inertia_factor")) {
    RMat k = mx.at("inertia_factor").matrix(rows, rows);
    if (!(k.transposed() * k == m.inertia)) mx.at("inertia_factor").fail("expected K with K^T K equal to the inertia M exactly");
    m.inertia_factor = k;
  }
}

}  // namespace


Model parse_case(const std::string& text, const std::string& source, const InputLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    throw InputError(source, "", "file is larger than " + std::to_string(limits.max_file_bytes) + " bytes (--max-file-bytes)");
  json doc = parse_json_exact(text, source);
  Reader root(doc, "", source, limits);
  static const std::set<std::string> keys{"name", "description", "dimension", "object", "friction", "contacts",
                                          "external_wrenches", "matrix", "quality", "expected", "comment"};
  root.expect_object(keys);
  Model m;
  m.source = source;
  m.source_text = text;
  m.name = root.has("name") ? root.at("name").str() : source;
  if (root.has("description")) m.description = root.at("description").str();

  if (root.has("matrix")) {
    for (const char* k : {"dimension", "object", "friction", "contacts", "external_wrenches"})
      if (root.has(k)) root.at(k).fail("a matrix-mode case (\"matrix\") takes no geometry fields");
    if (root.has("quality"))
      root.at("quality").fail("a matrix-mode case takes no \"quality\" settings (matrix.W's columns are the wrenches as given; "
                              "torque_scale applies to contact moments)");
    m.matrix_mode = true;
    read_matrix_mode(root, m);
    return m;
  }

  long d = root.at("dimension").integer(2, 3);
  m.dimension = static_cast<int>(d);
  m.wrench_dim = d == 2 ? 3 : 6;
  std::size_t du = static_cast<std::size_t>(d), n = static_cast<std::size_t>(m.wrench_dim);

  // Object.
  m.center_of_mass = RVec(du);
  m.gravity_direction = RVec(du);
  m.gravity_direction[du - 1] = -1;
  m.weight = 0;
  m.inertia = RMat::identity(n);
  if (root.has("object")) {
    Reader o = root.at("object");
    static const std::set<std::string> keys{"center_of_mass", "reference_point", "weight", "gravity_direction",
                                            "inertia", "inertia_factor"};
    o.expect_object(keys);
    if (o.has("center_of_mass")) m.center_of_mass = o.at("center_of_mass").vector(du);
    m.reference_point = o.has("reference_point") ? o.at("reference_point").vector(du) : m.center_of_mass;
    if (o.has("weight")) m.weight = o.at("weight").number();
    if (m.weight < 0) o.at("weight").fail("expected a weight >= 0 (its direction is gravity_direction)");
    if (o.has("gravity_direction")) {
      m.gravity_direction = o.at("gravity_direction").vector(du);
      if (is_zero(m.gravity_direction)) o.at("gravity_direction").fail("expected a nonzero direction");
      if (!exact_sqrt(dot(m.gravity_direction, m.gravity_direction)))
        o.at("gravity_direction").fail("expected a direction of rational length (e.g. a unit or axis vector), so that the weight vector is exact");
    }
    if (o.has("inertia")) m.inertia = read_inertia(o.at("inertia"), n);
    if (o.has("inertia_factor")) {
      RMat k = o.at("inertia_factor").matrix(n, n);
      if (!(k.transposed() * k == m.inertia)) o.at("inertia_factor").fail("expected K with K^T K equal to the inertia M exactly");
      m.inertia_factor = k;
    }
  } else {
    m.reference_point = m.center_of_mass;
  }

  // Friction defaults.
  Rational mu = 0;
  int edges = d == 2 ? 2 : 4;
  if (root.has("friction")) {
    Reader f = root.at("friction");
    static const std::set<std::string> keys{"mu", "edges", "pyramid"};
    f.expect_object(keys);
    if (f.has("mu")) mu = f.at("mu").number();
    if (mu < 0) f.at("mu").fail("expected a friction coefficient mu >= 0");
    if (f.has("edges")) edges = read_edges(f.at("edges"), limits);
    if (d == 2 && edges != 2) f.at("edges").fail("planar friction cones have exactly 2 edges");
    if (d == 3 && edges < 3) f.at("edges").fail("spatial friction pyramids need at least 3 edges");
    if (f.has("pyramid")) {
      std::string p = f.at("pyramid").str();
      if (p == "inscribed") m.pyramid_fit = PyramidFit::inscribed;
      else if (p == "circumscribed") m.pyramid_fit = PyramidFit::circumscribed;
      else f.at("pyramid").fail("expected \"inscribed\" or \"circumscribed\"");
    }
  }

  // Gravity, then external wrenches.
  if (m.weight != 0) {
    Rational len = *exact_sqrt(dot(m.gravity_direction, m.gravity_direction));
    RVec force = (m.weight / len) * m.gravity_direction;
    m.known_wrenches.push_back({"gravity", contact_wrench(m, m.center_of_mass, force)});
  }
  if (root.has("external_wrenches")) {
    Reader ew = root.at("external_wrenches");
    for (std::size_t i = 0; i < ew.array_size(); ++i) {
      Reader w = ew.at(i);
      w.expect_object({"name", "wrench"});
      m.known_wrenches.push_back({w.has("name") ? w.at("name").str() : "external " + std::to_string(i),
                                  w.at("wrench").vector(n)});
    }
  }

  // Settings of the grasp and balance measures.
  if (root.has("quality")) {
    Reader qs = root.at("quality");
    qs.expect_object({"torque_scale"});
    if (qs.has("torque_scale")) {
      m.torque_scale = qs.at("torque_scale").number();
      if (m.torque_scale <= 0)
        qs.at("torque_scale").fail("expected a torque scale > 0 (the factor of the moments in the grasp wrenches)");
    }
  }

  // Contacts.
  Reader cs = root.at("contacts");
  std::size_t count = cs.array_size();
  if (count > limits.max_contacts)
    cs.fail("at most " + std::to_string(limits.max_contacts) + " contacts are supported (--max-contacts)");
  std::size_t generators = 0;
  std::set<std::string> names;
  NumberWorkMeter meter(limits.max_number_work);
  const std::size_t object_bits = vector_bits(m.reference_point);
  m.contacts.reserve(count);  // (count is within --max-contacts)
  for (std::size_t i = 0; i < count; ++i) {
    Contact ct = read_contact(cs.at(i), m.dimension, mu, edges, m.pyramid_fit, limits, meter, object_bits);
    if (!names.insert(ct.name).second) cs.at(i).at("name").fail("contact names must be unique; \"" + ct.name + "\" repeats");
    generators += ct.edge_vectors.size();
    if (generators > limits.max_generators)
      cs.fail("more than " + std::to_string(limits.max_generators) + " pyramid edges in total (--max-generators)");
    m.contacts.push_back(std::move(ct));
  }
  return m;
}

Model load_case(const std::string& path, const InputLimits& limits) {
  internal::InputBytes in = internal::read_input(path, limits.max_file_bytes);
  return parse_case(in.bytes, in.name, limits);
}

}  // namespace wrenchcert
