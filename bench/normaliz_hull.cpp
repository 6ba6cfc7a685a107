// Normaliz (libnormaliz, Cone<mpz_class>) support hyperplanes of P.
#include "baselines.h"

#include <libnormaliz/libnormaliz.h>
#include <libnormaliz/version.h>

#include <mutex>
#include <vector>

namespace wrenchcert_bench {

namespace {

using wrenchcert::Integer;
using wrenchcert::Rational;

// Normaliz uses OpenMP; one thread, so that its CPU time is comparable
// with the other methods' (Google Benchmark measures the calling thread).
void init_normaliz() {
  static std::once_flag once;
  std::call_once(once, [] {
    libnormaliz::set_thread_limit(1);
    libnormaliz::setVerboseDefault(false);
  });
}

Integer lcm_of_denominators(const wrenchcert::RVec& g) {
  Integer l = 1;
  for (const auto& x : g) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  return l;
}

}  // namespace

HullCount normaliz_facets(const VRep& v) {
  init_normaliz();
  HullCount out;
  // Input type `vertices`: (L p, L) is the point p (last entry the
  // denominator); `cone`: integer multiples of the rays.
  std::vector<std::vector<mpz_class>> vertices, rays;
  for (const auto& p : v.points) {
    Integer l = lcm_of_denominators(p);
    std::vector<mpz_class> row;
    for (const auto& x : p) row.push_back(Integer(x.get_num() * (l / x.get_den())));
    row.push_back(l);
    vertices.push_back(std::move(row));
  }
  for (const auto& r : v.rays) {
    Integer l = lcm_of_denominators(r);
    std::vector<mpz_class> row;
    for (const auto& x : r) row.push_back(Integer(x.get_num() * (l / x.get_den())));
    rays.push_back(std::move(row));
  }
  try {
    libnormaliz::Cone<mpz_class> C =
        rays.empty() ? libnormaliz::Cone<mpz_class>(libnormaliz::Type::vertices, vertices)
                     : libnormaliz::Cone<mpz_class>(libnormaliz::Type::vertices, vertices, libnormaliz::Type::cone, rays);
    C.compute(libnormaliz::ConeProperty::SupportHyperplanes);
    const auto& H = C.getSupportHyperplanes();
    int count = 0;
    for (const auto& h : H) {
      // The homogenising coordinate is last; a row that is zero on w is
      // the face at infinity (x_{n+1} >= 0), not a facet of P.
      bool w_part = false;
      for (int j = 0; j < v.n; ++j) w_part = w_part || sgn(h[static_cast<std::size_t>(j)]) != 0;
      if (w_part) ++count;
    }
    out.ok = true;
    out.facets = count;
    out.raw_facets = static_cast<int>(H.size());
  } catch (const libnormaliz::NormalizException& e) {
    out.note = std::string("Normaliz: ") + e.what();
  }
  return out;
}

#define WB_STR2(x) #x
#define WB_STR(x) WB_STR2(x)
std::string normaliz_version() { return "Normaliz " WB_STR(NMZ_VERSION); }

}  // namespace wrenchcert_bench
