#include "wrenchcert/draw.h"
#include "wrenchcert/report.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

namespace wrenchcert {

namespace {

// ---------------------------------------------------------------- canvas

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// Owns a Cairo surface for an .svg or .png file; finish() writes it.
class Canvas {
 public:
  Canvas(const std::string& path, int w, int h) : path_(path) {
    if (ends_with(path, ".svg")) {
      surface_ = cairo_svg_surface_create(path.c_str(), w, h);
    } else if (ends_with(path, ".png")) {
      png_ = true;
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    } else {
      throw InputError(path, "", "expected an output file ending in .svg or .png");
    }
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(surface_);
      throw InputError(path, "", "cannot create the picture (is the directory writable?)");
    }
    cr = cairo_create(surface_);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  ~Canvas() {
    if (cr) cairo_destroy(cr);
    if (surface_) cairo_surface_destroy(surface_);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void finish() {
    cairo_destroy(cr);
    cr = nullptr;
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    if (png_) st = cairo_surface_write_to_png(surface_, path_.c_str());
    cairo_surface_finish(surface_);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    if (st != CAIRO_STATUS_SUCCESS) throw InputError(path_, "", std::string("cannot write the picture: ") + cairo_status_to_string(st));
  }

  void text(double x, double y, const std::string& s, double size = 13, double align = 0, double valign = 0) {
    cairo_set_font_size(cr, size);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, x - align * ext.x_advance, y + valign * ext.height);
    cairo_show_text(cr, s.c_str());
  }
  void rgb(const std::array<double, 3>& c, double alpha = 1) { cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha); }

  cairo_t* cr = nullptr;

 private:
  std::string path_;
  cairo_surface_t* surface_ = nullptr;
  bool png_ = false;
};

// "Nice" tick positions covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int target = 6) {
  double span = hi - lo;
  if (!(span > 0)) return {lo};
  double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * mag) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) out.push_back(std::abs(t) < step * 1e-9 ? 0 : t);
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// ---------------------------------------------------------------- parameter-plane maps

struct PlotFrame {
  double x0, y0, w, h;          // plot rectangle (y0 = top)
  double px_lo, px_hi, py_lo, py_hi;
  double X(double v) const { return x0 + (v - px_lo) / (px_hi - px_lo) * w; }
  double Y(double v) const { return y0 + h - (v - py_lo) / (py_hi - py_lo) * h; }
};

PlotFrame frame_for(const SweepResult& r, const DrawOptions& o) {
  PlotFrame f;
  f.x0 = 80;
  f.y0 = 50;
  f.w = o.width - f.x0 - 260;
  f.h = o.height - f.y0 - 70;
  f.px_lo = to_double(r.parameters[0].from);
  f.px_hi = to_double(r.parameters[0].to);
  if (r.parameters.size() == 2) {
    f.py_lo = to_double(r.parameters[1].from);
    f.py_hi = to_double(r.parameters[1].to);
  } else {
    f.py_lo = 0;
    f.py_hi = 1;
  }
  return f;
}

// The cell of grid point (i0, i1): halfway to its neighbours, clipped.
std::array<double, 4> cell_rect(const SweepResult& r, const PlotFrame& f, int i0, int i1) {
  auto edges = [](const SweepParameter& p, int i) {
    double v = to_double(p.value(i)), step = to_double((p.to - p.from) / (p.steps - 1));
    return std::make_pair(i == 0 ? v : v - step / 2, i == p.steps - 1 ? v : v + step / 2);
  };
  auto [xa, xb] = edges(r.parameters[0], i0);
  double ya = f.py_lo, yb = f.py_hi;
  if (r.parameters.size() == 2) std::tie(ya, yb) = edges(r.parameters[1], i1);
  return {f.X(xa), f.Y(yb), f.X(xb) - f.X(xa), f.Y(ya) - f.Y(yb)};
}

