// The support region of the centre of mass (docs/theory.md#support-region)
// as a picture in the region's own axes: the region shaded (the frame cut
// by its constraints, exactly), the contacts projected, the centre of mass
// marked inside, on the boundary or outside (decided exactly), a legend and
// labelled axes.  A planar task's region is an interval on its axis.
#include "analysis/support_region.h"
#include "draw/canvas.h"
#include "draw/region_view.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wrenchcert {

namespace internal {

const char* to_string(Placement p) {
  switch (p) {
    case Placement::inside: return "inside";
    case Placement::boundary: return "on the boundary";
    case Placement::outside: return "outside";
  }
  return "?";
}

Placement place_in_region(const SupportRegion& r, const RVec& u) {
  if (r.kind == RegionKind::empty) return Placement::outside;
  bool tight = false;
  for (const auto& c : r.constraints) {
    const Rational v = dot(c.a, u);
    if (v > c.b) return Placement::outside;
    if (v == c.b && !is_zero(c.a)) tight = true;
  }
  return tight ? Placement::boundary : Placement::inside;
}

namespace {

// One Sutherland–Hodgman step: the part of the convex polygon with a.p <= b.
std::vector<RVec> clip(const std::vector<RVec>& poly, const RVec& a, const Rational& b) {
  std::vector<RVec> out;
  const std::size_t k = poly.size();
  for (std::size_t i = 0; i < k; ++i) {
    const RVec& p = poly[i];
    const RVec& q = poly[(i + 1) % k];
    const Rational fp = dot(a, p) - b, fq = dot(a, q) - b;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) out.push_back(p + (fp / (fp - fq)) * (q - p));
  }
  // Drop repeats (a vertex on the line comes in once from each side).
  std::vector<RVec> distinct;
  for (const auto& p : out)
    if (distinct.empty() || p != distinct.back()) distinct.push_back(p);
  while (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
  return distinct;
}

}  // namespace

std::vector<RVec> clip_region(const SupportRegion& r, const RVec& lo, const RVec& hi) {
  if (r.kind == RegionKind::empty) return {};
  if (lo.size() == 1) {
    Rational l = lo[0], h = hi[0];
    for (const auto& c : r.constraints) {
      const Rational& a = c.a[0];
      if (a == 0) {
        if (c.b < 0) return {};
      } else if (a > 0) {
        h = std::min(h, Rational(c.b / a));
      } else {
        l = std::max(l, Rational(c.b / a));
      }
    }
    if (l > h) return {};
    if (l == h) return {{l}};
    return {{l}, {h}};
  }
  std::vector<RVec> poly{{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}};
  for (const auto& c : r.constraints) {
    if (poly.empty()) break;
    poly = clip(poly, c.a, c.b);
  }
  return poly;
}

RVec project(const RVec& point, const std::vector<int>& axes) {
  RVec u;
  for (int a : axes) u.push_back(point[static_cast<std::size_t>(a)]);
  return u;
}

Frame region_frame(const Model& model, const SupportRegion& r, const Rational& aspect) {
  const std::size_t d = r.axes.size();
  std::vector<RVec> pts(r.vertices.begin(), r.vertices.end());
  for (const auto& c : model.contacts) pts.push_back(project(c.position, r.axes));
  pts.push_back(project(model.center_of_mass, r.axes));
  auto bounds = [&](RVec& lo, RVec& hi) {
    lo = hi = pts.front();
    for (const auto& p : pts)
      for (std::size_t i = 0; i < d; ++i) {
        lo[i] = std::min(lo[i], p[i]);
        hi[i] = std::max(hi[i], p[i]);
      }
  };
  Frame f;
  bounds(f.lo, f.hi);
  // A piece of every ray, a third of the frame's size long, from every vertex.
  if (r.kind == RegionKind::unbounded && !r.rays.empty()) {
    Rational size = 0;
    for (std::size_t i = 0; i < d; ++i) size = std::max(size, Rational(f.hi[i] - f.lo[i]));
    if (size == 0) size = 1;
    for (std::size_t v = 0; v < r.vertices.size(); ++v)
      for (const auto& ray : r.rays) {
        Rational m = 0;
        for (const auto& x : ray) m = std::max(m, Rational(abs(x)));
        if (m != 0) pts.push_back(pts[v] + (size / (3 * m)) * ray);
      }
    bounds(f.lo, f.hi);
  }
  for (std::size_t i = 0; i < d; ++i) {
    Rational span = f.hi[i] - f.lo[i];
    if (span == 0) span = 1;
    f.lo[i] -= span / 8;
    f.hi[i] += span / 8;
  }
  if (d == 2) {  // width / height = aspect: lengthen the short side about its centre
    const Rational w = f.hi[0] - f.lo[0], h = f.hi[1] - f.lo[1];
    if (w < aspect * h) {
      const Rational grow = (aspect * h - w) / 2;
      f.lo[0] -= grow;
      f.hi[0] += grow;
    } else if (w > aspect * h) {
      const Rational grow = (w / aspect - h) / 2;
      f.lo[1] -= grow;
      f.hi[1] += grow;
    }
  }
  return f;
}

}  // namespace internal

