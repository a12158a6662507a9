#pragma once
// The file-system checks every command makes before it reads or writes anything, so that a missing
// file, a directory where a file belongs, an output that is one of the inputs, or an unwritable
// folder is bad input (one line naming the path and the option, exit code 2) and never a library's
// exception text halfway through a command. Outputs are compared with inputs by device and inode,
// not by spelling, so `./a.json`, a symlink and a hard link to the same file are all caught.

#include <string>
#include <string_view>
#include <vector>

namespace pdw::cli {

/// An input file given as `option` (e.g. "--config"; empty for a positional argument) must exist,
/// not be a directory, and be readable. `kind` names it in the message ("cannot open the KIND").
/// Throws InputError otherwise.
void CheckInputFile(const std::string& path, const std::string& option, const std::string& kind = "file");

/// An input directory given as `option` must exist and be a directory ("not a KIND" otherwise).
/// Throws InputError otherwise.
void CheckInputDirectory(const std::string& path, const std::string& option, const std::string& kind = "directory");

/// An output file given as `option`: its folder must exist and be a writable directory, the path
/// must not be an existing directory, and it must not be the same file as any existing path of
/// `inputs` (same device and inode). Throws InputError otherwise.
void CheckOutputFile(const std::string& path, const std::string& option, const std::vector<std::string>& inputs);

/// An output directory given as `option`: it is either missing with a writable existing parent, or
/// an existing writable directory; it must not be any of `inputs` (files or directories), nor hold
/// any of them inside it (writing there could replace them). Throws InputError otherwise.
/// NOTE: an output directory *inside* an input directory is allowed: Makefile.experiments writes a
/// run's report into RUN/report, and nothing in RUN itself is touched.
void CheckOutputDirectory(const std::string& path, const std::string& option, const std::vector<std::string>& inputs);

/// `text` with every control byte (newline, carriage return, escape, ...) written as \n, \r or \xHH,
/// so that a message naming a hostile path stays one line on a terminal. Other bytes are unchanged.
std::string OneLine(std::string_view text);

}  // namespace pdw::cli
