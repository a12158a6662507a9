#pragma once
// Reading a user's input file (a config, a genome): what may be read and how JSON is parsed, in one
// place, so that every bad file ends in one line naming the file (and the line, and the key) and
// exit code 2 (core/input_error.hpp), never in a library's message, a crash or an endless read.

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace pdw {

/// Bytes an input file may hold: 16 MiB, thousands of times a real config or genome. NOTE: a cap
/// rather than a size check, so that /dev/zero or a FIFO is refused too instead of read for ever.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

/// The whole text of `path`. `what` names the file's role in messages ("config", "genome").
/// Refuses (InputError) a missing or unreadable file, a directory, and anything longer than
/// `max_bytes`. Pipes and character devices are read (up to the cap), so `<(...)` works.
std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::size_t max_bytes = kMaxInputFileBytes);

/// Parses JSON text strictly: malformed text, a number beyond a double's range (1e999) and a key
/// given twice in one object are refused with InputError "SOURCE:LINE: KEY: what", never with
/// the library's message. (RFC 8259 leaves duplicate keys' meaning open; nlohmann keeps the last
/// silently, so a genome could say m_h twice and mean either.)
nlohmann::json ParseJsonInput(const std::string& text, const std::string& source);

}  // namespace pdw