using internal::Canvas;
using internal::Placement;

namespace {

using Colour = std::array<double, 3>;
const Colour kRegion{0.20, 0.62, 0.30}, kInside{0.05, 0.55, 0.15}, kBoundary{0.95, 0.55, 0.05}, kOutside{0.85, 0.1, 0.1};
const Colour kEnvironment{0.25, 0.25, 0.25}, kPosition{0.15, 0.35, 0.85}, kForce{0.55, 0.2, 0.7};

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

// Short exact text: p/q, or a 6-digit decimal when that would be long.
std::string short_text(const Rational& q) {
  std::string s = to_string(q);
  return s.size() <= 14 ? s : to_decimal(q, 6);
}

std::string point_text(const RVec& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + short_text(p[i]);
  return s + ")";
}

// The plot rectangle in pixels and the exact frame it shows.
struct Plot {
  double left, top, right, bottom;
  internal::ExactAxis x, y;  // y unused for a 1-D region
  bool two_d = true;
  double sx(const Rational& v) const { return left + (right - left) * x.fraction(v); }
  double sy(const Rational& v) const { return two_d ? bottom - (bottom - top) * y.fraction(v) : (top + bottom) / 2; }
  std::pair<double, double> at(const RVec& u) const { return {sx(u[0]), two_d ? sy(u[1]) : (top + bottom) / 2}; }
};

void draw_axes(Canvas& cv, const Plot& p) {
  cairo_t* cr = cv.cr;
  cairo_set_line_width(cr, 0.6);
  for (const auto& t : p.x.ticks) {
    const double x = p.sx(t.value);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x, p.top);
    cairo_line_to(cr, x, p.bottom);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cv.text(x, p.bottom + 16, t.label, 11, 0.5, 0);
  }
  if (p.two_d)
    for (const auto& t : p.y.ticks) {
      const double y = p.sy(t.value);
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, p.left, y);
      cairo_line_to(cr, p.right, y);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      cv.text(p.left - 6, y, t.label, 11, 1, 0.4);
    }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, p.left, p.top, p.right - p.left, p.bottom - p.top);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cv.text((p.left + p.right) / 2, p.bottom + 38, p.x.title, 13, 0.5, 0);
  if (p.two_d) {
    cairo_save(cr);
    cairo_translate(cr, p.left - 52, (p.top + p.bottom) / 2);
    cairo_rotate(cr, -M_PI / 2);
    cv.text(0, 0, p.y.title, 13, 0.5, 0);
    cairo_restore(cr);
  }
}

// The side of the frame the edge ab lies on: (axis, -1 low / +1 high), or axis -1.
std::pair<int, int> frame_side(const RVec& a, const RVec& b, const internal::Frame& f) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == f.lo[i] && b[i] == f.lo[i]) return {static_cast<int>(i), -1};
    if (a[i] == f.hi[i] && b[i] == f.hi[i]) return {static_cast<int>(i), 1};
  }
  return {-1, 0};
}

// An arrow at (x, y) pointing along the screen direction (dx, dy): "goes on".
void arrow(cairo_t* cr, double x, double y, double dx, double dy) {
  const double px = -dy, py = dx;  // perpendicular
  cairo_new_path(cr);
  cairo_move_to(cr, x - 16 * dx, y - 16 * dy);
  cairo_line_to(cr, x - 6 * dx, y - 6 * dy);
  cairo_set_line_width(cr, 2);
  cairo_stroke(cr);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x - 8 * dx + 5 * px, y - 8 * dy + 5 * py);
  cairo_line_to(cr, x - 8 * dx - 5 * px, y - 8 * dy - 5 * py);
  cairo_close_path(cr);
  cairo_fill(cr);
}

