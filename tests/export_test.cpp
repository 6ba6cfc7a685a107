// Exports: the .ext (V) and .ine (H) texts describe the same polyhedron.
// With cddlib (GMP rationals) linked -- WRENCHCERT_HAVE_CDDGMP -- cddlib
// reads our .ext, computes its facets independently, and they must equal our
// .ine rows.  Without it, a weaker self-consistency check runs: every point,
// ray and lineality direction of the .ext satisfies every row of the .ine.
#include "wrenchcert/export.h"
#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define WRENCHCERT_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WRENCHCERT_LSAN 1
#endif
#endif
#if WRENCHCERT_LSAN
#include <sanitizer/lsan_interface.h>
#endif

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#ifdef WRENCHCERT_HAVE_CDDGMP
#define GMPRATIONAL
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>
#endif

namespace fs = std::filesystem;
using namespace wrenchcert;

namespace {

struct CddText {
  std::vector<RVec> rows;  // each of length n + 1
  std::set<std::size_t> linearity;  // 0-based
};

// Reads the subset of the cdd format that to_cdd_ext / to_cdd_ine write.
CddText read_cdd(const std::string& text) {
  CddText out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("linearity", 0) == 0) {
      std::istringstream ls(line.substr(9));
      std::size_t k, i;
      ls >> k;
      while (ls >> i) out.linearity.insert(i - 1);
    }
    if (line == "begin") break;
  }
  std::size_t m, cols;
  std::string type;
  in >> m >> cols >> type;
  EXPECT_EQ(type, "rational");
  for (std::size_t r = 0; r < m; ++r) {
    RVec row(cols);
    for (auto& x : row) {
      std::string tok;
      in >> tok;
      x = *parse_rational(tok);
    }
    out.rows.push_back(row);
  }
  in >> type;
  EXPECT_EQ(type, "end");
  return out;
}

std::vector<std::string> loadable_cases() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(WRENCHCERT_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Canonical ray of a row (b, -a): positive scaling does not change the half-space.
RVec canonical(RVec r) { return primitive_integer(r); }

// Pauses LeakSanitizer's bookkeeping for its lifetime (a no-op without ASan).
struct LeakCheckPause {
#if WRENCHCERT_LSAN
  LeakCheckPause() { __lsan_disable(); }
  ~LeakCheckPause() { __lsan_enable(); }
#endif
};

}  // namespace

