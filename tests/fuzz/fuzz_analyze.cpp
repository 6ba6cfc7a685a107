// libFuzzer harness: the whole pipeline parse_case -> analyze -> to_json on
// small cases.  Sizes are capped through InputLimits so every input runs in
// milliseconds.  Contract: InputError for bad input; otherwise analyze and
// the report must succeed (std::logic_error from analyze is an internal
// invariant failure = a bug, so it is not caught and libFuzzer reports it).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  wrenchcert::InputLimits limits;
  limits.max_file_bytes = 4096;
  limits.max_contacts = 6;
  limits.max_edges = 6;
  limits.max_number_digits = 30;
  limits.max_generators = 24;  // also bounds matrix-mode columns
  limits.max_joints = 4;
  wrenchcert::Model m;
  try {
    m = wrenchcert::parse_case(text, "fuzz.json", limits);
  } catch (const wrenchcert::InputError&) {
    return 0;
  }
  if (m.matrix_mode && m.wrench_dim > 6) return 0;  // keep hull sizes small
  wrenchcert::Analysis a = wrenchcert::analyze(m);
  std::string out = wrenchcert::to_json(m, a).dump(2);
  std::string txt = wrenchcert::to_text(m, a);
  if (out.empty() || txt.empty()) __builtin_trap();
  return 0;
}