// The region cut to the frame: filled, its own edges solid, the frame's dashed.
void draw_region_2d(Canvas& cv, const Plot& p, const std::vector<RVec>& poly, const internal::Frame& f) {
  cairo_t* cr = cv.cr;
  if (poly.empty()) return;
  Rational area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const RVec& a = poly[i];
    const RVec& b = poly[(i + 1) % poly.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  if (area == 0) {  // a point or a segment: its extreme points, thick
    auto ends = std::minmax_element(poly.begin(), poly.end());
    auto [x0, y0] = p.at(*ends.first);
    auto [x1, y1] = p.at(*ends.second);
    cv.rgb(kRegion);
    cairo_set_line_width(cr, 5);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    return;
  }
  for (std::size_t i = 0; i < poly.size(); ++i) {
    auto [x, y] = p.at(poly[i]);
    if (i == 0) cairo_move_to(cr, x, y);
    else cairo_line_to(cr, x, y);
  }
  cairo_close_path(cr);
  cv.rgb(kRegion, 0.3);
  cairo_fill(cr);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const RVec& a = poly[i];
    const RVec& b = poly[(i + 1) % poly.size()];
    const auto [axis, side] = frame_side(a, b, f);
    const bool frame = axis >= 0;
    auto [x0, y0] = p.at(a);
    auto [x1, y1] = p.at(b);
    double dash[] = {6, 4};
    cairo_set_dash(cr, frame ? dash : nullptr, frame ? 2 : 0, 0);
    cv.rgb(kRegion);
    cairo_set_line_width(cr, frame ? 3 : 2);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
    if (frame) {  // the region goes on beyond this side of the frame
      cairo_set_dash(cr, nullptr, 0, 0);
      const double dx = axis == 0 ? side : 0, dy = axis == 1 ? -side : 0;  // screen y points down
      arrow(cr, (x0 + x1) / 2 - 4 * dx, (y0 + y1) / 2 - 4 * dy, dx, dy);
    }
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

// 1-D: a band across the plot over the interval; an end at the frame dashed.
void draw_region_1d(Canvas& cv, const Plot& p, const std::vector<RVec>& ends, const internal::Frame& f) {
  cairo_t* cr = cv.cr;
  if (ends.empty()) return;
  if (ends.front()[0] == f.lo[0] && ends.back()[0] == f.hi[0]) {  // everywhere: the whole frame
    cv.rgb(kRegion, 0.3);
    cairo_rectangle(cr, p.left, p.top, p.right - p.left, p.bottom - p.top);
    cairo_fill(cr);
    return;
  }
  const double x0 = p.sx(ends.front()[0]), x1 = p.sx(ends.back()[0]), yc = (p.top + p.bottom) / 2;
  if (ends.size() == 1) {
    cv.rgb(kRegion);
    cairo_set_line_width(cr, 4);
    cairo_move_to(cr, x0, yc - 40);
    cairo_line_to(cr, x0, yc + 40);
    cairo_stroke(cr);
    return;
  }
  cv.rgb(kRegion, 0.3);
  cairo_rectangle(cr, x0, yc - 40, x1 - x0, 80);
  cairo_fill(cr);
  for (const auto& e : ends) {
    const bool frame = e[0] == f.lo[0] || e[0] == f.hi[0];
    double dash[] = {6, 4};
    cairo_set_dash(cr, frame ? dash : nullptr, frame ? 2 : 0, 0);
    cv.rgb(kRegion);
    cairo_set_line_width(cr, frame ? 3 : 2.5);
    const double x = p.sx(e[0]);
    cairo_move_to(cr, x, yc - 40);
    cairo_line_to(cr, x, yc + 40);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    if (frame) {
      const double dx = e[0] == f.hi[0] ? 1 : -1;
      arrow(cr, x - 4 * dx, yc - 20, dx, 0);
      arrow(cr, x - 4 * dx, yc + 20, dx, 0);
    }
  }
}

void contact_marker(cairo_t* cr, ContactKind kind, double x, double y) {
  cairo_new_path(cr);  // a text leaves a current point behind
  switch (kind) {
    case ContactKind::environment:
      cairo_move_to(cr, x, y - 6);
      cairo_line_to(cr, x + 5.5, y + 4);
      cairo_line_to(cr, x - 5.5, y + 4);
      cairo_close_path(cr);
      cairo_set_source_rgb(cr, kEnvironment[0], kEnvironment[1], kEnvironment[2]);
      cairo_fill(cr);
      break;
    case ContactKind::position_controlled:
      cairo_rectangle(cr, x - 4.5, y - 4.5, 9, 9);
      cairo_set_source_rgb(cr, kPosition[0], kPosition[1], kPosition[2]);
      cairo_fill(cr);
      break;
    case ContactKind::force_controlled:
      cairo_move_to(cr, x, y - 6);
      cairo_line_to(cr, x + 6, y);
      cairo_line_to(cr, x, y + 6);
      cairo_line_to(cr, x - 6, y);
      cairo_close_path(cr);
      cairo_set_source_rgb(cr, kForce[0], kForce[1], kForce[2]);
      cairo_set_line_width(cr, 1.8);
      cairo_stroke(cr);
      break;
  }
}

const Colour& placement_colour(Placement pl) {
  return pl == Placement::inside ? kInside : pl == Placement::boundary ? kBoundary : kOutside;
}

void com_marker(Canvas& cv, Placement pl, double x, double y) {
  cairo_t* cr = cv.cr;
  cairo_new_path(cr);  // a text leaves a current point behind
  cv.rgb(placement_colour(pl));
  cairo_set_line_width(cr, 2.2);
  cairo_arc(cr, x, y, 7, 0, 2 * M_PI);
  cairo_stroke(cr);
  cairo_move_to(cr, x - 10, y);
  cairo_line_to(cr, x + 10, y);
  cairo_move_to(cr, x, y - 10);
  cairo_line_to(cr, x, y + 10);
  cairo_set_line_width(cr, 1.4);
  cairo_stroke(cr);
}

std::string kind_text(const SupportRegion& r) {
  switch (r.kind) {
    case RegionKind::polygon:
      return r.vertices.size() == 1 ? "a point" : r.vertices.size() == 2 ? "a segment"
                                                                         : "polygon, " + std::to_string(r.vertices.size()) + " vertices";
    case RegionKind::interval: return r.vertices.size() == 1 ? "a point" : "interval";
    case RegionKind::unbounded: return "unbounded";
    case RegionKind::empty: return "empty";
    case RegionKind::everywhere: return "everywhere";
  }
  return "?";
}

void draw_legend(Canvas& cv, const Model& model, const Analysis& a, const SupportRegion& r, Placement pl,
                 const DrawOptions& o) {
  cairo_t* cr = cv.cr;
  double lx = o.width - 270, ly = 64;
  auto line = [&](const std::string& s, double size = 11, double gap = 16) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cv.text(lx, ly, s, size, 0, 0.4);
    ly += gap;
  };
  auto item = [&](auto&& mark, const std::string& label) {
    mark(lx + 10, ly);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cv.text(lx + 28, ly, label, 11, 0, 0.4);
    ly += 22;
  };
  item(
      [&](double x, double y) {
        cv.rgb(kRegion, 0.3);
        cairo_rectangle(cr, x - 10, y - 7, 20, 14);
        cairo_fill(cr);
        cv.rgb(kRegion);
        cairo_set_line_width(cr, 2);
        cairo_rectangle(cr, x - 10, y - 7, 20, 14);
        cairo_stroke(cr);
      },
      "region: " + kind_text(r));
  if (r.kind == RegionKind::unbounded || r.kind == RegionKind::everywhere)
    item(
        [&](double x, double y) {
          double dash[] = {4, 3};
          cairo_set_dash(cr, dash, 2, 0);
          cv.rgb(kRegion);
          cairo_set_line_width(cr, 3);
          cairo_move_to(cr, x + 10, y - 8);
          cairo_line_to(cr, x + 10, y + 8);
          cairo_stroke(cr);
          cairo_set_dash(cr, nullptr, 0, 0);
          arrow(cr, x + 6, y, 1, 0);
        },
        "on the frame: it goes on beyond");
  bool kinds[3] = {false, false, false};
  for (const auto& c : model.contacts) kinds[static_cast<int>(c.kind)] = true;
  const ContactKind all[3] = {ContactKind::environment, ContactKind::position_controlled, ContactKind::force_controlled};
  for (int k = 0; k < 3; ++k)
    if (kinds[k])
      item([&](double x, double y) { contact_marker(cr, all[k], x, y); }, std::string(to_string(all[k])) + " contact");
  item([&](double x, double y) { com_marker(cv, pl, x, y); }, std::string("centre of mass: ") + internal::to_string(pl));
  ly += 6;
  if (a.stability) line(std::string("verdict there: ") + to_string(a.stability->verdict), 11);
  std::string coords = "coordinates (";
  for (std::size_t i = 0; i < r.axes.size(); ++i) coords += (i ? ", " : "") + std::string(axis_name(r.axes[i]));
  int g = -1;
  for (std::size_t i = 0; i < model.gravity_direction.size(); ++i)
    if (model.gravity_direction[i] != 0) g = static_cast<int>(i);
  line(coords + "); gravity along " + (g >= 0 ? std::string(axis_name(g)) : std::string("-")), 11);
  line("inside / outside decided exactly", 11, 22);
  if (!r.vertices.empty()) {
    line(r.kind == RegionKind::unbounded ? "boundary points (exact):" : "vertices (exact):", 11);
    const std::size_t shown = std::min<std::size_t>(r.vertices.size(), 10);
    for (std::size_t i = 0; i < shown; ++i) line("  " + point_text(r.vertices[i]), 10, 14);
    if (shown < r.vertices.size()) line("  ... " + std::to_string(r.vertices.size() - shown) + " more", 10, 14);
  }
  if (!r.rays.empty()) {
    ly += 4;
    line("rays:", 11);
    for (const auto& ray : r.rays) line("  " + point_text(ray), 10, 14);
  }
}

}  // namespace

