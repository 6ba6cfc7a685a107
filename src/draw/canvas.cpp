#include "draw/canvas.h"

#include <cairo-svg.h>

#include <cmath>
#include <cstdio>

namespace wrenchcert {

namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

PictureFormat picture_format_for_path(const std::string& path) {
  if (ends_with(path, ".svg")) return PictureFormat::svg;
  if (ends_with(path, ".png")) return PictureFormat::png;
  throw UsageError(path, "a picture must end in .svg or .png");
}

namespace internal {

namespace {

// Cairo's stream callback: append to the std::string behind `closure`.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Canvas::Canvas(PictureFormat format, int w, int h) : format_(format) {
  surface_ = format == PictureFormat::svg ? cairo_svg_surface_create_for_stream(append_bytes, &bytes_, w, h)
                                          : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    internal_error("draw", "cannot create a " + std::to_string(w) + " x " + std::to_string(h) + " picture: " + why);
  }
  cr = cairo_create(surface_);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  if (cr) cairo_destroy(cr);
  if (surface_) cairo_surface_destroy(surface_);
}

std::string Canvas::finish() {
  cairo_destroy(cr);
  cr = nullptr;
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (format_ == PictureFormat::png) st = cairo_surface_write_to_png_stream(surface_, append_bytes, &bytes_);
  cairo_surface_finish(surface_);  // an SVG surface writes its document now
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (st != CAIRO_STATUS_SUCCESS) internal_error("draw", std::string("cannot encode the picture: ") + cairo_status_to_string(st));
  return std::move(bytes_);
}

void Canvas::text(double x, double y, const std::string& s, double size, double align, double valign) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, x - align * ext.x_advance, y + valign * ext.height);
  cairo_show_text(cr, s.c_str());
}

namespace {

Rational pow10(long e) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e < 0 ? -e : e));
  return e < 0 ? Rational(Integer(1), p) : Rational(p);
}

long decimal_digits(const Integer& n) { return static_cast<long>(Integer(abs(n)).get_str().size()); }

// The p with 10^p <= r < 10^(p+1), r > 0.
long floor_log10(const Rational& r) {
  long p = decimal_digits(r.get_num()) - decimal_digits(r.get_den());
  while (pow10(p) > r) --p;
  while (pow10(p + 1) <= r) ++p;
  return p;
}

Integer floor_of(const Rational& q) {
  Integer f;
  mpz_fdiv_q(f.get_mpz_t(), q.get_num().get_mpz_t(), q.get_den().get_mpz_t());
  return f;
}

Integer ceil_of(const Rational& q) {
  Integer f;
  mpz_cdiv_q(f.get_mpz_t(), q.get_num().get_mpz_t(), q.get_den().get_mpz_t());
  return f;
}

std::string superscript(long e) {
  static const char* digit[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = e < 0 ? "⁻" : "";
  for (char ch : std::to_string(e < 0 ? -e : e)) out += digit[ch - '0'];
  return out;
}

// A double cannot hold q usefully: outside the normal range (0 is fine).
bool not_a_normal_double(const Rational& q) { return q != 0 && !to_normal_double(q); }

}  // namespace

std::string exact_decimal_text(const Rational& q) {
  // A denominator 2^a 5^b has at most 4 bits per decimal digit, so this many
  // significant digits is exact; to_decimal drops an exact value's trailing zeros.
  long n = decimal_digits(q.get_num()) + 4 * decimal_digits(q.get_den()) + 2;
  return to_decimal(q, static_cast<int>(n));
}

ExactAxis exact_axis(const std::string& name, const Rational& from, const Rational& to, int target) {
  ExactAxis a;
  a.from = from;
  a.to = to;
  a.title = name;
  const Rational span = to - from;
  // The step: the smallest m·10^p >= span/target, m in {1, 2, 2.5, 5, 10}.
  const Rational raw = span / target;
  long p = floor_log10(raw);
  Rational step = pow10(p + 1);
  for (Rational m : {Rational(1), Rational(2), Rational(5, 2), Rational(5)})
    if (raw <= m * pow10(p)) {
      step = m * pow10(p);
      break;
    }
  if (step == pow10(p + 1)) ++p;  // m = 10 is 1·10^(p+1)
  const Rational magnitude = std::max(abs(from), abs(to));
  a.zoomed = span * 10000 < magnitude || not_a_normal_double(step) || not_a_normal_double(magnitude);
  if (a.zoomed) {
    a.base = Rational(floor_of(from / step)) * step;
    a.unit_exponent = p;
    a.title += " = " + (a.base == 0 ? std::string() : exact_decimal_text(a.base) + " + ") + "k" +
               (p == 0 ? std::string() : "·10" + superscript(p));
  }
  for (Integer j = ceil_of(from / step); Rational(j) * step <= to; ++j) {
    Rational t = Rational(j) * step;
    a.ticks.push_back({t, a.zoomed ? exact_decimal_text((t - a.base) / pow10(p)) : fmt(to_double(t))});
  }
  return a;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace internal
}  // namespace wrenchcert
