// Strings from the user's files and command line (case and contact names,
// paths, fixture cells) printed in text output go through printable(), so a
// name cannot end a line, move the cursor or hide text on a terminal
// (docs/robustness.md#printable-text).  JSON output is escaped by the JSON
// library instead.
#pragma once

#include <string>
#include <string_view>

namespace wrenchcert::internal {

/// `s` with every byte sequence that could control a terminal written as a
/// visible escape: \n \r \t, other C0 controls, DEL and the C1 controls
/// (U+0080..U+009F) as \u00NN, the bidirectional overrides and isolates and
/// U+2028/U+2029 as \uNNNN, bytes that are not valid UTF-8 as \xNN, and the
/// backslash itself as \\ (so an escape in the output always means one).
/// Printable text, including valid non-ASCII UTF-8, is kept as is.
std::string printable(std::string_view s);

}  // namespace wrenchcert::internal
