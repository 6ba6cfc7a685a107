// `wrenchcert check CERT.json [--case FILE]`: verify a certificate (or a
// reference file embedding one) with rational arithmetic only
// (certificate_check.h).  Exit 0 if every claim holds, 4 otherwise, 2 for a
// malformed certificate.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/certificate_check.h"

#include <iostream>

namespace wrenchcert::cli {
namespace {

struct CheckArgs {
  std::string certificate, case_path;
  bool quiet = false;
  Common* common = nullptr;
} check_args;

int run_check() {
  if (check_args.certificate == "-" && check_args.case_path == "-")
    throw UsageError("--case", "standard input can be read only once (CERT and --case are both -)");
  CertificateCheck r = check_args.case_path.empty()
                           ? check_certificate_file(check_args.certificate, check_args.common->limits)
                           : check_certificate_file_against_case(check_args.certificate, check_args.case_path,
                                                                 check_args.common->limits);
  if (!r.ok) {
    // Claims and messages quote names from the certificate: escaped.
    std::cerr << "wrenchcert: certificate " << internal::printable(check_args.certificate) << " does NOT hold\n"
              << "  failed claim: " << internal::printable(r.failed_claim) << "\n  " << internal::printable(r.message) << "\n";
    return code(ExitCode::check_failed);
  }
  if (!check_args.quiet) {
    std::string out = "certificate " + internal::printable(check_args.certificate) + " holds (checked with exact rational arithmetic):\n";
    for (const auto& line : r.verified) out += "  ok  " + internal::printable(line) + "\n";
    // Say what the proofs are about: the case text embedded in the certificate,
    // or that text and a case file on disk that is byte-for-byte the same.
    out += r.case_binding == CaseBinding::case_file
               ? "  bound to the case file " + internal::printable(r.case_file) +
                     " (same SHA-256, same content as the embedded case)\n"
               : std::string("  about the case embedded in the certificate (give --case FILE to bind it to a file)\n");
    internal::write_stdout(out);
  }
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "check", 20,
    [](CLI::App& app, Common& common) {
      check_args.common = &common;
      CLI::App* sub = app.add_subcommand("check", "verify a certificate written by `analyze --certificate` (docs/certificates.md)");
      sub->add_option("CERT", check_args.certificate, "certificate file (JSON; - for standard input)")->required();
      sub->add_option("--case", check_args.case_path, "also require that the certificate is about this case file (same SHA-256 and content)");
      sub->add_flag("--quiet", check_args.quiet, "print nothing when the certificate holds");
      common.add_limit_options(sub);
      return sub;
    },
    run_check});

}  // namespace
}  // namespace wrenchcert::cli
