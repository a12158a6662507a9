#pragma once
// User strings (run folder names, titles, config values) on their way into a gnuplot script or the
// HTML page. A run folder's name may hold any byte but '/' and NUL: a newline, quotes, backquotes,
// `$(...)`, `<script>`, bytes that are not UTF-8. Every user string reaches a script or the page only
// through one of these, so a name can never become a gnuplot command (gnuplot runs shell commands
// through `system` and backquotes) or markup.

#include <cstddef>
#include <string>
#include <string_view>

namespace pdw::reports {

/// Bytes of the valid UTF-8 sequence that starts at s[i] (1 for ASCII), or 0 when the bytes there
/// are not one (a stray continuation byte, a truncated, overlong or surrogate form, above U+10FFFF).
std::size_t Utf8SequenceLength(std::string_view s, std::size_t i);

/// `s` made harmless inside a gnuplot single-quoted string: ASCII letters, digits, space and
/// `_-.,:;()+=/#%&<>[]{}~!?*^|`, and whole valid UTF-8 sequences above ASCII, are kept; every other
/// byte (quotes, backquotes, backslash, `@`, `$`, control bytes such as a newline, invalid UTF-8)
/// becomes '?'. The result cannot end the literal or the line it is on.
/// NOTE: a whitelist, not escaping: gnuplot's quoting rules differ between its string kinds and
/// versions, and a figure title loses nothing that matters by showing '?'.
std::string GnuplotText(std::string_view s);

/// `s` as HTML text or a double- or single-quoted attribute value: & < > " ' become entities, and
/// every byte that is not part of valid UTF-8 becomes U+FFFD, so a run named `<script>` shows as
/// text and the page stays valid UTF-8.
std::string HtmlText(std::string_view s);

}  // namespace pdw::reports
