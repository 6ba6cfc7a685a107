// cddlib in exact GMP rational mode: this translation unit only.
#define GMPRATIONAL 1
#include "baselines.h"

extern "C" {
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>
}

#include <mutex>

namespace wrenchcert_bench {

namespace {

void init_cdd() {
  static std::once_flag once;
  std::call_once(once, [] { dd_set_global_constants(); });
}

dd_MatrixPtr v_matrix(const VRep& v) {
  const dd_rowrange rows = static_cast<dd_rowrange>(v.points.size() + v.rays.size());
  dd_MatrixPtr M = dd_CreateMatrix(rows, v.n + 1);
  M->representation = dd_Generator;
  M->numbtype = dd_Rational;
  long i = 0;
  for (const auto* list : {&v.points, &v.rays}) {
    const bool points = list == &v.points;
    for (const auto& g : *list) {
      mpq_set_si(M->matrix[i][0], points ? 1 : 0, 1);
      for (int j = 0; j < v.n; ++j) mpq_set(M->matrix[i][j + 1], g[static_cast<std::size_t>(j)].get_mpq_t());
      ++i;
    }
  }
  return M;
}

// Rows outside the linearity set with a nonzero w-part.
int count_facets(dd_MatrixPtr H) {
  int count = 0;
  for (dd_rowrange r = 0; r < H->rowsize; ++r) {
    if (set_member(r + 1, H->linset)) continue;
    bool nonzero = false;
    for (dd_colrange j = 1; j < H->colsize; ++j) nonzero = nonzero || mpq_sgn(H->matrix[r][j]) != 0;
    if (nonzero) ++count;
  }
  return count;
}

HullCount run(const VRep& v, bool canonical) {
  init_cdd();
  HullCount out;
  dd_MatrixPtr M = v_matrix(v);
  dd_ErrorType err = dd_NoError;
  dd_PolyhedraPtr poly = dd_DDMatrix2Poly(M, &err);
  if (err != dd_NoError || !poly) {
    out.note = "dd_DDMatrix2Poly error " + std::to_string(static_cast<int>(err));
  } else {
    dd_MatrixPtr H = dd_CopyInequalities(poly);
    out.raw_facets = static_cast<int>(H->rowsize);
    out.facets = count_facets(H);
    out.ok = true;
    if (canonical) {
      dd_rowset impl = nullptr, redset = nullptr;
      dd_rowindex newpos = nullptr;
      dd_ErrorType e2 = dd_NoError;
      if (dd_MatrixCanonicalize(&H, &impl, &redset, &newpos, &e2) && e2 == dd_NoError) {
        int c = count_facets(H);
        if (c != out.facets) {
          out.note = "dd_MatrixCanonicalize removed " + std::to_string(out.facets - c) + " redundant rows";
          out.facets = c;
        }
      } else {
        out.note = "dd_MatrixCanonicalize failed";
      }
      if (impl) set_free(impl);
      if (redset) set_free(redset);
      if (newpos) free(newpos);
    }
    dd_FreeMatrix(H);
  }
  if (poly) dd_FreePolyhedra(poly);
  dd_FreeMatrix(M);
  return out;
}

}  // namespace

HullCount cdd_facets(const VRep& v) { return run(v, false); }
HullCount cdd_facets_canonical(const VRep& v) { return run(v, true); }
std::string cdd_version() { return std::string(dd_DDVERSION) + " (" + dd_ARITHMETIC + ")"; }

}  // namespace wrenchcert_bench
