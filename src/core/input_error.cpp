#include "core/input_error.hpp"

#include <sstream>

namespace pdw {

std::string InputLocation(const std::string& file, int line, const std::string& key) {
  std::string out;
  if (!file.empty()) out += file;
  if (line > 0) out += ":" + std::to_string(line);
  if (!out.empty()) out += ": ";
  if (!key.empty()) out += key + ": ";
  return out;
}

void ThrowInputError(const std::string& file, int line, const std::string& key,
                     const std::string& what) {
  throw InputError(InputLocation(file, line, key) + what);
}

std::string RangeText(double lo, double hi, const std::string& unit) {
  std::ostringstream s;
  s.precision(10);
  s << "[" << lo << ", " << hi << "]";
  if (!unit.empty()) s << " " << unit;
  return s.str();
}

}  // namespace pdw