void draw_axes(Canvas& c, const SweepResult& r, const PlotFrame& f, const std::string& title) {
  cairo_t* cr = c.cr;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, f.x0, f.y0, f.w, f.h);
  cairo_stroke(cr);
  for (double t : ticks(f.px_lo, f.px_hi)) {
    cairo_move_to(cr, f.X(t), f.y0 + f.h);
    cairo_line_to(cr, f.X(t), f.y0 + f.h + 6);
    cairo_stroke(cr);
    c.text(f.X(t), f.y0 + f.h + 20, fmt(t), 12, 0.5);
  }
  c.text(f.x0 + f.w / 2, f.y0 + f.h + 45, r.parameters[0].name, 15, 0.5);
  if (r.parameters.size() == 2) {
    for (double t : ticks(f.py_lo, f.py_hi)) {
      cairo_move_to(cr, f.x0, f.Y(t));
      cairo_line_to(cr, f.x0 - 6, f.Y(t));
      cairo_stroke(cr);
      c.text(f.x0 - 9, f.Y(t), fmt(t), 12, 1, 0.5);
    }
    cairo_save(cr);
    cairo_move_to(cr, f.x0 - 55, f.y0 + f.h / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_set_font_size(cr, 15);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, r.parameters[1].name.c_str(), &ext);
    cairo_rel_move_to(cr, -ext.x_advance / 2, 0);
    cairo_show_text(cr, r.parameters[1].name.c_str());
    cairo_restore(cr);
  }
  c.text(f.x0, f.y0 - 18, title, 16);
}

std::array<double, 3> stability_colour(const std::string& s) {
  if (s == "stable") return {0.45, 0.78, 0.45};
  if (s == "unstable_equilibrium") return {0.98, 0.84, 0.35};
  if (s == "non_equilibrium") return {0.93, 0.45, 0.40};
  if (s == "infeasible") return {0.62, 0.62, 0.62};
  return {0.85, 0.85, 0.92};  // n/a
}

std::string combined(const SweepSample& s) { return stability_label(s) + " / internal force " + internal_force_label(s); }

int stability_rank(const std::string& s) {
  static const char* order[] = {"stable", "unstable_equilibrium", "non_equilibrium", "infeasible", "n/a"};
  for (int i = 0; i < 5; ++i)
    if (s == order[i]) return i;
  return 5;
}

void fill_cell(Canvas& c, const SweepSample& s) {
  auto col = stability_colour(stability_label(s));
  c.rgb(col);
  cairo_fill_preserve(c.cr);
  if (s.internal_force == InternalForceVerdict::may) {
    // Hatching marks "internal force may be generated" on top of the stability colour.
    cairo_save(c.cr);
    cairo_clip(c.cr);
    double x1, y1, x2, y2;
    cairo_clip_extents(c.cr, &x1, &y1, &x2, &y2);
    cairo_set_source_rgba(c.cr, 0.15, 0.2, 0.55, 0.55);
    cairo_set_line_width(c.cr, 1.3);
    for (double t = std::floor((x1 + y1) / 8) * 8; t < x2 + y2 + 8; t += 8) {
      cairo_move_to(c.cr, t - y1, y1);
      cairo_line_to(c.cr, t - y2, y2);
    }
    cairo_stroke(c.cr);
    cairo_restore(c.cr);
  } else {
    cairo_new_path(c.cr);
  }
}

void boundary_marker(Canvas& c, double x, double y, BoundaryKind k) {
  cairo_t* cr = c.cr;
  if (k == BoundaryKind::stability) {
    cairo_arc(cr, x, y, 3.2, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_fill(cr);
  } else {
    cairo_move_to(cr, x, y - 4.2);
    cairo_line_to(cr, x + 4.2, y);
    cairo_line_to(cr, x, y + 4.2);
    cairo_line_to(cr, x - 4.2, y);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.75);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.3, 0, 0.25);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
  }
}

std::pair<double, double> boundary_point(const SweepResult& r, const PlotFrame& f, const Boundary& b) {
  double mid = to_double((b.lo + b.hi) / 2);
  double x = b.axis == 0 ? mid : to_double(b.fixed[0]);
  double y = r.parameters.size() == 2 ? (b.axis == 1 ? mid : to_double(b.fixed[1])) : (f.py_lo + f.py_hi) / 2;
  return {f.X(x), f.Y(y)};
}

template <class FillCell>
void draw_cells(Canvas& c, const SweepResult& r, const PlotFrame& f, FillCell fill) {
  const int s1 = r.parameters.size() == 2 ? r.parameters[1].steps : 1;
  for (int i0 = 0; i0 < r.parameters[0].steps; ++i0)
    for (int i1 = 0; i1 < s1; ++i1) {
      auto rc = cell_rect(r, f, i0, i1);
      cairo_rectangle(c.cr, rc[0], rc[1], rc[2], rc[3]);
      fill(r.at(i0, i1));
    }
}

}  // namespace

