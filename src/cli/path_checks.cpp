#include "cli/path_checks.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "core/input_error.hpp"

namespace pdw::cli {
namespace {

namespace fs = std::filesystem;

/// The identity of an existing file or directory (symlinks followed), or nothing.
struct FileId {
  dev_t dev;
  ino_t ino;
  bool directory;
  bool operator==(const FileId& o) const { return dev == o.dev && ino == o.ino; }
};

std::optional<FileId> Identify(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino, S_ISDIR(st.st_mode)};
}

std::string Why(int error) { return std::strerror(error); }

/// The folder an output file goes into ("." for a bare name).
std::string Parent(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

void CheckWritableDirectory(const std::string& file, const std::string& option, const std::string& dir) {
  const std::optional<FileId> id = Identify(dir);
  if (!id) ThrowInputError(file, 0, option, "the directory " + dir + " does not exist");
  if (!id->directory) ThrowInputError(file, 0, option, dir + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    ThrowInputError(file, 0, option, "cannot write into the directory " + dir + " (" + Why(errno) + ")");
  }
}

}  // namespace

void CheckInputFile(const std::string& path, const std::string& option, const std::string& kind) {
  if (path.empty()) ThrowInputError("", 0, option, "an empty path");
  const std::optional<FileId> id = Identify(path);
  if (!id) ThrowInputError(path, 0, option, "cannot open the " + kind + " (" + Why(errno) + ")");
  if (id->directory) ThrowInputError(path, 0, option, "cannot open the " + kind + " (it is a directory)");
  if (::access(path.c_str(), R_OK) != 0) ThrowInputError(path, 0, option, "cannot open the " + kind + " (" + Why(errno) + ")");
}

void CheckInputDirectory(const std::string& path, const std::string& option, const std::string& kind) {
  if (path.empty()) ThrowInputError("", 0, option, "an empty path");
  const std::optional<FileId> id = Identify(path);
  if (!id) ThrowInputError(path, 0, option, "not a " + kind + " (" + Why(errno) + ")");
  if (!id->directory) ThrowInputError(path, 0, option, "not a " + kind + " (it is not a directory)");
}

void CheckOutputFile(const std::string& path, const std::string& option, const std::vector<std::string>& inputs) {
  if (path.empty()) ThrowInputError("", 0, option, "an empty path");
  CheckWritableDirectory(path, option, Parent(path));
  const std::optional<FileId> out = Identify(path);
  if (!out) return;
  if (out->directory) ThrowInputError(path, 0, option, "is a directory, expected a file");
  for (const std::string& input : inputs) {
    if (!input.empty() && Identify(input) == out) {
      ThrowInputError(path, 0, option, "is the input " + input + " (the same file); refusing to overwrite an input");
    }
  }
}

void CheckOutputDirectory(const std::string& path, const std::string& option, const std::vector<std::string>& inputs) {
  if (path.empty()) ThrowInputError("", 0, option, "an empty path");
  const std::optional<FileId> out = Identify(path);
  if (!out) {
    // create_directories makes the missing ones; the nearest existing ancestor must take them.
    fs::path p = fs::path(path).parent_path();
    while (!p.empty() && !Identify(p.string())) p = p.parent_path();
    CheckWritableDirectory(path, option, p.empty() ? "." : p.string());
    return;
  }
  if (!out->directory) ThrowInputError(path, 0, option, "exists and is not a directory");
  CheckWritableDirectory(path, option, path);
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    // Walk up from the input through its real ancestors: meeting the output means it is inside.
    const fs::path real = fs::weakly_canonical(fs::absolute(input, ec), ec);
    if (ec) continue;
    for (fs::path p = real;; p = p.parent_path()) {
      if (Identify(p.string()) == out) {
        ThrowInputError(path, 0, option, p == real ? "is the input " + input + "; refusing to write into an input"
                                                   : "holds the input " + input + "; writing there could replace it");
      }
      if (p == p.parent_path()) break;
    }
  }
}

std::string OneLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace pdw::cli
