// A program outside wrenchcert, built by the consumer projects next to this
// file: it loads the seed case, analyses it and exits 0 only when
// z^2 = 4489/129200 exactly (worked by hand in docs/theory.md, section 8.3;
// the seed paper reports z = 0.186).
#ifdef SEED_Z_UMBRELLA
#include <wrenchcert/wrenchcert.h>  // everything, as a find_package user may
#else
#include <wrenchcert/analyze.h>     // only what wrenchcert::analysis provides
#include <wrenchcert/case_io.h>
#endif

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s cases/seed/seed_force_controlled.json\n", argv[0]);
    return 2;
  }
  try {
#ifdef WRENCHCERT_EXPECTED_VERSION  // the package's version (wrenchcertConfigVersion.cmake) is the header's
    if (std::strcmp(wrenchcert::version(), WRENCHCERT_EXPECTED_VERSION) != 0 ||
        std::strcmp(WRENCHCERT_VERSION, WRENCHCERT_EXPECTED_VERSION) != 0) {
      std::fprintf(stderr, "version.h says %s, the package %s\n", wrenchcert::version(), WRENCHCERT_EXPECTED_VERSION);
      return 1;
    }
#endif
    const wrenchcert::Model model = wrenchcert::load_case(argv[1]);
    const wrenchcert::Analysis analysis = wrenchcert::analyze(model);
    wrenchcert::Rational expected(4489, 129200);
    expected.canonicalize();
    if (!analysis.stability || analysis.stability->z.sign != 1 || !analysis.stability->z.squared ||
        *analysis.stability->z.squared != expected) {
      std::fprintf(stderr, "z is not sqrt(4489/129200): sign %d, z^2 %s\n",
                   analysis.stability ? analysis.stability->z.sign : 0,
                   analysis.stability && analysis.stability->z.squared
                       ? wrenchcert::to_string(*analysis.stability->z.squared).c_str()
                       : "(none)");
      return 1;
    }
    std::printf("wrenchcert %s: z^2 = %s\n", wrenchcert::version(),
                wrenchcert::to_string(*analysis.stability->z.squared).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
