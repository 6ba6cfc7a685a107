// The polyhedron picture of a planar case (docs/sweep.md#pictures): P in
// (fx, fy, m), exactly truncated to the display box, isometric view, with the
// measures at the origin and a legend.
#include "draw/canvas.h"
#include "wrenchcert/report.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wrenchcert {

using internal::Canvas;

namespace {

using Point3 = std::array<double, 3>;

struct View {
  RVec lo, hi;
  double s[3], c[3];  // display scaling: box -> [-1, 1]^3
  double az = 0.65, el = 0.42;
  double ox, oy, scale;
  Point3 display(const Point3& w) const {
    return {(w[0] - c[0]) * s[0], (w[1] - c[1]) * s[1], (w[2] - c[2]) * s[2]};
  }
  // Orthographic camera: rotate about the vertical (m) axis, then tilt.
  Point3 camera(const Point3& d) const {
    double x = std::cos(az) * d[0] - std::sin(az) * d[1];
    double y = std::sin(az) * d[0] + std::cos(az) * d[1];
    double up = std::cos(el) * d[2] + std::sin(el) * y;
    double depth = -std::sin(el) * d[2] + std::cos(el) * y;  // larger = farther
    return {x, up, depth};
  }
  std::pair<double, double> screen(const Point3& w) const {
    auto k = camera(display(w));
    return {ox + scale * k[0], oy - scale * k[1]};
  }
  double depth(const Point3& w) const { return camera(display(w))[2]; }
};

Point3 d3(const RVec& v) { return {to_double(v[0]), to_double(v[1]), to_double(v[2])}; }

const Point3 kOrigin{0, 0, 0};

// The box [lo, hi] scaled to [-1, 1]^3 and placed left of the legend.
View make_view(const RVec& lo, const RVec& hi, const DrawOptions& o) {
  View v;
  v.lo = lo;
  v.hi = hi;
  for (int i = 0; i < 3; ++i) {
    v.c[i] = to_double((lo[i] + hi[i]) / 2);
    v.s[i] = 2 / to_double(hi[i] - lo[i]);
  }
  double plot_w = o.width - 280;
  v.scale = std::min(plot_w, o.height - 80.0) / 3.6;
  v.ox = 30 + plot_w / 2;
  v.oy = o.height / 2.0 + 10;
  return v;
}

void path_polygon(cairo_t* cr, const View& v, const std::vector<Point3>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    auto [x, y] = v.screen(pts[i]);
    if (i == 0) cairo_move_to(cr, x, y);
    else cairo_line_to(cr, x, y);
  }
  cairo_close_path(cr);
}

void path_line(cairo_t* cr, const View& v, const Point3& p, const Point3& q) {
  auto [x1, y1] = v.screen(p);
  auto [x2, y2] = v.screen(q);
  cairo_move_to(cr, x1, y1);
  cairo_line_to(cr, x2, y2);
}

// The box's wireframe (thin, dashed): the truncation.
void draw_box_wireframe(cairo_t* cr, const View& v) {
  Point3 L = d3(v.lo), H = d3(v.hi);
  cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.7);
  cairo_set_line_width(cr, 0.7);
  double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  for (int m = 0; m < 8; ++m)
    for (int axis = 0; axis < 3; ++axis)
      if (!(m & (1 << axis))) {
        Point3 p, q;
        for (int i = 0; i < 3; ++i) p[i] = q[i] = (m & (1 << i)) ? H[i] : L[i];
        q[axis] = H[axis];
        path_line(cr, v, p, q);
      }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// Faces back to front; the nearest facet highlighted.
void draw_faces(cairo_t* cr, const View& v, const BoxedPolytope& B, const Analysis& a, int nearest) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t f = 0; f < B.faces.size(); ++f) {
    double d = 0;
    for (int vi : B.faces[f].vertices) d += v.depth(d3(B.vertices[static_cast<std::size_t>(vi)]));
    order.push_back({-d / static_cast<double>(B.faces[f].vertices.size()), f});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [dd, f] : order) {
    (void)dd;
    const BoxFace& face = B.faces[f];
    std::vector<Point3> pts;
    for (int vi : face.vertices) pts.push_back(d3(B.vertices[static_cast<std::size_t>(vi)]));
    path_polygon(cr, v, pts);
    bool hl = face.source == BoxFace::Source::facet && face.index == nearest && a.stability &&
              a.stability->verdict != Verdict::infeasible;
    if (face.source == BoxFace::Source::box) cairo_set_source_rgba(cr, 0.62, 0.62, 0.68, 0.42);
    else if (hl) cairo_set_source_rgba(cr, 0.98, 0.55, 0.1, 0.55);
    else cairo_set_source_rgba(cr, 0.35, 0.55, 0.85, 0.28);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.1, 0.15, 0.3, face.source == BoxFace::Source::box ? 0.35 : 0.9);
    cairo_set_line_width(cr, hl ? 1.8 : 1.0);
    cairo_stroke(cr);
  }
}

