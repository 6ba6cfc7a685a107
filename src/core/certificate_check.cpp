// Certificate checker: rational arithmetic only (docs/certificates.md).
//
// Structure: small readers (malformed input, unknown fields -> InputError),
// one `require` (a claim that does not hold -> CertificateFailure), and one
// checker per kind of proof: membership (a point of P), ray (a direction of
// P's recession cone), valid inequality (a.Q <= b on all of P); the
// completeness of a facet list is certificate_completeness_check.cpp.  The
// verdict checks combine them.
#include "wrenchcert/certificate_check.h"

#include "core/certificate_completeness_check.h"
#include "core/certificate_reader.h"
#include "core/quality_certificate_check.h"
#include "core/small_int.h"
#include "wrenchcert/case_io.h"
#include "core/io.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

namespace wrenchcert {

// ---------------------------------------------------------------- SHA-256
std::string sha256_hex(const std::string& data) {
  static const std::uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
      0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
      0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
      0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
      0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
      0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  std::uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                        0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  // The whole blocks straight from `data`; only the tail (at most two
  // blocks with the padding and the length) is copied.
  const std::uint64_t bits = static_cast<std::uint64_t>(data.size()) * 8;
  const std::size_t whole = data.size() / 64 * 64;
  unsigned char tail[128] = {};
  const std::size_t rest = data.size() % 64;  // = data.size() - whole, visibly < 64
  for (std::size_t i = 0; i < rest; ++i) tail[i] = static_cast<unsigned char>(data[whole + i]);
  tail[rest] = 0x80;
  const std::size_t tail_size = rest + 1 + 8 <= 64 ? 64 : 128;
  for (int i = 0; i < 8; ++i) tail[tail_size - 1 - i] = static_cast<unsigned char>((bits >> (8 * i)) & 0xff);
  auto rotr = [](std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  auto block = [&](const unsigned char* p) {
    std::uint32_t w[64];
    for (int i = 0; i < 16; ++i) {
      w[i] = 0;
      for (int b = 0; b < 4; ++b) w[i] = (w[i] << 8) | p[4 * i + b];
    }
    for (int i = 16; i < 64; ++i) {
      std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      std::uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  };
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  for (std::size_t off = 0; off < whole; off += 64) block(bytes + off);
  for (std::size_t off = 0; off < tail_size; off += 64) block(tail + off);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::uint32_t x : h)
    for (int i = 28; i >= 0; i -= 4) out.push_back(hex[(x >> i) & 0xf]);
  return out;
}

namespace internal {

using json = nlohmann::json;

std::string show(const RVec& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + to_string(v[i]);
  return s + "]";
}

std::string pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

const json& CertificateReader::at(const json& node, const std::string& key, const std::string& path) const {
  if (!node.is_object() || !node.contains(key)) throw InputError(source, path, "expected a field \"" + key + "\"");
  return node[key];
}
std::string CertificateReader::text(const json& node, const std::string& path) const {
  if (!node.is_string()) throw InputError(source, path, "expected a string");
  return node.get<std::string>();
}
bool CertificateReader::boolean(const json& node, const std::string& path) const {
  if (!node.is_boolean()) throw InputError(source, path, "expected true or false");
  return node.get<bool>();
}
Rational CertificateReader::number(const json& node, const std::string& path) const {
  return read_rational(node, source, path, number_limits);
}
std::size_t CertificateReader::index(const json& node, const std::string& path, std::size_t bound) const {
  Rational x = number(node, path);
  if (x.get_den() != 1 || x < 0 || x >= Rational(static_cast<long>(bound)))
    throw InputError(source, path, "expected an index in [0, " + std::to_string(bound) + ")");
  return static_cast<std::size_t>(x.get_num().get_ui());
}
RVec CertificateReader::vec(const json& node, const std::string& path) const {
  if (!node.is_array()) throw InputError(source, path, "expected an array of numbers");
  RVec v;
  v.reserve(node.size());
  // An entry's pointer is built only for its message: read_rational's
  // messages do not depend on the path, so the rethrow says exactly what a
  // direct call with the entry's pointer would.
  for (std::size_t i = 0; i < node.size(); ++i) {
    try {
      v.push_back(read_rational(node[i], source, std::string(), number_limits));
    } catch (const InputError& e) {
      throw InputError(e.file(), path + "/" + std::to_string(i), e.expected());
    }
  }
  return v;
}
std::vector<RVec> CertificateReader::vecs(const json& node, const std::string& path) const {
  if (!node.is_array()) throw InputError(source, path, "expected an array of arrays of numbers");
  std::vector<RVec> v;
  for (std::size_t i = 0; i < node.size(); ++i) v.push_back(vec(node[i], path + "/" + std::to_string(i)));
  return v;
}
const json& CertificateReader::array(const json& node, const std::string& path) const {
  if (!node.is_array()) throw InputError(source, path, "expected an array");
  return node;
}
void CertificateReader::only(const json& node, const std::string& path, std::initializer_list<const char*> allowed) const {
  if (!node.is_object()) throw InputError(source, path, "expected an object");
  for (auto it = node.begin(); it != node.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw InputError(source, path + "/" + pointer_token(it.key()), "no such field here (allowed: " + list + ")");
  }
}

}  // namespace internal

namespace {

using json = nlohmann::json;
using internal::CertificateFailure;
using internal::CertificateReader;
using internal::require;
using internal::show;

std::string str(const Rational& q) { return to_string(q); }

// The messages of the checks below are built only when a check fails (they
// print exact values, which would cost more than the check itself).
void require_length(const RVec& v, std::size_t n, const std::string& claim, const std::string& what) {
  if (v.size() != n) [[unlikely]]
    internal::fail(claim, what + " has " + std::to_string(v.size()) + " entries, expected " + std::to_string(n));
}

void require_nonnegative(const RVec& v, const std::string& claim, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (sgn(v[i]) < 0) [[unlikely]]
      internal::fail(claim, what + "[" + std::to_string(i) + "] = " + str(v[i]) + " is negative");
}

using internal::ScaledVector;

struct Checker {
  const CertificateReader& rd;
  Model model;
  WrenchData data;
  std::vector<std::string> verified;
  bool z_exact = false;
  std::optional<std::size_t> proven_facet_count;

  std::size_t n() const { return static_cast<std::size_t>(data.n); }

  // The wrench data scaled to integers once (core/small_int.h), for the
  // many dot products of the witness checks: the free columns, the rows of
  // W (the free columns side by side), and W0's columns.
  std::vector<ScaledVector> free_scaled, w_rows, w0_scaled;
  void prepare() {
    free_scaled.clear();
    w_rows.clear();
    w0_scaled.clear();
    for (const auto& c : data.free) free_scaled.emplace_back(c.wrench);
    // W's rows as single vectors (one dot product per row of W k) only when
    // every column is in machine integers: a row's common denominator is the
    // lcm over all its columns, which for unrelated long-digit contacts is
    // the product of their denominators.  combination() falls back to a sum
    // over the nonzero k.
    bool columns_small = true;
    for (const auto& c : free_scaled) columns_small = columns_small && c.small();
    for (std::size_t r = 0; r < n() && columns_small; ++r) {
      RVec row(data.free.size());
      for (std::size_t i = 0; i < data.free.size(); ++i) row[i] = data.free[i].wrench[r];
      w_rows.emplace_back(row);
    }
    for (const auto& c : data.w0) w0_scaled.emplace_back(c.wrench);
  }

  // {point, k, k_parts}: k >= 0 (one per free column), k_j >= 0 with
  // A_j k_j = tau_j (0 if homogeneous), point = q_known + W k + sum GC_j k_j
  // (without q_known if homogeneous).  Returns the point.
  RVec combination(const json& node, const std::string& path, bool homogeneous, const char* point_key) {
    rd.only(node, path, {point_key, "k", "k_parts"});
    RVec point = rd.vec(rd.at(node, point_key, path), path + "/" + point_key);
    RVec k = rd.vec(rd.at(node, "k", path), path + "/k");
    std::vector<RVec> parts = rd.vecs(rd.at(node, "k_parts", path), path + "/k_parts");
    require_length(point, n(), path, point_key);
    require_length(k, data.free.size(), path, "k (one per free column)");
    require(parts.size() == data.force_controlled.size(), path,
            "k_parts has " + std::to_string(parts.size()) + " entries, expected one per force-controlled contact (" +
                std::to_string(data.force_controlled.size()) + ")");
    require_nonnegative(k, path + "/k", "k");
    RVec sum = homogeneous ? RVec(n()) : data.q_known;
    if (!k.empty() && w_rows.size() == n()) {  // (W k)_r as one exact dot product per row
      const ScaledVector ks(k);
      for (std::size_t r = 0; r < n(); ++r) sum[r] += internal::dot_exact(w_rows[r], ks);
    } else {
      for (std::size_t i = 0; i < k.size(); ++i)
        if (k[i] != 0)
          for (std::size_t r = 0; r < n(); ++r) sum[r] += k[i] * data.free[i].wrench[r];
    }
    for (std::size_t j = 0; j < parts.size(); ++j) {
      const ForceControlledPart& fc = data.force_controlled[j];
      const std::string pj = path + "/k_parts/" + std::to_string(j);
      require_length(parts[j], fc.A.cols, pj, "k_parts[" + std::to_string(j) + "]");
      require_nonnegative(parts[j], pj, "k_parts[" + std::to_string(j) + "]");
      RVec target = homogeneous ? RVec(fc.A.rows) : fc.tau;
      const RVec ak = fc.A * parts[j];
      if (ak != target) [[unlikely]]
        internal::fail(pj, "A_j k_j = " + show(ak) + " differs from " + show(target));
      sum = sum + fc.GC * parts[j];
    }
    if (sum != point) [[unlikely]]
      internal::fail(path, std::string("the combination gives ") + show(sum) + ", not the stated " + point_key + " " + show(point));
    return point;
  }
  RVec membership(const json& node, const std::string& path) { return combination(node, path, false, "point"); }
  RVec ray(const json& node, const std::string& path) { return combination(node, path, true, "direction"); }

  // {a, b, y}: a.r <= 0 for every free column r; GC_j^T a <= A_j^T y_j;
  // a.q_known + sum tau_j.y_j <= b.  Then a.Q <= b for every Q in P.
  // `extra`: further keys the caller reads itself.
  std::pair<RVec, Rational> valid_inequality(const json& node, const std::string& path, const char* extra = nullptr) {
    if (extra) rd.only(node, path, {"a", "b", "y", extra});
    else rd.only(node, path, {"a", "b", "y"});
    RVec a = rd.vec(rd.at(node, "a", path), path + "/a");
    Rational b = rd.number(rd.at(node, "b", path), path + "/b");
    std::vector<RVec> y = rd.vecs(rd.at(node, "y", path), path + "/y");
    require_length(a, n(), path, "a");
    require(y.size() == data.force_controlled.size(), path,
            "y has " + std::to_string(y.size()) + " entries, expected one per force-controlled contact");
    const ScaledVector as(a);
    for (std::size_t i = 0; i < data.free.size(); ++i)
      if (internal::dot_sign(as, free_scaled[i]) > 0) [[unlikely]]
        internal::fail(path + "/a", "a . r = " + str(dot(a, data.free[i].wrench)) + " > 0 for free column " + std::to_string(i));
    Rational bound = dot(a, data.q_known);
    for (std::size_t j = 0; j < y.size(); ++j) {
      const ForceControlledPart& fc = data.force_controlled[j];
      const std::string pj = path + "/y/" + std::to_string(j);
      require_length(y[j], fc.A.rows, pj, "y[" + std::to_string(j) + "]");
      RVec lhs = transpose_times(fc.GC, a), rhs = transpose_times(fc.A, y[j]);
      for (std::size_t e = 0; e < lhs.size(); ++e)
        if (lhs[e] > rhs[e]) [[unlikely]]
          internal::fail(pj, "(GC_j^T a)[" + std::to_string(e) + "] = " + str(lhs[e]) + " exceeds (A_j^T y_j)[" +
                                 std::to_string(e) + "] = " + str(rhs[e]));
      bound += dot(fc.tau, y[j]);
    }
    if (bound > b) [[unlikely]]
      internal::fail(path + "/b", "a . q_known + sum tau_j . y_j = " + str(bound) + " exceeds b = " + str(b));
    return {a, b};
  }

  // K: n x n; checked against M when it must be the inertia factor.
  RMat factor(const json& node, const std::string& path, bool must_factor_inertia) {
    std::vector<RVec> rows = rd.vecs(node, path);
    require(rows.size() == n(), path, "K must have n rows");
    RMat K(n(), n());
    for (std::size_t r = 0; r < n(); ++r) {
      require_length(rows[r], n(), path, "a row of K");
      for (std::size_t c = 0; c < n(); ++c) K(r, c) = rows[r][c];
    }
    require(determinant(K) != 0, path, "K is singular");
    if (must_factor_inertia) {
      require(K.transposed() * K == model.inertia, path, "K^T K differs from the inertia M");
      if (model.inertia_factor) require(K == *model.inertia_factor, path, "K differs from the case's inertia_factor");
    }
    return K;
  }

  // by_contact re-derived from k: per contact (file order) with a nonzero
  // share, its W0 entries of k and its force f = C k = sum k_e c_e (geometry
  // mode; empty in matrix mode, where W0 has no contacts).
  void by_contact(const json& node, const std::string& path, const RVec& k) {
    const json& by = rd.array(node, path);
    std::size_t next = 0;
    if (!model.matrix_mode) {
      for (std::size_t c = 0; c < model.contacts.size(); ++c) {
        const Contact& ct = model.contacts[c];
        RVec share, force(static_cast<std::size_t>(model.dimension));
        bool any = false;
        for (std::size_t j = 0; j < data.w0.size(); ++j)
          if (data.w0[j].contact == static_cast<int>(c)) {
            share.push_back(k[j]);
            force = force + k[j] * ct.edge_vectors[static_cast<std::size_t>(data.w0[j].edge)];
            any = any || k[j] != 0;
          }
        if (!any) continue;
        const std::string pe = path + "/" + std::to_string(next);
        require(next < by.size(), path, "contact " + std::to_string(c) + " (" + ct.name + ") has a nonzero share but no entry");
        const json& e = by[next++];
        rd.only(e, pe, {"contact", "name", "k", "force"});
        require(rd.number(rd.at(e, "contact", pe), pe + "/contact") == Rational(static_cast<long>(c)), pe + "/contact",
                "expected contact " + std::to_string(c) + ", the next contact with a nonzero share of k");
        require(rd.text(rd.at(e, "name", pe), pe + "/name") == ct.name, pe + "/name",
                "contact " + std::to_string(c) + " is named \"" + ct.name + "\"");
        require(rd.vec(rd.at(e, "k", pe), pe + "/k") == share, pe + "/k", "its entries of k are " + show(share));
        require(rd.vec(rd.at(e, "force", pe), pe + "/force") == force, pe + "/force", "f = C k = " + show(force));
      }
    }
    require(next == by.size(), path + "/" + std::to_string(next), "an entry for a contact without a nonzero share of k");
  }

  void internal_force(const json& node) {
    const std::string path = "/internal_force";
    std::string verdict = rd.text(rd.at(node, "verdict", path), path + "/verdict");
    const std::size_t m = data.w0.size();
    if (verdict == "may") {
      rd.only(node, path, {"verdict", "k", "by_contact"});
      RVec k = rd.vec(rd.at(node, "k", path), path + "/k");
      require_length(k, m, path + "/k", "k (one per W0 column)");
      require_nonnegative(k, path + "/k", "k");
      RVec sum(n());
      for (std::size_t j = 0; j < m; ++j) sum = sum + k[j] * data.w0[j].wrench;
      require(!is_zero(k), path + "/k", "k is zero");
      require(is_zero(sum), path + "/k", "W0 k = " + show(sum) + " is not zero");
      by_contact(rd.at(node, "by_contact", path), path + "/by_contact", k);
      verified.push_back("internal force may be generated: k >= 0, k != 0, W0 k = 0 (" + std::to_string(m) +
                         " columns); by_contact re-derived from k");
    } else if (verdict == "never") {
      rd.only(node, path, {"verdict", "y"});
      RVec y = rd.vec(rd.at(node, "y", path), path + "/y");
      require_length(y, n(), path + "/y", "y");
      const ScaledVector ys(y);
      for (std::size_t j = 0; j < m; ++j)
        if (internal::dot_sign(ys, w0_scaled[j]) <= 0) [[unlikely]]
          internal::fail(path + "/y", "y . w = " + str(dot(y, data.w0[j].wrench)) + " <= 0 for W0 column " + std::to_string(j));
      verified.push_back("internal force never generated: y . w > 0 for all " + std::to_string(m) + " W0 columns (Gordan)");
    } else {
      throw InputError(rd.source, path + "/verdict", "expected \"may\" or \"never\"");
    }
  }

  // The claim block {"sign", "squared"?, "infinite"?, "bound"?}.
  struct Claim {
    int sign = 0;
    bool infinite = false;
    std::optional<Rational> squared;
    std::string bound;
  };
  Claim claim(const json& node, const std::string& path) {
    rd.only(node, path, {"sign", "squared", "infinite", "bound"});
    Claim c;
    Rational sg = rd.number(rd.at(node, "sign", path), path + "/sign");
    if (sg != 0 && sg != 1 && sg != -1) throw InputError(rd.source, path + "/sign", "expected -1, 0 or 1");
    c.sign = sgn(sg);
    if (node.contains("infinite")) {
      c.infinite = rd.boolean(node["infinite"], path + "/infinite");
      require(c.infinite, path + "/infinite", "\"infinite\": false is not a claim (leave it out)");
      require(!node.contains("squared"), path + "/squared", "an infinite measure has no square");
    }
    if (node.contains("squared")) c.squared = rd.number(node["squared"], path + "/squared");
    if (node.contains("bound")) c.bound = rd.text(node["bound"], path + "/bound");
    return c;
  }

  void stable(const json& s, const Claim& z, const Claim& z1) {
    const std::string p = "/stability";
    require(z.sign == 1 && z1.sign == 1, p + "/z/sign", "verdict stable needs z and z1 signs +1");
    require(z1.bound.empty(), p + "/z1/bound", "z1 is proven exactly or not claimed; it has no bound");
    if (z.infinite) {  // P = R^n: a point of P and every +-e_i in the recession cone
      rd.only(s, p, {"verdict", "z", "z1", "point", "directions"});
      require(z1.infinite, p + "/z1/infinite", "z infinite but z1 not");
      require(z.bound.empty(), p + "/z/bound", "z = +inf is proven exactly; it has no bound");
      membership(rd.at(s, "point", p), p + "/point");
      const json& dirs = rd.array(rd.at(s, "directions", p), p + "/directions");
      require(dirs.size() == 2 * n(), p + "/directions", "expected 2n directions (+e_1, -e_1, +e_2, ...)");
      for (std::size_t i = 0; i < 2 * n(); ++i) {
        RVec e(n());
        e[i / 2] = i % 2 ? -1 : 1;
        const std::string pi = p + "/directions/" + std::to_string(i);
        require(ray(dirs[i], pi) == e, pi, "direction is not " + show(e));
      }
      z_exact = true;
      verified.push_back("P is all of wrench space: a point of P and +-e_i for every i in its recession cone; z = z1 = +inf");
      return;
    }
    rd.only(s, p, {"verdict", "z", "z1", "cross_polytope", "nearest_facet", "completeness"});
    require(!z1.infinite, p + "/z1/infinite", "z finite but z1 infinite");
    // The origin is interior: the cross-polytope conv{+-t l_i} (l_i = K e_i, K nonsingular, t > 0) lies in P.
    const std::string pc = p + "/cross_polytope";
    const json& cp = rd.at(s, "cross_polytope", p);
    rd.only(cp, pc, {"certifies_z1", "K", "t", "vertices", "binding_facet"});
    const bool certifies_z1 = rd.boolean(rd.at(cp, "certifies_z1", pc), pc + "/certifies_z1");
    RMat K = factor(rd.at(cp, "K", pc), pc + "/K", certifies_z1);
    Rational t = rd.number(rd.at(cp, "t", pc), pc + "/t");
    require(t > 0, pc + "/t", "t must be positive");
    const json& verts = rd.array(rd.at(cp, "vertices", pc), pc + "/vertices");
    require(verts.size() == 2 * n(), pc + "/vertices", "expected 2n vertices (+t l_1, -t l_1, +t l_2, ...)");
    for (std::size_t i = 0; i < 2 * n(); ++i) {
      RVec v = Rational(i % 2 ? -t : t) * K.column(i / 2);
      const std::string pi = pc + "/vertices/" + std::to_string(i);
      require(membership(verts[i], pi) == v, pi, "vertex is not " + show(v));
    }
    // z1 <= t: some vertex of the cross-polytope of any t' > t leaves this valid inequality.
    auto [a1, b1] = valid_inequality(rd.at(cp, "binding_facet", pc), pc + "/binding_facet");
    Rational most = 0;
    for (std::size_t i = 0; i < n(); ++i) {
      Rational v = dot(a1, K.column(i));
      if (abs(v) > most) most = abs(v);
    }
    require(most > 0 && b1 == t * most, pc + "/binding_facet", "b differs from t * max_i |a . l_i|");
    if (certifies_z1) {
      require(z1.squared && *z1.squared == t * t, p + "/z1/squared", "z1^2 differs from t^2 = " + str(t * t));
      verified.push_back("stable: z1 = " + str(t) + " exactly (2n cross-polytope vertices in P, binding facet valid)");
    } else {
      require(!z1.squared, p + "/z1/squared", "z1^2 is claimed but the cross-polytope does not use the inertia factor");
      verified.push_back("stable: the origin is interior (cross-polytope of radius " + str(t) + " in P); z1 not certified");
    }
    // z <= b / sqrt(a^T M a) for one valid inequality with b > 0.
    auto [a, b] = valid_inequality(rd.at(s, "nearest_facet", p), p + "/nearest_facet");
    require(b > 0, p + "/nearest_facet/b", "b must be positive");
    Rational zz = b * b / dot(a, model.inertia * a);
    require(z.squared && *z.squared == zz, p + "/z/squared", "z^2 differs from b^2/(a^T M a) = " + str(zz));
    if (!s.contains("completeness")) {
      require(z.bound == "upper", p + "/z/bound",
              "without a completeness proof only an upper bound on z is certified (\"bound\": \"upper\")");
      verified.push_back("stable: z^2 <= " + str(zz) + " (valid inequality of the nearest facet; no completeness proof)");
      return;
    }
    // z >= min over all facets of b / sqrt(a^T M a): the list is every facet of P.
    require(z.bound.empty(), p + "/z/bound", "the completeness proof makes z exact: no \"bound\"");
    const std::string pf = p + "/completeness";
    internal::WitnessCheckers w;
    w.membership = [this](const json& nd, const std::string& pt) { return membership(nd, pt); };
    w.ray = [this](const json& nd, const std::string& pt) { return ray(nd, pt); };
    w.valid_inequality = [this](const json& nd, const std::string& pt, const char* extra) {
      return valid_inequality(nd, pt, extra);
    };
    internal::ProvenFacets pf_out = internal::check_completeness(rd.at(s, "completeness", p), pf, rd, data, w);
    {
      // z^2 <= b^2 / (a^T M a) for every listed facet, in integers: with
      // M = Mi / lm and a = A / Da, z^2 (A^T Mi A) <= b^2 Da^2 lm.
      const std::size_t N = n();
      Integer lm = 1;
      for (const auto& x : model.inertia.data) mpz_lcm(lm.get_mpz_t(), lm.get_mpz_t(), x.get_den().get_mpz_t());
      std::vector<Integer> mi(N * N);
      for (std::size_t k = 0; k < N * N; ++k) mi[k] = model.inertia.data[k].get_num() * (lm / model.inertia.data[k].get_den());
      Integer q, t, lhs, rhs;
      for (std::size_t f = 0; f < pf_out.facets.size(); ++f) {
        const auto& [af, bf] = pf_out.facets[f];
        const ScaledVector as(af);
        const auto& A = as.numerators();
        q = 0;
        for (std::size_t r = 0; r < N; ++r) {
          if (sgn(A[r]) == 0) continue;
          t = 0;
          for (std::size_t c = 0; c < N; ++c) mpz_addmul(t.get_mpz_t(), mi[r * N + c].get_mpz_t(), A[c].get_mpz_t());
          mpz_addmul(q.get_mpz_t(), A[r].get_mpz_t(), t.get_mpz_t());
        }
        lhs = z.squared->get_num() * q * bf.get_den() * bf.get_den();
        rhs = bf.get_num() * bf.get_num() * z.squared->get_den() * as.denominator() * as.denominator() * lm;
        if (lhs > rhs) [[unlikely]] {
          const Rational d2 = bf * bf / dot(af, model.inertia * af);
          internal::fail(pf + "/facets/" + std::to_string(f),
                         "this facet is nearer than z: b^2/(a^T M a) = " + str(d2) + " < z^2 = " + str(*z.squared));
        }
      }
    }
    z_exact = true;
    proven_facet_count = pf_out.facets.size();
    verified.push_back("stable: the " + std::to_string(pf_out.facets.size()) + " listed facets are all the facets of P (" +
                       std::to_string(pf_out.generators) + " generators, lineality " + std::to_string(pf_out.lineality) +
                       (pf_out.face_at_infinity ? ", face at infinity" : "") + "; ridge closure)");
    verified.push_back("stable: z = sqrt(" + str(zz) + ") exactly (nearest facet, and no listed facet nearer)");
  }

  void unstable(const json& s, const Claim& z, const Claim& z1) {
    const std::string p = "/stability";
    rd.only(s, p, {"verdict", "z", "z1", "origin", "supporting"});
    require(z.sign == 0 && z1.sign == 0 && z.squared == Rational(0) && z1.squared == Rational(0), p + "/z",
            "unstable equilibrium needs z = z1 = 0");
    require(is_zero(membership(rd.at(s, "origin", p), p + "/origin")), p + "/origin/point", "expected the origin");
    const json& sup = rd.array(rd.at(s, "supporting", p), p + "/supporting");
    require(!sup.empty(), p + "/supporting", "expected at least one supporting inequality");
    for (std::size_t i = 0; i < sup.size(); ++i) {
      const std::string pi = p + "/supporting/" + std::to_string(i);
      auto [a, b] = valid_inequality(sup[i], pi);
      require(!is_zero(a) && b == 0, pi, "a supporting inequality needs a != 0 and b = 0");
    }
    z_exact = true;
    verified.push_back("unstable equilibrium: the origin is in P and on a valid inequality a.Q <= 0; z = z1 = 0");
  }

  void non_equilibrium(const json& s, const Claim& z, const Claim& z1) {
    const std::string p = "/stability";
    rd.only(s, p, {"verdict", "z", "z1", "nearest_point", "separating", "z1_proof"});
    require(z.sign == -1 && z1.sign == -1, p + "/z/sign", "non-equilibrium needs z and z1 signs -1");
    RVec q = membership(rd.at(s, "nearest_point", p), p + "/nearest_point");
    RVec mq = inverse(model.inertia) * q;
    Rational c = dot(q, mq);
    auto [a, b] = valid_inequality(rd.at(s, "separating", p), p + "/separating");
    require(a == Rational(-1) * mq && b == -c, p + "/separating", "expected a = -M^-1 Q*, b = -Q*^T M^-1 Q*");
    require(c > 0, p + "/nearest_point", "Q* = 0 is not outside");
    require(z.squared && *z.squared == c, p + "/z/squared", "z^2 differs from Q*^T M^-1 Q* = " + str(c));
    z_exact = true;
    verified.push_back("non-equilibrium: z = -sqrt(" + str(c) + ") exactly (nearest point in P, separating inequality)");
    if (!s.contains("z1_proof")) {
      require(!z1.squared, p + "/z1/squared", "z1^2 is claimed without a z1_proof");
      return;
    }
    const std::string pz = p + "/z1_proof";
    const json& zp = s["z1_proof"];
    rd.only(zp, pz, {"K", "point", "s", "separating"});
    RMat Kinv = inverse(factor(rd.at(zp, "K", pz), pz + "/K", true));
    RVec q1 = membership(rd.at(zp, "point", pz), pz + "/point");
    Rational v = 0;
    for (const auto& x : Kinv * q1) v += abs(x);
    RVec sv = rd.vec(rd.at(zp, "s", pz), pz + "/s");
    require_length(sv, n(), pz + "/s", "s");
    for (const auto& x : sv) require(abs(x) <= 1, pz + "/s", "|s_i| > 1");
    auto [a1, b1] = valid_inequality(rd.at(zp, "separating", pz), pz + "/separating");
    require(a1 == Rational(-1) * transpose_times(Kinv, sv) && b1 == -v, pz + "/separating",
            "expected a = -K^-T s, b = -|K^-1 Q1|_1");
    require(z1.squared && *z1.squared == v * v, p + "/z1/squared", "z1^2 differs from |K^-1 Q1|_1^2 = " + str(v * v));
    verified.push_back("non-equilibrium: z1 = -" + str(v) + " exactly (point in P, dual |s|_inf <= 1)");
  }

  void infeasible(const json& s) {
    const std::string p = "/stability";
    rd.only(s, p, {"verdict", "contact", "contact_name", "farkas_y"});
    Rational ci = rd.number(rd.at(s, "contact", p), p + "/contact");
    const ForceControlledPart* part = nullptr;
    for (const auto& fc : data.force_controlled)
      if (Rational(fc.contact) == ci) part = &fc;
    require(part != nullptr, p + "/contact", "not a force-controlled contact");
    const std::string& name = model.contacts[static_cast<std::size_t>(part->contact)].name;
    require(rd.text(rd.at(s, "contact_name", p), p + "/contact_name") == name, p + "/contact_name",
            "contact " + std::to_string(part->contact) + " is named \"" + name + "\"");
    RVec y = rd.vec(rd.at(s, "farkas_y", p), p + "/farkas_y");
    require_length(y, part->A.rows, p + "/farkas_y", "farkas_y");
    RVec aty = transpose_times(part->A, y);
    require_nonnegative(aty, p + "/farkas_y", "A_j^T y");
    require(dot(part->tau, y) < 0, p + "/farkas_y", "tau_j . y = " + str(dot(part->tau, y)) + " is not negative");
    z_exact = true;
    verified.push_back("infeasible: contact " + name + " cannot realise its torques (Farkas: A^T y >= 0, tau . y < 0)");
  }

  void stability(const json& s) {
    const std::string p = "/stability";
    std::string verdict = rd.text(rd.at(s, "verdict", p), p + "/verdict");
    if (verdict == "infeasible") return infeasible(s);
    Claim z = claim(rd.at(s, "z", p), p + "/z"), z1 = claim(rd.at(s, "z1", p), p + "/z1");
    if (verdict == "stable") return stable(s, z, z1);
    require(!z.infinite && !z1.infinite, p + "/z", "only a stable verdict has an infinite measure");
    require(z.bound.empty() && z1.bound.empty(), p + "/z/bound", "only a stable verdict's z may be a bound");
    if (verdict == "unstable_equilibrium") return unstable(s, z, z1);
    if (verdict == "non_equilibrium") return non_equilibrium(s, z, z1);
    throw InputError(rd.source, p + "/verdict", "expected stable, unstable_equilibrium, non_equilibrium or infeasible");
  }
};

CertificateCheck failed(std::string claim, std::string message) {
  CertificateCheck out;
  out.ok = false;
  out.failed_claim = std::move(claim);
  out.message = std::move(message);
  return out;
}

struct CaseFile {
  const std::string& text;
  const std::string& path;
};

// What a checked certificate proves, for the claims of a reference file.
struct Proven {
  std::optional<std::size_t> facet_count;
  std::optional<internal::ProvenQuality> quality;
};

CertificateCheck check_plain(const json& cert, const std::string& source, const InputLimits& limits,
                             const CaseFile* case_file, const std::string& case_source_suffix,
                             Proven* proven = nullptr) {
  CertificateReader rd{source, limits};
  rd.number_limits.max_number_digits = std::max<std::size_t>(100000, limits.max_number_digits);
  if (!cert.is_object() || rd.text(rd.at(cert, "format", ""), "/format") != "wrenchcert-certificate")
    throw InputError(source, "/format", "expected \"wrenchcert-certificate\"");
  if (rd.number(rd.at(cert, "format_version", ""), "/format_version") != kCertificateFormatVersion)
    throw InputError(source, "/format_version",
                     "expected format version " + std::to_string(kCertificateFormatVersion) +
                         " (the only version this checker knows)");
  rd.only(cert, "", {"format", "format_version", "tool_version", "case", "internal_force", "stability", "quality"});
  if (cert.contains("tool_version")) rd.text(cert["tool_version"], "/tool_version");  // informational
  const json& cs = rd.at(cert, "case", "");
  rd.only(cs, "/case", {"source", "text", "sha256"});
  if (cs.contains("source")) rd.text(cs["source"], "/case/source");  // informational
  const std::string text = rd.text(rd.at(cs, "text", "/case"), "/case/text");
  const std::string hash = rd.text(rd.at(cs, "sha256", "/case"), "/case/sha256");
  CertificateCheck out;
  try {
    if (case_file) {
      // Bound to a file on disk: its bytes hash to the stated SHA-256, and it
      // parses to the same JSON document as the embedded text.
      const std::string file_hash = sha256_hex(case_file->text);
      require(file_hash == hash, "/case",
              "the case file " + case_file->path + " has SHA-256 " + file_hash + ", the certificate states " + hash);
      bool same = false;
      try {
        same = parse_json_exact(case_file->text, case_file->path) == parse_json_exact(text, source + "#/case/text");
      } catch (const InputError&) {
        same = false;
      }
      require(same, "/case", "the case file " + case_file->path + " does not parse to the embedded case");
    }
    require(sha256_hex(text) == hash, "/case/sha256", "the SHA-256 of the embedded case text is " + sha256_hex(text));
    Checker ck{rd, parse_case(text, source + "#" + case_source_suffix + "/case/text", limits), {}, {}, false, std::nullopt, {}, {}, {}};
    ck.data = wrench_data(ck.model);
    ck.prepare();
    ck.verified.push_back("case \"" + ck.model.name + "\": SHA-256 " + hash.substr(0, 16) + "... matches the embedded text" +
                          (case_file ? " and the case file " + case_file->path : ""));
    ck.internal_force(rd.at(cert, "internal_force", ""));
    if (ck.data.has_stability) ck.stability(rd.at(cert, "stability", ""));
    else require(!cert.contains("stability"), "/stability", "the case has no stability data (matrix mode without W)");
    std::optional<internal::ProvenQuality> quality;
    if (cert.contains("quality")) {
      // P' = P without gravity (the support region's base) has its own witnesses.
      Checker base{rd, ck.model, internal::without_gravity(ck.model, ck.data), {}, false, std::nullopt, {}, {}, {}};
      base.prepare();
      internal::QualityCheckInput qi{ck.model, ck.data, base.data, {}};
      qi.base.membership = [&base](const json& nd, const std::string& pt) { return base.membership(nd, pt); };
      qi.base.ray = [&base](const json& nd, const std::string& pt) { return base.ray(nd, pt); };
      qi.base.valid_inequality = [&base](const json& nd, const std::string& pt, const char* extra) {
        return base.valid_inequality(nd, pt, extra);
      };
      quality = internal::check_quality(cert["quality"], "/quality", rd, qi, ck.verified);
    }
    out.ok = true;
    out.verified = std::move(ck.verified);
    out.z_exact = ck.z_exact || !ck.data.has_stability;
    if (proven) {
      proven->facet_count = ck.proven_facet_count;
      proven->quality = std::move(quality);
    }
  } catch (const CertificateFailure& f) {
    out = failed(f.claim, f.message);
  }
  out.case_binding = case_file ? CaseBinding::case_file : CaseBinding::embedded_only;
  if (case_file) out.case_file = case_file->path;
  return out;
}

std::uint64_t fnv1a64(const std::string& bytes) {  // docs/crosscheck.md: case_hash of a reference
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// The reference's grasp and balance measures (its object "quality" and their
// quantities, docs/crosscheck.md) against what the certificate's quality
// block proves; returns the sentence for the report (what was compared, what
// is not certified).  The decimals, exact texts and notes are not compared.
std::string reference_quality(const CertificateReader& rd, const json& o, const json& q,
                              const std::optional<internal::ProvenQuality>& pq) {
  const std::string po = "/quality";
  rd.only(o, po, {"torque_scale", "force_closure", "epsilon_l1", "epsilon_linf", "volume_l1", "generator_margin",
                  "support_region"});
  if (!pq) return "the grasp and balance measures (quality) are not certified: the certificate has no quality block";
  std::vector<std::string> compared, unproven{"volume_l1"};
  auto unavailable = [&](const json& node) { return node.is_object() && node.contains("unavailable"); };
  auto qpath = [](const std::string& k) { return "/quantities/" + internal::pointer_token(k); };
  require(rd.number(rd.at(o, "torque_scale", po), po + "/torque_scale") == pq->torque_scale, po + "/torque_scale",
          "the certificate proves torque scale " + to_string(pq->torque_scale));
  {  // force closure
    const json& f = rd.at(o, "force_closure", po);
    if (pq->force_closure) {
      require(f.is_boolean() && f.get<bool>() == *pq->force_closure, po + "/force_closure",
              std::string("the certificate proves force closure ") + (*pq->force_closure ? "true" : "false"));
      const char* want = *pq->force_closure ? "true" : "false";
      require(q.contains("force_closure") && q["force_closure"] == want, qpath("force_closure"),
              std::string("the certificate proves ") + want);
      compared.push_back("force_closure");
    } else {
      unproven.push_back("force_closure");
    }
  }
  for (auto [key, e] : {std::pair{std::string("epsilon_l1"), &pq->epsilon_l1}, std::pair{std::string("epsilon_linf"), &pq->epsilon_linf}}) {
    const json& node = rd.at(o, key, po);
    const std::string pk = po + "/" + key;
    if (!*e) {
      unproven.push_back(key);
      continue;
    }
    require(!unavailable(node), pk, "the certificate proves this measure");
    rd.only(node, pk, {"sign", "exact", "squared", "decimal", "note"});
    require(rd.number(rd.at(node, "sign", pk), pk + "/sign") == (*e)->sign, pk + "/sign",
            "the certificate proves sign " + std::to_string((*e)->sign));
    require(rd.number(rd.at(node, "squared", pk), pk + "/squared") == (*e)->squared, pk + "/squared",
            "the certificate proves epsilon^2 = " + to_string((*e)->squared));
    const std::string qk = key + "_squared";
    require(q.contains(qk) && rd.number(q[qk], qpath(qk)) == (*e)->squared, qpath(qk),
            "the certificate proves " + to_string((*e)->squared));
    compared.push_back(key);
  }
  {  // generator margin
    const json& node = rd.at(o, "generator_margin", po);
    const std::string pk = po + "/generator_margin";
    if (pq->generator_margin) {
      require(!unavailable(node), pk, "the certificate proves this measure");
      rd.only(node, pk, {"exact", "decimal"});
      const auto& g = *pq->generator_margin;
      const std::string want = g.status == "finite" ? to_string(g.t) : g.status == "unbounded" ? "inf" : "infeasible";
      // "inf", "infeasible" or the exact t.
      auto same = [&](const json& node, const std::string& at) {
        const std::string text = rd.text(node, at);
        if (g.status != "finite") return text == want;
        const auto t = parse_rational(text);
        return t && *t == g.t;
      };
      require(same(rd.at(node, "exact", pk), pk + "/exact"), pk + "/exact", "the certificate proves " + want);
      require(same(rd.at(q, "generator_margin", "/quantities"), qpath("generator_margin")), qpath("generator_margin"),
              "the certificate proves " + want);
      compared.push_back("generator_margin");
    } else {
      unproven.push_back("generator_margin");
    }
  }
  {  // support region
    const json& node = rd.at(o, "support_region", po);
    const std::string pk = po + "/support_region";
    if (pq->support_region) {
      require(!unavailable(node), pk, "the certificate proves this measure");
      rd.only(node, pk, {"kind", "axes", "vertices", "rays"});
      const auto& r = *pq->support_region;
      require(rd.text(rd.at(node, "kind", pk), pk + "/kind") == r.kind, pk + "/kind", "the certificate proves " + r.kind);
      json axes = json::array();
      for (int a : r.axes) axes.push_back(a == 0 ? "x" : a == 1 ? "y" : "z");
      require(rd.at(node, "axes", pk) == axes, pk + "/axes", "the certificate proves the axes " + axes.dump());
      require(rd.vecs(rd.at(node, "vertices", pk), pk + "/vertices") == r.vertices, pk + "/vertices",
              "the certificate proves other vertices");
      require(rd.vecs(rd.at(node, "rays", pk), pk + "/rays") == r.rays, pk + "/rays", "the certificate proves other rays");
      require(rd.number(rd.at(q, "support_region.vertex_count", "/quantities"), qpath("support_region.vertex_count")) ==
                  Rational(static_cast<long>(r.vertices.size())),
              qpath("support_region.vertex_count"),
              "the certificate proves " + std::to_string(r.vertices.size()) + " vertices");
      compared.push_back("support_region");
    } else {
      unproven.push_back("support_region");
    }
  }
  std::string s = "grasp and balance measures matching the certificate: ";
  for (std::size_t i = 0; i < compared.size(); ++i) s += (i ? ", " : "") + compared[i];
  if (compared.empty()) s += "none";
  s += "; not certified: ";
  for (std::size_t i = 0; i < unproven.size(); ++i) s += (i ? ", " : "") + unproven[i];
  return s;
}

// A reference file (docs/crosscheck.md): its embedded certificate is checked,
// and the reference's own verdicts and exact values must equal what it proves.
CertificateCheck check_reference(const json& ref, const std::string& source, const InputLimits& limits,
                                 const CaseFile* case_file) {
  CertificateReader rd{source, limits};
  if (rd.number(rd.at(ref, "format_version", ""), "/format_version") != 1)
    throw InputError(source, "/format_version", "expected reference format version 1");
  rd.only(ref, "", {"format", "format_version", "tool_version", "case", "case_name", "case_hash", "stability", "facets",
                    "internal_force", "quantities", "quality", "certificate"});
  const json& cert = rd.at(ref, "certificate", "");
  Proven proven;
  CertificateCheck out;
  try {  // pointers into the embedded certificate are re-rooted at /certificate
    out = check_plain(cert, source, limits, case_file, "/certificate", &proven);
  } catch (const InputError& e) {
    if (e.file() != source) throw;  // inside the embedded case text: already named by file
    throw InputError(e.file(), "/certificate" + e.json_path(), e.expected());
  }
  if (!out.ok) {
    out.failed_claim = "/certificate" + out.failed_claim;
    out.reference = true;
    return out;
  }
  out.reference = true;
  try {
    const std::string text = cert["case"]["text"].get<std::string>();
    const json& ch = rd.at(ref, "case_hash", "");
    rd.only(ch, "/case_hash", {"algorithm", "hex", "bytes"});
    require(rd.text(rd.at(ch, "algorithm", "/case_hash"), "/case_hash/algorithm") == "fnv1a-64", "/case_hash/algorithm",
            "expected fnv1a-64");
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
    require(rd.text(rd.at(ch, "hex", "/case_hash"), "/case_hash/hex") == buf, "/case_hash/hex",
            std::string("the FNV-1a 64 of the certificate's case text is ") + buf);
    require(rd.number(rd.at(ch, "bytes", "/case_hash"), "/case_hash/bytes") == Rational(static_cast<long>(text.size())),
            "/case_hash/bytes", "the certificate's case text has " + std::to_string(text.size()) + " bytes");
    const Model model = parse_case(text, source + "#/certificate/case/text", limits);
    require(rd.text(rd.at(ref, "case_name", ""), "/case_name") == model.name, "/case_name",
            "the certificate's case is named \"" + model.name + "\"");
    const std::string iv = cert["internal_force"]["verdict"].get<std::string>();
    const json& ri = rd.at(ref, "internal_force", "");
    rd.only(ri, "/internal_force", {"verdict"});
    require(rd.text(rd.at(ri, "verdict", "/internal_force"), "/internal_force/verdict") == iv, "/internal_force/verdict",
            "the certificate proves " + iv);
    const std::optional<std::size_t>& facet_count = proven.facet_count;
    const json& q = rd.at(ref, "quantities", "");
    // The grasp and balance measures (docs/crosscheck.md#reference-files):
    // those the certificate proves are compared below.
    rd.only(q, "/quantities", {"stability.verdict", "z", "z_squared", "z1", "z1_squared", "facets", "internal_force.verdict",
                               "force_closure", "epsilon_l1", "epsilon_l1_squared", "epsilon_linf", "epsilon_linf_squared",
                               "volume_l1", "generator_margin", "support_region.vertex_count"});
    require(rd.text(rd.at(q, "internal_force.verdict", "/quantities"), "/quantities/internal_force.verdict") == iv,
            "/quantities/internal_force.verdict", "the certificate proves " + iv);
    if (cert.contains("stability")) {
      const json& cs = cert["stability"];
      const std::string sv = cs["verdict"].get<std::string>();
      require(rd.text(rd.at(rd.at(ref, "stability", ""), "verdict", "/stability"), "/stability/verdict") == sv,
              "/stability/verdict", "the certificate proves " + sv);
      require(rd.text(rd.at(q, "stability.verdict", "/quantities"), "/quantities/stability.verdict") == sv,
              "/quantities/stability.verdict", "the certificate proves " + sv);
      // Exact squares the certificate proves (z only when not a bound).
      for (auto [key, qk] : {std::pair{"z", "z_squared"}, std::pair{"z1", "z1_squared"}}) {
        if (!cs.contains(key) || !q.contains(qk)) continue;
        const json& c = cs[key];
        if (c.contains("bound")) continue;
        if (c.contains("infinite")) {
          require(q[qk] == "inf", std::string("/quantities/") + qk, "the certificate proves +inf");
        } else if (c.contains("squared") && q[qk].is_string()) {
          require(rd.number(q[qk], std::string("/quantities/") + qk) == rd.number(c["squared"], "/certificate"),
                  std::string("/quantities/") + qk, "the certificate proves " + c["squared"].get<std::string>());
        }
      }
    }
    if (facet_count) {
      require(rd.number(rd.at(q, "facets", "/quantities"), "/quantities/facets") == Rational(static_cast<long>(*facet_count)),
              "/quantities/facets", "the certificate proves " + std::to_string(*facet_count) + " facets");
      require(rd.number(rd.at(ref, "facets", ""), "/facets") == Rational(static_cast<long>(*facet_count)), "/facets",
              "the certificate proves " + std::to_string(*facet_count) + " facets");
    }
    std::string quality_note;
    if (ref.contains("quality")) quality_note = "; " + reference_quality(rd, ref["quality"], q, proven.quality);
    out.verified.push_back("reference file: case hash, case name and verdicts match the certificate" +
                           std::string(facet_count ? ", and the facet count" : "") + "; decimals not checked" +
                           quality_note);
  } catch (const CertificateFailure& f) {
    out = failed(f.claim, f.message);
    out.reference = true;
    out.case_binding = case_file ? CaseBinding::case_file : CaseBinding::embedded_only;
    if (case_file) out.case_file = case_file->path;
  }
  return out;
}

CertificateCheck dispatch(const json& doc, const std::string& source, const InputLimits& limits, const CaseFile* cf) {
  if (doc.is_object() && doc.contains("format") && doc["format"] == "wrenchcert-reference")
    return check_reference(doc, source, limits, cf);
  return check_plain(doc, source, limits, cf, "");
}

// A certificate embeds its case and the proofs: up to 16 times the case limit.
internal::InputBytes read_certificate(const std::string& path, const InputLimits& limits) {
  const std::size_t cap = std::numeric_limits<std::size_t>::max() / 16;
  const std::size_t max_bytes =
      limits.max_file_bytes > cap ? std::numeric_limits<std::size_t>::max() : 16 * limits.max_file_bytes;
  return internal::read_input(path, max_bytes, "16 * --max-file-bytes");
}

}  // namespace

CertificateCheck check_certificate(const json& cert, const std::string& source, const InputLimits& limits) {
  return dispatch(cert, source, limits, nullptr);
}

CertificateCheck check_certificate_against_case(const json& cert, const std::string& source,
                                                const std::string& case_text, const std::string& case_path,
                                                const InputLimits& limits) {
  if (case_text.size() > limits.max_file_bytes) throw InputError(case_path, "", "case file larger than --max-file-bytes");
  const CaseFile cf{case_text, case_path};
  return dispatch(cert, source, limits, &cf);
}

CertificateCheck check_certificate_file(const std::string& path, const InputLimits& limits) {
  internal::InputBytes in = read_certificate(path, limits);
  return check_certificate(parse_json_exact(in.bytes, in.name), in.name, limits);
}

CertificateCheck check_certificate_file_against_case(const std::string& path, const std::string& case_path,
                                                     const InputLimits& limits) {
  internal::InputBytes in = read_certificate(path, limits);
  internal::InputBytes c = internal::read_input(case_path, limits.max_file_bytes, "--max-file-bytes");
  return check_certificate_against_case(parse_json_exact(in.bytes, in.name), in.name, c.bytes, c.name, limits);
}

}  // namespace wrenchcert
