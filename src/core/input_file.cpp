#include "core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <iterator>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"

namespace pdw {

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) ThrowInputError(path, 0, "", "cannot open the " + what + " file: it does not exist");
  if (status.type() == fs::file_type::directory) {
    ThrowInputError(path, 0, "", "is a directory; expected a " + what + " file");
  }
  errno = 0;  // so that a failed open leaves its own reason there (EACCES, most often), not an older one
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int reason = errno;
    ThrowInputError(path, 0, "", "cannot open the " + what + " file (" + (reason != 0 ? std::strerror(reason) : "unreadable") + ")");
  }
  // Read one byte past the cap, so a file of exactly max_bytes is accepted and a longer one is not.
  std::string text;
  std::vector<char> buffer(1 << 16);
  while (text.size() <= max_bytes) {
    const std::size_t want = std::min(buffer.size(), max_bytes + 1 - text.size());
    in.read(buffer.data(), static_cast<std::streamsize>(want));
    const std::streamsize got = in.gcount();
    if (got <= 0) break;
    text.append(buffer.data(), static_cast<std::size_t>(got));
  }
  if (in.bad()) ThrowInputError(path, 0, "", "cannot read the " + what + " file");
  if (text.size() > max_bytes) {
    const std::string cap = max_bytes % (std::size_t{1} << 20) == 0 ? std::to_string(max_bytes >> 20) + " MiB"
                                                                     : std::to_string(max_bytes) + " bytes";
    ThrowInputError(path, 0, "", "larger than " + cap + "; a " + what + " file is a small text file");
  }
  return text;
}

namespace {

/// Where a parse has got to: the line of the last character the parser read.
struct LinePosition {
  int line = 1;
  bool after_newline = false;  ///< the last character read was '\n': the next one starts a line
};

/// A forward iterator over the text that keeps a LinePosition, so that the JSON parser's callback
/// and errors can name a line (nlohmann reports byte offsets at best).
struct LineCountingIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at = nullptr;
  LinePosition* position = nullptr;  ///< shared by the copies the parser makes; owned by the caller
  reference operator*() const {
    // NOTE: counted when the character after a newline is read, not when the newline is, so that
    // an error at a newline names the line it ends.
    if (position->after_newline) {
      ++position->line;
      position->after_newline = false;
    }
    return *at;
  }
  LineCountingIterator& operator++() {
    if (*at == '\n') position->after_newline = true;
    ++at;
    return *this;
  }
  LineCountingIterator operator++(int) {
    LineCountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const LineCountingIterator& o) const { return at == o.at; }
};

/// "a.b.c" from the keys of the objects enclosing the current one.
std::string KeyPath(const std::vector<std::pair<std::set<std::string>, std::string>>& objects,
                    const std::string& key) {
  std::string path;
  for (std::size_t i = 0; i + 1 < objects.size(); ++i) path += objects[i].second + ".";
  return path + key;
}

}  // namespace

nlohmann::json ParseJsonInput(const std::string& text, const std::string& source) {
  using Event = nlohmann::json::parse_event_t;
  LinePosition position;
  const int& line = position.line;
  // One entry per open object: the keys seen in it and the last one (the enclosing key of the next).
  std::vector<std::pair<std::set<std::string>, std::string>> objects;
  std::string duplicate;
  int duplicate_line = 0;
  const nlohmann::json::parser_callback_t check = [&](int, Event event, nlohmann::json& parsed) {
    if (event == Event::object_start) {
      objects.emplace_back();
    } else if (event == Event::object_end && !objects.empty()) {
      objects.pop_back();
    } else if (event == Event::key && !objects.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!objects.back().first.insert(key).second && duplicate.empty()) {
        duplicate = KeyPath(objects, key);
        duplicate_line = line;
      }
      objects.back().second = key;
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(LineCountingIterator{text.data(), &position},
                              LineCountingIterator{text.data() + text.size(), &position}, check);
  } catch (const nlohmann::json::out_of_range&) {
    // NOTE: nlohmann throws out_of_range (406) for a number too large for a double, e.g. 1e999.
    ThrowInputError(source, line, "", "a number is beyond the range of a double (about 1.8e308)");
  } catch (const nlohmann::json::parse_error& e) {
    // The library's text ("[json.exception.parse_error.101] parse error at line 1, column 5:
    // syntax error while parsing value - invalid literal; last read: 'x'") keeps only its last part.
    std::string why = e.what();
    const std::size_t column = why.find(", column ");
    const std::size_t cut = why.find(": ", column == std::string::npos ? 0 : column);
    if (cut != std::string::npos) why = why.substr(cut + 2);
    ThrowInputError(source, line, "", "malformed JSON: " + why);
  } catch (const nlohmann::json::exception&) {
    ThrowInputError(source, line, "", "malformed JSON");
  }
  if (!duplicate.empty()) {
    ThrowInputError(source, duplicate_line, duplicate, "duplicate key; each key may appear once in an object");
  }
  return j;
}

}  // namespace pdw
