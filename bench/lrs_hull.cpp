// lrslib (GMP arithmetic) facet enumeration: this translation unit only,
// since lrslib's headers define macros (suf(), positive, zero, ...) that
// would clash with everything else.
#include "baselines.h"

#include <gmp.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#define MA
#define GMP
extern "C" {
#include <lrslib/lrsrestart.h>  // lrslib.h uses lrs_restart_dat without including it
#include <lrslib/lrslib.h>
}
#undef positive
#undef negative
#undef zero
#undef one
#undef copy
#undef sign

namespace wrenchcert_bench {

namespace {

// lrs_init would print a banner on stdout; lrs_mp_init with an output file
// is the quiet form (lrslib itself writes only to lrs_ofp).
void init_lrs() {
  static std::once_flag once;
  std::call_once(once, [] {
    FILE* null_out = std::fopen("/dev/null", "w");
    lrs_mp_init(0, nullptr, null_out ? null_out : stderr);
  });
}

// The facet as text after dividing by the gcd of its entries (lrs lists a
// facet of an unbounded polyhedron once per lexicographic basis that finds it).
std::string primitive_key(lrs_mp_vector v, long n) {
  mpz_t g, q;
  mpz_init_set_ui(g, 0);
  mpz_init(q);
  for (long j = 0; j < n; ++j) mpz_gcd(g, g, v[j]);
  std::string key;
  for (long j = 0; j < n; ++j) {
    if (mpz_sgn(g) != 0) mpz_divexact(q, v[j], g);
    else mpz_set(q, v[j]);
    char* s = mpz_get_str(nullptr, 10, q);
    key += s;
    key += ' ';
    void (*freefunc)(void*, size_t) = nullptr;
    mp_get_memory_functions(nullptr, nullptr, &freefunc);
    freefunc(s, std::char_traits<char>::length(s) + 1);
  }
  mpz_clear(g);
  mpz_clear(q);
  return key;
}

}  // namespace

HullCount lrs_facets(const VRep& v) {
  init_lrs();
  HullCount out;
  const long n = v.n + 1;  // columns [1 p] / [0 r]
  const long m = static_cast<long>(v.points.size() + v.rays.size());
  char name[] = "wrenchcert_bench";
  lrs_dat* Q = lrs_alloc_dat(name);
  if (!Q) {
    out.note = "lrs_alloc_dat failed";
    return out;
  }
  Q->m = m;
  Q->n = n;
  Q->hull = TRUE;
  // Bounded (no rays): lrs lists each facet once; otherwise see primitive_key.
  Q->polytope = v.rays.empty() ? TRUE : FALSE;
  lrs_dic* P = lrs_alloc_dic(Q);
  if (!P) {
    lrs_free_dat(Q);
    out.note = "lrs_alloc_dic failed";
    return out;
  }
  lrs_mp_vector num = lrs_alloc_mp_vector(n), den = lrs_alloc_mp_vector(n);
  long row = 1;
  for (const auto* list : {&v.points, &v.rays}) {
    const bool points = list == &v.points;
    for (const auto& g : *list) {
      mpz_set_si(num[0], points ? 1 : 0);
      mpz_set_si(den[0], 1);
      for (long j = 1; j < n; ++j) {
        mpz_set(num[j], g[static_cast<std::size_t>(j - 1)].get_num_mpz_t());
        mpz_set(den[j], g[static_cast<std::size_t>(j - 1)].get_den_mpz_t());
      }
      lrs_set_row_mp(P, Q, row++, num, den, GE);
    }
  }
  lrs_mp_matrix Lin = nullptr;
  std::set<std::string> facets;
  int raw = 0;
  if (lrs_getfirstbasis(&P, Q, &Lin, TRUE)) {
    lrs_mp_vector output = lrs_alloc_mp_vector(Q->n);
    do {
      for (long col = 0; col <= P->d; ++col)
        if (lrs_getsolution(P, Q, output, col)) {
          ++raw;
          // A facet "b + a.w >= 0" with a = 0 is the face at infinity.
          bool w_part = false;
          for (long j = 1; j < n; ++j) w_part = w_part || mpz_sgn(output[j]) != 0;
          if (w_part) facets.insert(primitive_key(output, n));
        }
    } while (lrs_getnextbasis(&P, Q, FALSE));
    lrs_clear_mp_vector(output, Q->n);
    out.ok = true;
  } else if (Q->nredundcol > 0) {
    out.ok = true;  // no basis beyond the linearity space: no facets
  } else {
    out.note = "lrs_getfirstbasis found no basis";
  }
  if (Lin) lrs_clear_mp_matrix(Lin, Q->nredundcol, Q->n);
  lrs_clear_mp_vector(num, n);
  lrs_clear_mp_vector(den, n);
  lrs_free_dic(P, Q);
  lrs_free_dat(Q);
  out.facets = out.ok ? static_cast<int>(facets.size()) : -1;
  out.raw_facets = raw;
  return out;
}

std::string lrs_version() {
  std::string v = VERSION;
  return "lrslib " + v + " (GMP)";
}

}  // namespace wrenchcert_bench