// Ellipsoid {w : w^T M^-1 w <= z^2}: its image has covariance z^2 J S M S J^T.
void draw_ellipsoid(cairo_t* cr, const View& v, const RMat& inertia, const Rational& z_squared) {
  double z2 = to_double(z_squared);
  double J[2][3];  // screen pixels per wrench unit (the view is affine)
  auto base = v.screen(kOrigin);
  for (int col = 0; col < 3; ++col) {
    Point3 e{0, 0, 0};
    e[col] = 1;
    auto p = v.screen(e);
    J[0][col] = p.first - base.first;
    J[1][col] = p.second - base.second;
  }
  double C[2][2] = {{0, 0}, {0, 0}};
  for (int r = 0; r < 2; ++r)
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) C[r][s] += J[r][i] * to_double(inertia(i, j)) * J[s][j] * z2;
  double det = C[0][0] * C[1][1] - C[0][1] * C[1][0], sq = std::sqrt(std::max(det, 0.0));
  double t = std::sqrt(std::max(C[0][0] + C[1][1] + 2 * sq, 1e-300));
  double R[2][2] = {{(C[0][0] + sq) / t, C[0][1] / t}, {C[1][0] / t, (C[1][1] + sq) / t}};
  auto [cx, cy] = v.screen(kOrigin);
  for (int i = 0; i <= 180; ++i) {
    double ph = 2 * M_PI * i / 180, x = std::cos(ph), y = std::sin(ph);
    double px = cx + R[0][0] * x + R[0][1] * y, py = cy + R[1][0] * x + R[1][1] * y;
    if (i == 0) cairo_move_to(cr, px, py);
    else cairo_line_to(cr, px, py);
  }
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, 0.1, 0.3, 0.9, 0.12);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.9);
  cairo_set_line_width(cr, 1.6);
  cairo_stroke(cr);
}

// The z1 cross-polytope conv{±z1 l_i}, l_i the columns of K: its edges.
void draw_cross_polytope(cairo_t* cr, const View& v, const RMat& K, const Rational& z1_squared) {
  double z1 = std::sqrt(to_double(z1_squared));
  std::vector<Point3> tips;
  for (int i = 0; i < 3; ++i)
    for (int sg : {1, -1})
      tips.push_back({sg * z1 * to_double(K(0, i)), sg * z1 * to_double(K(1, i)), sg * z1 * to_double(K(2, i))});
  cairo_set_source_rgb(cr, 0.05, 0.55, 0.2);
  cairo_set_line_width(cr, 1.3);
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j)
      if (i / 2 != j / 2) path_line(cr, v, tips[i], tips[j]);
  cairo_stroke(cr);
}

void draw_nearest_point(cairo_t* cr, const View& v, const RVec& point) {
  path_line(cr, v, kOrigin, d3(point));
  cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
  cairo_set_line_width(cr, 1.8);
  cairo_stroke(cr);
  auto [x, y] = v.screen(d3(point));
  cairo_arc(cr, x, y, 3.5, 0, 2 * M_PI);
  cairo_fill(cr);
}

void draw_origin(Canvas& cv, const View& v) {
  auto [x, y] = v.screen(kOrigin);
  cairo_arc(cv.cr, x, y, 4, 0, 2 * M_PI);
  cairo_set_source_rgb(cv.cr, 0, 0, 0);
  cairo_fill(cv.cr);
  cv.text(x + 6, y - 6, "0", 13);
}

// A coordinate triad in the corner (directions only; the box's ranges are in the legend).
void draw_triad(Canvas& cv, const View& v, const DrawOptions& o) {
  cairo_t* cr = cv.cr;
  double tx = 70, ty = o.height - 70;
  auto base = v.camera({0, 0, 0});
  const char* names[3] = {"fx", "fy", "m"};
  for (int axis = 0; axis < 3; ++axis) {
    Point3 e{0, 0, 0};
    e[axis] = 1;
    auto k = v.camera(e);
    double dx = k[0] - base[0], dy = -(k[1] - base[1]), len = std::hypot(dx, dy);
    if (len < 1e-9) continue;
    dx *= 40 / len;
    dy *= 40 / len;
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, tx, ty);
    cairo_line_to(cr, tx + dx, ty + dy);
    cairo_stroke(cr);
    cairo_arc(cr, tx + dx, ty + dy, 2.5, 0, 2 * M_PI);
    cairo_fill(cr);
    cv.text(tx + dx * 1.3, ty + dy * 1.3, names[axis], 13, 0.5, 0.4);
  }
}

