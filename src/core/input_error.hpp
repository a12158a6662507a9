#pragma once
// Bad input from a user (a config, a genome file, a command-line argument). It is thrown at the
// boundary where the input is read, caught in main(), printed as one line and turned into exit code 2.
// A walker that falls or diverges is not an error: it is data (see sim/evaluation.hpp).

#include <stdexcept>
#include <string>

namespace pdw {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats "FILE:LINE: KEY: WHAT" (LINE omitted when <= 0, FILE omitted when empty).
std::string InputLocation(const std::string& file, int line, const std::string& key);

[[noreturn]] void ThrowInputError(const std::string& file, int line, const std::string& key,
                                  const std::string& what);

/// "[lo, hi] unit" for messages that state a valid range.
std::string RangeText(double lo, double hi, const std::string& unit = "");

}  // namespace pdw