void draw_verdict_map(const SweepResult& r, const std::string& path, const DrawOptions& o) {
  Canvas c(path, o.width, o.height);
  PlotFrame f = frame_for(r, o);
  cairo_set_antialias(c.cr, CAIRO_ANTIALIAS_NONE);  // no seams between cells
  draw_cells(c, r, f, [&](const SweepSample& s) { fill_cell(c, s); });
  cairo_set_antialias(c.cr, CAIRO_ANTIALIAS_DEFAULT);
  // Stability dots on top of the (larger) internal-force diamonds: both stay visible where they coincide.
  for (BoundaryKind k : {BoundaryKind::internal_force, BoundaryKind::stability})
    for (const auto& b : r.boundaries)
      if (b.kind == k) {
        auto [x, y] = boundary_point(r, f, b);
        boundary_marker(c, x, y, b.kind);
      }
  draw_axes(c, r, f, "verdict map (" + std::to_string(r.grid.size()) + " grid points, " +
                         std::to_string(r.boundaries.size()) + " certified boundaries)");
  // Legend: the combinations present, in a fixed order.
  std::set<std::pair<int, std::string>> present;
  std::map<std::string, const SweepSample*> example;
  for (const auto& s : r.grid) {
    present.insert({stability_rank(stability_label(s)) * 2 + (s.internal_force == InternalForceVerdict::may), combined(s)});
    example[combined(s)] = &s;
  }
  double lx = f.x0 + f.w + 20, ly = f.y0 + 10;
  cairo_set_source_rgb(c.cr, 0, 0, 0);
  c.text(lx, ly, "legend", 14);
  ly += 14;
  for (const auto& [rank, name] : present) {
    (void)rank;
    cairo_rectangle(c.cr, lx, ly, 22, 16);
    fill_cell(c, *example[name]);
    cairo_rectangle(c.cr, lx, ly, 22, 16);
    cairo_set_source_rgb(c.cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(c.cr, 0.6);
    cairo_stroke(c.cr);
    const SweepSample& s = *example[name];
    cairo_set_source_rgb(c.cr, 0, 0, 0);
    c.text(lx + 30, ly + 8, stability_label(s), 11, 0, 0.2);
    c.text(lx + 30, ly + 21, "internal force: " + internal_force_label(s), 10, 0, 0.2);
    ly += 36;
  }
  ly += 6;
  boundary_marker(c, lx + 11, ly, BoundaryKind::stability);
  cairo_set_source_rgb(c.cr, 0, 0, 0);
  c.text(lx + 30, ly, "stability boundary", 11, 0, 0.4);
  ly += 22;
  boundary_marker(c, lx + 11, ly, BoundaryKind::internal_force);
  cairo_set_source_rgb(c.cr, 0, 0, 0);
  c.text(lx + 30, ly, "internal-force boundary", 11, 0, 0.4);
  ly += 18;
  c.text(lx, ly + 12, "markers: exact intervals of", 10);
  c.text(lx, ly + 26, "relative width " + to_decimal(r.refine_width, 3), 10);
  c.finish();
}

void draw_z_map(const SweepResult& r, const std::string& path, const DrawOptions& o) {
  Canvas c(path, o.width, o.height);
  PlotFrame f = frame_for(r, o);
  double zmax = 0;
  auto zval = [](const SweepSample& s) {  // for colour only
    return s.z.sign * std::sqrt(std::max(0.0, to_double(*s.z.squared)));
  };
  auto finite = [](const SweepSample& s) {
    return s.has_stability && s.stability != Verdict::infeasible && !s.z.infinite && s.z.squared.has_value();
  };
  for (const auto& s : r.grid)
    if (finite(s)) zmax = std::max(zmax, std::abs(zval(s)));
  if (zmax == 0) zmax = 1;
  auto colour = [&](double z) -> std::array<double, 3> {
    double t = std::clamp(z / zmax, -1.0, 1.0);
    if (t >= 0) return {1 - 0.25 * t, 1 - 0.8 * t, 1 - 0.85 * t};  // white -> red
    return {1 + 0.85 * t, 1 + 0.6 * t, 1 + 0.1 * t};               // white -> blue
  };
  cairo_set_antialias(c.cr, CAIRO_ANTIALIAS_NONE);
  draw_cells(c, r, f, [&](const SweepSample& s) {
    if (finite(s)) c.rgb(colour(zval(s)));
    else if (s.has_stability && s.z.infinite) c.rgb({0.45, 0.05, 0.1});
    else c.rgb({0.6, 0.6, 0.6});
    cairo_fill(c.cr);
  });
  cairo_set_antialias(c.cr, CAIRO_ANTIALIAS_DEFAULT);
  for (const auto& b : r.boundaries)
    if (b.kind == BoundaryKind::stability) {
      auto [x, y] = boundary_point(r, f, b);
      boundary_marker(c, x, y, b.kind);
    }
  draw_axes(c, r, f, "stability measure z (exact at each grid point; colour rounded)");
  // Colour bar.
  double lx = f.x0 + f.w + 30, top = f.y0 + 20, hgt = 240;
  for (int i = 0; i < 120; ++i) {
    double z = zmax * (1 - 2.0 * i / 119);
    c.rgb(colour(z));
    cairo_rectangle(c.cr, lx, top + hgt * i / 120, 24, hgt / 120 + 0.6);
    cairo_fill(c.cr);
  }
  cairo_set_source_rgb(c.cr, 0, 0, 0);
  cairo_set_line_width(c.cr, 0.8);
  cairo_rectangle(c.cr, lx, top, 24, hgt);
  cairo_stroke(c.cr);
  c.text(lx + 32, top, fmt(zmax), 11, 0, 0.4);
  c.text(lx + 32, top + hgt / 2, "0", 11, 0, 0.4);
  c.text(lx + 32, top + hgt, fmt(-zmax), 11, 0, 0.4);
  c.text(lx, top - 10, "z", 14);
  double ly = top + hgt + 30;
  auto swatch = [&](const std::array<double, 3>& colour_of, const std::string& label) {
    c.rgb(colour_of);
    cairo_rectangle(c.cr, lx, ly, 24, 16);
    cairo_fill(c.cr);
    cairo_set_source_rgb(c.cr, 0, 0, 0);
    c.text(lx + 32, ly + 8, label, 11, 0, 0.4);
    ly += 26;
  };
  swatch({0.45, 0.05, 0.1}, "z = +inf (P = whole space)");
  swatch({0.6, 0.6, 0.6}, "infeasible / no z");
  ly += 4;
  boundary_marker(c, lx + 12, ly, BoundaryKind::stability);
  cairo_set_source_rgb(c.cr, 0, 0, 0);
  c.text(lx + 32, ly, "stability boundary", 11, 0, 0.4);
  c.finish();
}

// ---------------------------------------------------------------- the polyhedron picture

namespace {

struct View {
  RVec lo, hi;
  double s[3], c[3];  // display scaling: box -> [-1, 1]^3
  double az = 0.65, el = 0.42;
  double ox, oy, scale;
  std::array<double, 3> display(const std::array<double, 3>& w) const {
    return {(w[0] - c[0]) * s[0], (w[1] - c[1]) * s[1], (w[2] - c[2]) * s[2]};
  }
  // Orthographic camera: rotate about the vertical (m) axis, then tilt.
  std::array<double, 3> camera(const std::array<double, 3>& d) const {
    double x = std::cos(az) * d[0] - std::sin(az) * d[1];
    double y = std::sin(az) * d[0] + std::cos(az) * d[1];
    double up = std::cos(el) * d[2] + std::sin(el) * y;
    double depth = -std::sin(el) * d[2] + std::cos(el) * y;  // larger = farther
    return {x, up, depth};
  }
  std::pair<double, double> screen(const std::array<double, 3>& w) const {
    auto k = camera(display(w));
    return {ox + scale * k[0], oy - scale * k[1]};
  }
  double depth(const std::array<double, 3>& w) const { return camera(display(w))[2]; }
};

std::array<double, 3> d3(const RVec& v) { return {to_double(v[0]), to_double(v[1]), to_double(v[2])}; }

}  // namespace

void draw_polyhedron(const Model& model, const Analysis& a, const std::string& path, const DrawOptions& o) {
  if (model.matrix_mode || model.wrench_dim != 3 || !a.polyhedron)
    throw InputError(model.source, "", "draw needs a planar case (dimension 2, wrench space (fx, fy, m))");
  const Polyhedron& P = *a.polyhedron;
  auto [lo, hi] = default_box(P);
  BoxedPolytope B = truncate_to_box(P, lo, hi);

  Canvas cv(path, o.width, o.height);
  cairo_t* cr = cv.cr;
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

  auto path_poly = [&](const std::vector<std::array<double, 3>>& pts) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      auto [x, y] = v.screen(pts[i]);
      if (i == 0) cairo_move_to(cr, x, y);
      else cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
  };
  auto line = [&](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    auto [x1, y1] = v.screen(p);
    auto [x2, y2] = v.screen(q);
    cairo_move_to(cr, x1, y1);
    cairo_line_to(cr, x2, y2);
  };

  // The box's wireframe (thin, dashed): the truncation.
  std::array<double, 3> L = d3(lo), H = d3(hi);
  cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, 0.7);
  cairo_set_line_width(cr, 0.7);
  double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  for (int m = 0; m < 8; ++m)
    for (int axis = 0; axis < 3; ++axis)
      if (!(m & (1 << axis))) {
        std::array<double, 3> p, q;
        for (int i = 0; i < 3; ++i) p[i] = q[i] = (m & (1 << i)) ? H[i] : L[i];
        q[axis] = H[axis];
        line(p, q);
      }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);

  // Faces back to front.
  const int nearest = a.stability ? a.stability->nearest_facet : -1;
  const bool stable_finite = a.stability && a.stability->verdict == Verdict::stable && !a.stability->z.infinite;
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
    std::vector<std::array<double, 3>> pts;
    for (int vi : face.vertices) pts.push_back(d3(B.vertices[static_cast<std::size_t>(vi)]));
    path_poly(pts);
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

  // Measures at the origin.
  const std::array<double, 3> origin{0, 0, 0};
  if (stable_finite && a.stability->z.squared) {
    // Ellipsoid {w : w^T M^-1 w <= z^2}: its image has covariance z^2 J S M S J^T.
    double z2 = to_double(*a.stability->z.squared);
    double J[2][3];  // screen pixels per wrench unit (the view is affine)
    auto base = v.screen(origin);
    for (int col = 0; col < 3; ++col) {
      std::array<double, 3> e{0, 0, 0};
      e[col] = 1;
      auto p = v.screen(e);
      J[0][col] = p.first - base.first;
      J[1][col] = p.second - base.second;
    }
    double C[2][2] = {{0, 0}, {0, 0}};
    for (int r = 0; r < 2; ++r)
      for (int s = 0; s < 2; ++s)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) C[r][s] += J[r][i] * to_double(model.inertia(i, j)) * J[s][j] * z2;
    double det = C[0][0] * C[1][1] - C[0][1] * C[1][0], sq = std::sqrt(std::max(det, 0.0));
    double t = std::sqrt(std::max(C[0][0] + C[1][1] + 2 * sq, 1e-300));
    double R[2][2] = {{(C[0][0] + sq) / t, C[0][1] / t}, {C[1][0] / t, (C[1][1] + sq) / t}};
    auto [cx, cy] = v.screen(origin);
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
  if (stable_finite && a.stability->z1.squared && !a.stability->z1.infinite && a.stability->z1_factor) {
    double z1 = std::sqrt(to_double(*a.stability->z1.squared));
    const RMat& K = *a.stability->z1_factor;
    std::vector<std::array<double, 3>> tips;
    for (int i = 0; i < 3; ++i)
      for (int sg : {1, -1})
        tips.push_back({sg * z1 * to_double(K(0, i)), sg * z1 * to_double(K(1, i)), sg * z1 * to_double(K(2, i))});
    cairo_set_source_rgb(cr, 0.05, 0.55, 0.2);
    cairo_set_line_width(cr, 1.3);
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (i / 2 != j / 2) line(tips[i], tips[j]);
    cairo_stroke(cr);
  }
  if (a.stability && a.stability->nearest_point) {
    line(origin, d3(*a.stability->nearest_point));
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_set_line_width(cr, 1.8);
    cairo_stroke(cr);
    auto [x, y] = v.screen(d3(*a.stability->nearest_point));
    cairo_arc(cr, x, y, 3.5, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  {
    auto [x, y] = v.screen(origin);
    cairo_arc(cr, x, y, 4, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_fill(cr);
    cv.text(x + 6, y - 6, "0", 13);
  }
  // A coordinate triad in the corner (directions only; the box's ranges are in the legend).
  {
    double tx = 70, ty = o.height - 70;
    auto base = v.camera({0, 0, 0});
    const char* names[3] = {"fx", "fy", "m"};
    for (int axis = 0; axis < 3; ++axis) {
      std::array<double, 3> e{0, 0, 0};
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

  // Legend.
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
  cv.finish();
}

}  // namespace wrenchcert