// Title, swatches, the verdicts and measures, and the display box.
void draw_legend(Canvas& cv, const Model& model, const Analysis& a, const Polyhedron& P, const RVec& lo, const RVec& hi,
                 int nearest, bool stable_finite, const DrawOptions& o) {
  cairo_t* cr = cv.cr;
  double lx = o.width - 250, ly = 40;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cv.text(20, 28, "possible wrenches P in (fx, fy, m): " + model.name, 15);
  auto swatch = [&](std::array<double, 4> c, const std::string& label, bool outline = false) {
    cairo_rectangle(cr, lx, ly, 20, 14);
    cairo_set_source_rgba(cr, c[0], c[1], c[2], c[3]);
    if (outline) {
      cairo_set_line_width(cr, 2);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cv.text(lx + 28, ly + 7, label, 11, 0, 0.4);
    ly += 22;
  };
  swatch({0.35, 0.55, 0.85, 0.5}, "facet of P");
  if (a.stability && a.stability->verdict != Verdict::infeasible && nearest >= 0) swatch({0.98, 0.55, 0.1, 0.8}, "nearest facet (weakest direction)");
  swatch({0.62, 0.62, 0.68, 0.6}, "cut by the display box");
  if (stable_finite) {
    swatch({0.1, 0.3, 0.9, 1}, "ball |w|* <= z (metric M^-1)", true);
    if (a.stability->z1_factor) swatch({0.05, 0.55, 0.2, 1}, "cross-polytope +-z1 l_i", true);
  }
  if (a.stability && a.stability->nearest_point) swatch({0.8, 0.1, 0.1, 1}, "nearest point of P");
  ly += 10;
  cairo_set_source_rgb(cr, 0, 0, 0);
  if (a.stability) {
    cv.text(lx, ly, std::string("verdict: ") + to_string(a.stability->verdict), 12);
    ly += 18;
    if (a.stability->verdict != Verdict::infeasible) {
      std::string z = measure_decimal(a.stability->z, 6);
      if (a.stability->z.squared) z += "  (z^2 = " + to_string(*a.stability->z.squared) + ")";
      cv.text(lx, ly, "z = " + z, 11);
      ly += 16;
      cv.text(lx, ly, "z1 = " + measure_decimal(a.stability->z1, 6), 11);
      ly += 16;
    }
  }
  cv.text(lx, ly, std::string("internal force: ") + to_string(a.internal_force.verdict), 12);
  ly += 16;
  cv.text(lx, ly, std::to_string(P.facets.size()) + " facets, " + (P.bounded ? "bounded" : "unbounded"), 11);
  ly += 22;
  cv.text(lx, ly, "display box (exact truncation):", 11);
  const char* axis_names[3] = {"fx", "fy", "m"};
  for (int i = 0; i < 3; ++i) {
    ly += 15;
    cv.text(lx + 8, ly, std::string(axis_names[i]) + " in [" + to_string(lo[i]) + ", " + to_string(hi[i]) + "]", 11);
  }
}

}  // namespace

std::string draw_polyhedron(const Model& model, const Analysis& a, PictureFormat format, const DrawOptions& o) {
  if (model.matrix_mode || model.wrench_dim != 3 || !a.polyhedron)
    throw InputError(model.source, "", "draw needs a planar case (dimension 2, wrench space (fx, fy, m))");
  const Polyhedron& P = *a.polyhedron;
  auto [lo, hi] = default_box(P);
  BoxedPolytope B = truncate_to_box(P, lo, hi);

  Canvas cv(format, o.width, o.height);
  const View v = make_view(lo, hi, o);
  const int nearest = a.stability ? a.stability->nearest_facet : -1;
  const bool stable_finite = a.stability && a.stability->verdict == Verdict::stable && !a.stability->z.infinite;

  draw_box_wireframe(cv.cr, v);
  draw_faces(cv.cr, v, B, a, nearest);
  // Measures at the origin.
  if (stable_finite && a.stability->z.squared) draw_ellipsoid(cv.cr, v, model.inertia, *a.stability->z.squared);
  if (stable_finite && a.stability->z1.squared && !a.stability->z1.infinite && a.stability->z1_factor)
    draw_cross_polytope(cv.cr, v, *a.stability->z1_factor, *a.stability->z1.squared);
  if (a.stability && a.stability->nearest_point) draw_nearest_point(cv.cr, v, *a.stability->nearest_point);
  draw_origin(cv, v);
  draw_triad(cv, v, o);
  draw_legend(cv, model, a, P, lo, hi, nearest, stable_finite, o);
  return cv.finish();
}

}  // namespace wrenchcert
