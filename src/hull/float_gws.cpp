#include "hull/float_gws.h"

#include <libqhull_r/qhull_ra.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

namespace wrenchcert::internal {

const char* qhull_command(GwsQhullMode mode) {
  // 'Pp' and 'n' are GraspIt!'s output options (no precision warnings,
  // print normals); with no output file they change nothing, and the string
  // is kept whole so that it reads as GraspIt!'s.
  return mode == GwsQhullMode::graspit ? "qhull Pp n Qx QJ C-0.0001" : "qhull Qt";
}

namespace {

// qhull's error text goes to a memory stream; the first line is kept.
struct ErrorText {
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* file = nullptr;
  ErrorText() { file = open_memstream(&buf, &len); }
  ~ErrorText() {
    if (file) std::fclose(file);
    std::free(buf);
  }
  std::string first_line() {
    if (!file) return {};
    std::fflush(file);
    std::string s(buf ? buf : "", len);
    while (!s.empty() && (s.front() == '\n' || s.front() == ' ')) s.erase(s.begin());
    const auto nl = s.find('\n');
    return nl == std::string::npos ? s : s.substr(0, nl);
  }
};

}  // namespace

FloatGwsHull float_gws_hull(const std::vector<std::vector<double>>& points, GwsQhullMode mode) {
  FloatGwsHull r;
  const std::size_t n = points.empty() ? 0 : points.front().size();
  if (points.empty() || n < 2) {
    r.qhull_exit = -1;
    r.message = points.empty() ? "no points" : "qhull needs dimension 2 or more";
    return r;
  }
  std::vector<coordT> coords;
  coords.reserve(points.size() * n);
  for (const auto& p : points) {
    if (p.size() != n) {
      r.qhull_exit = -1;
      r.message = "the points have different lengths";
      return r;
    }
    for (double x : p) {
      if (!std::isfinite(x)) {
        r.qhull_exit = -1;
        r.message = "a coordinate is not a finite double";
        return r;
      }
      coords.push_back(x);
    }
  }
  ErrorText err;
  if (!err.file) {
    r.qhull_exit = -1;
    r.message = "cannot open a stream for qhull's messages";
    return r;
  }
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, err.file);
  std::string flags = qhull_command(mode);
  r.qhull_exit = qh_new_qhull(qh, static_cast<int>(n), static_cast<int>(points.size()), coords.data(), False,
                              flags.data(), nullptr, err.file);
  if (r.qhull_exit == 0) {
    r.hull = true;
    qh_getarea(qh, qh->facet_list);  // totvol, as GraspIt! reads it
    r.volume = qh->totvol;
    r.joggle = qh->JOGGLEmax < REALmax / 2 ? qh->JOGGLEmax : 0.0;
    r.min_minus_offset = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets {
      ++r.facets;
      if (-facet->offset < r.min_minus_offset) r.min_minus_offset = -facet->offset;
      if (facet->offset > 0) ++r.positive_offsets;
    }
  } else {
    r.message = err.first_line();
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return r;
}

}  // namespace wrenchcert::internal