TEST(Export, ExtAndIneDescribeTheSamePolyhedron) {
#ifdef WRENCHCERT_HAVE_CDDGMP
  // cddlib 0.94m's GMP mode leaks a few internal rationals per conversion;
  // they are not ours, so LeakSanitizer ignores what this test allocates.
  LeakCheckPause pause;
  dd_set_global_constants();
#endif
  int checked = 0;
  for (const auto& path : loadable_cases()) {
    Model m;
    try {
      m = load_case(path);
    } catch (const InputError&) {
      continue;  // sweep specs live next to the cases
    }
    Analysis a = analyze(m);
    if (!a.polyhedron || a.polyhedron->empty) continue;
    const Polyhedron& P = *a.polyhedron;
    std::string ext = to_cdd_ext(P), ine = to_cdd_ine(P);
    CddText V = read_cdd(ext), H = read_cdd(ine);
    ASSERT_EQ(H.rows.size(), P.whole_space() ? 1u : P.facets.size() + P.equations.size()) << path;
    ASSERT_EQ(V.rows.size(), P.generators.size() + P.lineality.size()) << path;
    for (std::size_t h = 0; h < H.rows.size(); ++h)
      for (std::size_t v = 0; v < V.rows.size(); ++v) {
        // b*x0 + (-a).x >= 0 for points (x0 = 1) and rays (x0 = 0); = 0 on linearities.
        Rational s = dot(H.rows[h], V.rows[v]);
        if (H.linearity.count(h) || V.linearity.count(v)) EXPECT_EQ(s, 0) << path << " row " << h << " gen " << v;
        else EXPECT_GE(s, 0) << path << " row " << h << " gen " << v;
      }
#ifdef WRENCHCERT_HAVE_CDDGMP
    FILE* f = fmemopen(const_cast<char*>(ext.data()), ext.size(), "r");
    ASSERT_NE(f, nullptr);
    dd_ErrorType err = dd_NoError;
    dd_MatrixPtr M = dd_PolyFile2Matrix(f, &err);
    std::fclose(f);
    ASSERT_EQ(err, dd_NoError) << path;
    dd_PolyhedraPtr poly = dd_DDMatrix2Poly(M, &err);
    ASSERT_EQ(err, dd_NoError) << path;
    dd_MatrixPtr C = dd_CopyInequalities(poly);
    dd_rowset impl = nullptr, red = nullptr;
    dd_rowindex newpos = nullptr;
    ASSERT_TRUE(dd_MatrixCanonicalize(&C, &impl, &red, &newpos, &err)) << path;
    std::set<RVec> cdd_facets, ours;
    std::size_t cdd_equations = 0;
    for (dd_rowrange i = 0; i < C->rowsize; ++i) {
      RVec row(static_cast<std::size_t>(C->colsize));
      for (dd_colrange j = 0; j < C->colsize; ++j) row[static_cast<std::size_t>(j)] = Rational(C->matrix[i][j]);
      bool trivial = true;
      for (std::size_t j = 1; j < row.size(); ++j) trivial = trivial && row[j] == 0;
      if (trivial) continue;
      if (set_member(i + 1, C->linset)) ++cdd_equations;
      else cdd_facets.insert(canonical(row));
    }
    for (std::size_t h = 0; h < H.rows.size(); ++h)
      if (!H.linearity.count(h) && !P.whole_space()) ours.insert(canonical(H.rows[h]));
    EXPECT_EQ(cdd_equations, P.equations.size()) << path;
    EXPECT_EQ(cdd_facets.size(), ours.size()) << path;
    if (P.equations.empty()) EXPECT_EQ(cdd_facets, ours) << path;  // unique only for full-dimensional P
    set_free(impl);
    set_free(red);
    free(newpos);
    dd_FreeMatrix(C);
    dd_FreePolyhedra(poly);
    dd_FreeMatrix(M);
#endif
    ++checked;
  }
  EXPECT_GE(checked, 15);
#ifdef WRENCHCERT_HAVE_CDDGMP
  dd_free_global_constants();
#endif
#ifndef WRENCHCERT_HAVE_CDDGMP
  std::cerr << "[ note ] cddlib not linked (WRENCHCERT_HAVE_CDDGMP): self-consistency check only\n";
#endif
}

TEST(Export, FormatsAndOff) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/planar_box_on_floor_friction.json");
  Analysis a = analyze(m);
  // docs/derivations.md: P = (0,-1,0) + cone of 4 edge wrenches, 4 facets, pointed.
  std::string ine = export_polyhedron(m, a, ExportFormat::ine);
  CddText H = read_cdd(ine);
  EXPECT_EQ(H.rows.size(), 4u);
  EXPECT_TRUE(H.linearity.empty());
  std::set<RVec> rows;
  for (const auto& r : H.rows) rows.insert(canonical(r));
  // a = (1,-1,-1), b = 1 -> row (1, -1, 1, 1); a = (1, -1/2, 0), b = 1/2 -> (1, -2, 1, 0) after scaling.
  EXPECT_TRUE(rows.count(RVec{1, -1, 1, 1}));
  EXPECT_TRUE(rows.count(RVec{1, 1, 1, -1}));
  EXPECT_TRUE(rows.count(RVec{1, -2, 1, 0}));
  EXPECT_TRUE(rows.count(RVec{1, 2, 1, 0}));
  std::string off = export_polyhedron(m, a, ExportFormat::off);
  std::istringstream in(off);
  std::string magic, line;
  in >> magic;
  EXPECT_EQ(magic, "OFF");
  std::getline(in, line);
  while (in.peek() == '#') std::getline(in, line);
  std::size_t nv, nf, ne;
  in >> nv >> nf >> ne;
  auto [lo, hi] = default_box(*a.polyhedron);
  BoxedPolytope B = truncate_to_box(*a.polyhedron, lo, hi);
  EXPECT_EQ(nv, B.vertices.size());
  EXPECT_EQ(nf, B.faces.size());
  EXPECT_GE(nf, 5u);  // 4 facets of P + at least one cut by the box (P is unbounded)
  Model spatial = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/spatial_four_finger_force_closure.json");
  EXPECT_THROW(export_polyhedron(spatial, analyze(spatial), ExportFormat::off), InputError);
}
