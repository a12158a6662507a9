#pragma once
// Numeric command-line options with their range, said once where the option is declared:
//   AddNumericOption(cmd, "--seed", seed, "Run seed", 0, UINT64_MAX);
// The text is checked when the command line is parsed, before any command does any work: it must
// be a plain decimal number of the option's type (no wrap-around of "-1" into an unsigned, no
// "nan", "inf", hex or trailing junk) within [lo, hi]. A refusal is CLI11's ValidationError,
// which main() prints as one line "pdw: --seed: -1 is out of range [0, 18446744073709551615]" and
// turns into exit code 2.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <concepts>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

namespace pdw::cli {

/// "" when `text` is a plain decimal T within [lo, hi]; otherwise what is wrong, naming the range
/// and `unit`. Pure (no CLI11), so it can be tested on its own.
template <typename T>
  requires std::integral<T> || std::floating_point<T>
std::string CheckNumber(std::string_view text, T lo, T hi, std::string_view unit = "") {
  std::ostringstream range;
  range.precision(10);
  range << "[" << +lo << ", " << +hi << "]" << (unit.empty() ? "" : " ") << unit;
  std::string_view digits = text;
  // A leading '+' is a number as people write it; from_chars does not take it.
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
  T value{};
  std::from_chars_result r{};
  if constexpr (std::floating_point<T>) {
    r = std::from_chars(digits.data(), digits.data() + digits.size(), value, std::chars_format::general);
  } else {
    r = std::from_chars(digits.data(), digits.data() + digits.size(), value, 10);
  }
  const std::string shown = "'" + std::string(text) + "'";
  if (r.ec == std::errc::result_out_of_range) return std::string(text) + " is out of range " + range.str();
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || digits.empty()) {
    if constexpr (std::integral<T>) {
      if (std::is_unsigned_v<T> && digits.size() > 1 && digits.starts_with('-') &&
          std::all_of(digits.begin() + 1, digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        return std::string(text) + " is out of range " + range.str();  // "-1" for an unsigned
      }
      return shown + " is not a whole number; allowed " + range.str();
    } else {
      return shown + " is not a number; allowed " + range.str();
    }
  }
  if constexpr (std::floating_point<T>) {
    if (!std::isfinite(value)) return shown + " is not a finite number; allowed " + range.str();
  }
  if (value < lo || value > hi) return std::string(text) + " is out of range " + range.str();
  return "";
}

/// Adds `--name` to `cmd`, storing into `value` (whose initial value is the default, shown in
/// --help) and refusing at parse time anything CheckNumber refuses. Returns the option, for
/// ->required() and the like.
template <typename T>
CLI::Option* AddNumericOption(CLI::App* cmd, const std::string& name, T& value, const std::string& description,
                              T lo, T hi, const std::string& unit = "") {
  std::ostringstream range;
  range.precision(10);
  range << "[" << +lo << ", " << +hi << "]" << (unit.empty() ? "" : " ") << unit;
  CLI::Option* option = cmd->add_option(name, value, description + " (range " + range.str() + ")");
  // NOTE: not CLI::Range: it judges the value after CLI11 has converted the text, when "-1" has
  // already wrapped to 2^64-1 in an unsigned and "nan" compares false with everything.
  option->check(CLI::Validator([lo, hi, unit](std::string& text) { return CheckNumber<T>(text, lo, hi, unit); },
                               "", "range"));
  return option;
}

}  // namespace pdw::cli
