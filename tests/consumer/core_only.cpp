// Links wrenchcert::core alone (no CGAL, qhull, GLPK or Cairo): reads and
// validates the seed case and checks what its file says by hand
// (cases/seed/seed_force_controlled.json): 3 contacts, gravity (0, -1, 0).
#include <wrenchcert/case_io.h>
#include <wrenchcert/validate.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const wrenchcert::Model model = wrenchcert::load_case(argv[1]);
    wrenchcert::validate(model);
    const wrenchcert::RVec gravity{0, -1, 0};
    if (model.contacts.size() != 3 || model.known_wrenches.size() != 1 || model.known_wrenches[0].wrench != gravity) {
      std::fprintf(stderr, "unexpected seed model\n");
      return 1;
    }
    std::printf("core: %zu contacts, gravity (0, -1, 0)\n", model.contacts.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
