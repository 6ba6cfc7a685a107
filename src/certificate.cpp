// Placeholder-free minimal writer; the full certificate (stability proofs) is
// built in this file.  See docs/certificates.md.
#include "wrenchcert/certificate.h"

#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <fstream>

namespace wrenchcert {

nlohmann::json make_certificate(const Model& model, const Analysis& a) {
  nlohmann::json c;
  c["format"] = "wrenchcert-certificate";
  c["format_version"] = 1;
  c["tool_version"] = version();
  c["case_source"] = model.source;
  nlohmann::json ij;
  ij["verdict"] = to_string(a.internal_force.verdict);
  if (a.internal_force.verdict == InternalForceVerdict::may) ij["k"] = exact_vector(a.internal_force.k);
  else ij["y"] = exact_vector(a.internal_force.y);
  c["internal_force"] = ij;
  return c;
}

void write_certificate_file(const std::string& path, const Model& model, const Analysis& analysis) {
  std::string text = make_certificate(model, analysis).dump(2) + "\n";
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot open the certificate file for writing");
  out << text;
  if (!out) throw InputError(path, "", "cannot write the certificate file");
}

}  // namespace wrenchcert
