// libFuzzer harness: parse_case on arbitrary bytes.  The contract
// (case_io.h): return a Model or throw InputError; nothing else, never a
// crash, a hang or a sanitizer report.  Any other exception escapes and
// libFuzzer reports it as a crash (deliberately).
#include "wrenchcert/case_io.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  wrenchcert::InputLimits limits;
  // Default limits except the digit bound, so that one input stays fast.
  limits.max_number_digits = 200;
  try {
    wrenchcert::Model m = wrenchcert::parse_case(text, "fuzz.json", limits);
    (void)m;
  } catch (const wrenchcert::InputError& e) {
    // Every refusal names the file.
    if (e.file() != "fuzz.json") __builtin_trap();
  }
  return 0;
}
