// The parameter-plane pictures of a sweep (docs/sweep.md#pictures): the
// verdict map and the heat map of z.
#include "draw/canvas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace wrenchcert {

using internal::Canvas;
using internal::ExactAxis;
using internal::fmt;

namespace {

// Positions are fractions of the exact range, (v − from)/(to − from) in
// rationals, so a range too narrow (or too far from 0) for doubles is still
// drawn; doubles only map fractions to ink.
struct PlotFrame {
  double x0, y0, w, h;  // plot rectangle (y0 = top)
  std::vector<ExactAxis> axes;
  double X(double fraction) const { return x0 + fraction * w; }
  double Y(double fraction) const { return y0 + h - fraction * h; }
};

PlotFrame frame_for(const SweepResult& r, const DrawOptions& o) {
  PlotFrame f;
  f.x0 = 80;
  f.y0 = 50;
  f.w = o.width - f.x0 - 260;
  f.h = o.height - f.y0 - 70;
  for (const auto& p : r.parameters) f.axes.push_back(internal::exact_axis(p.name, p.from, p.to));
  return f;
}

// The cell of grid point (i0, i1): halfway to its neighbours, clipped.  Grid
// point i sits at fraction i/(steps − 1) exactly.
std::array<double, 4> cell_rect(const SweepResult& r, const PlotFrame& f, int i0, int i1) {
  auto edges = [](const SweepParameter& p, int i) {
    auto at = [&](long twice_i) {
      Rational q(std::clamp(twice_i, 0L, 2L * (p.steps - 1)), 2L * (p.steps - 1));
      q.canonicalize();
      return to_double(q);
    };
    return std::make_pair(at(2L * i - 1), at(2L * i + 1));
  };
  auto [xa, xb] = edges(r.parameters[0], i0);
  double ya = 0, yb = 1;
  if (r.parameters.size() == 2) std::tie(ya, yb) = edges(r.parameters[1], i1);
  return {f.X(xa), f.Y(yb), f.X(xb) - f.X(xa), f.Y(ya) - f.Y(yb)};
}

void draw_axes(Canvas& c, const SweepResult& r, const PlotFrame& f, const std::string& title) {
  cairo_t* cr = c.cr;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, f.x0, f.y0, f.w, f.h);
  cairo_stroke(cr);
  const ExactAxis& ax = f.axes[0];
  for (const auto& t : ax.ticks) {
    double x = f.X(ax.fraction(t.value));
    cairo_move_to(cr, x, f.y0 + f.h);
    cairo_line_to(cr, x, f.y0 + f.h + 6);
    cairo_stroke(cr);
    c.text(x, f.y0 + f.h + 20, t.label, 12, 0.5);
  }
  c.text(f.x0 + f.w / 2, f.y0 + f.h + 45, ax.title, 15, 0.5);
  if (r.parameters.size() == 2) {
    const ExactAxis& ay = f.axes[1];
    for (const auto& t : ay.ticks) {
      double y = f.Y(ay.fraction(t.value));
      cairo_move_to(cr, f.x0, y);
      cairo_line_to(cr, f.x0 - 6, y);
      cairo_stroke(cr);
      c.text(f.x0 - 9, y, t.label, 12, 1, 0.5);
    }
    cairo_save(cr);
    cairo_move_to(cr, f.x0 - 55, f.y0 + f.h / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_set_font_size(cr, 15);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, ay.title.c_str(), &ext);
    cairo_rel_move_to(cr, -ext.x_advance / 2, 0);
    cairo_show_text(cr, ay.title.c_str());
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
  const Rational mid = (b.lo + b.hi) / 2;
  double x = f.axes[0].fraction(b.axis == 0 ? mid : b.fixed[0]);
  double y = r.parameters.size() == 2 ? f.axes[1].fraction(b.axis == 1 ? mid : b.fixed[1]) : 0.5;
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

std::string draw_verdict_map(const SweepResult& r, PictureFormat format, const DrawOptions& o) {
  Canvas c(format, o.width, o.height);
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
  return c.finish();
}

std::string draw_z_map(const SweepResult& r, PictureFormat format, const DrawOptions& o) {
  Canvas c(format, o.width, o.height);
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
  return c.finish();
}

}  // namespace wrenchcert