std::string draw_support_region(const Model& model, const Analysis& a, PictureFormat format, const DrawOptions& o) {
  if (model.matrix_mode)
    throw InputError(model.source, "", "the support region needs contacts: matrix mode has no centre of mass to move");
  Measured<SupportRegion> computed;
  const Measured<SupportRegion>* m = nullptr;
  if (a.quality) {
    m = &a.quality->support_region;
  } else {
    computed = internal::support_region(model, a.data, o.hull, a.polyhedron ? &*a.polyhedron : nullptr);
    m = &computed;
  }
  if (!m->available()) throw InputError(model.source, "/object/gravity_direction", "no support region to draw: " + m->unavailable);
  const SupportRegion& r = *m->value;

  Canvas cv(format, o.width, o.height);
  Plot p{80, 60, static_cast<double>(o.width) - 300, static_cast<double>(o.height) - 70, {}, {}, r.axes.size() == 2};
  // The frame in the plot's proportions (2-D), so that shapes are not distorted.
  Rational aspect(static_cast<long>(p.right - p.left), static_cast<long>(p.bottom - p.top));
  aspect.canonicalize();
  const internal::Frame f = internal::region_frame(model, r, aspect);
  p.x = internal::exact_axis(axis_name(r.axes[0]), f.lo[0], f.hi[0]);
  if (p.two_d) p.y = internal::exact_axis(axis_name(r.axes[1]), f.lo[1], f.hi[1]);

  cairo_set_source_rgb(cv.cr, 0, 0, 0);
  cv.text(20, 30, "support region of the centre of mass: " + model.name, 15);
  draw_axes(cv, p);
  const std::vector<RVec> cut = internal::clip_region(r, f.lo, f.hi);
  cairo_save(cv.cr);
  cairo_rectangle(cv.cr, p.left, p.top, p.right - p.left, p.bottom - p.top);
  cairo_clip(cv.cr);
  if (p.two_d) draw_region_2d(cv, p, cut, f);
  else draw_region_1d(cv, p, cut, f);
  if (r.kind == RegionKind::empty) {
    cairo_set_source_rgb(cv.cr, 0.6, 0.1, 0.1);
    cv.text((p.left + p.right) / 2, p.top + 30, "empty: no centre of mass balances", 14, 0.5, 0);
  }
  if (!p.two_d) {  // the axis the contacts and the centre of mass sit on
    cairo_set_source_rgb(cv.cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cv.cr, 1);
    cairo_move_to(cv.cr, p.left, (p.top + p.bottom) / 2);
    cairo_line_to(cv.cr, p.right, (p.top + p.bottom) / 2);
    cairo_stroke(cv.cr);
  }
  cairo_restore(cv.cr);  // the markers lie inside the frame; their labels may reach past it
  const bool label = model.contacts.size() <= 16;
  for (const auto& c : model.contacts) {
    auto [x, y] = p.at(internal::project(c.position, r.axes));
    contact_marker(cv.cr, c.kind, x, y);
    if (label) {
      cairo_set_source_rgb(cv.cr, 0.2, 0.2, 0.2);
      cv.text(x + 8, y + 14, c.name, 10);
    }
  }
  const RVec com = internal::project(model.center_of_mass, r.axes);
  const Placement pl = internal::place_in_region(r, com);
  auto [cx, cy] = p.at(com);
  com_marker(cv, pl, cx, cy);
  cv.rgb(placement_colour(pl));
  cv.text(cx + 12, cy - 10, std::string("centre of mass (") + internal::to_string(pl) + ")", 11);
  draw_legend(cv, model, a, r, pl, o);
  return cv.finish();
}

}  // namespace wrenchcert
