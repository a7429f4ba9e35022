#pragma once
// Reading values from text, the one way the scene file and the command line both do it:
// locale-independent, whole strings only, finite numbers only.
#include <optional>
#include <string>
#include <vector>

namespace inkline {

/// s without leading and trailing spaces, tabs and line breaks.
std::string trim(const std::string& s);

/// s in lower case (ASCII).
std::string lower(std::string s);

/// Splits a list on commas if it has any, otherwise on whitespace. Pieces are trimmed;
/// an empty piece ("1,,2") is kept so that the caller reports it.
std::vector<std::string> split_list(const std::string& text);

/// A whole string as a finite double (decimal, a leading '+' allowed). Nothing otherwise.
std::optional<double> parse_double(const std::string& text);

/// A list of exactly n finite numbers (n = 0: any count of at least one), split as
/// split_list does; error says why not ("expected 3 numbers, got '1,2'", "'x' in '1,x,3' is
/// not a finite number") and is empty when values holds them.
struct NumberList {
  std::vector<double> values;
  std::string error;
};
NumberList parse_numbers(const std::string& text, size_t n);

/// A whole string as a decimal int. Nothing otherwise.
std::optional<int> parse_int(const std::string& text);

/// Whether s is UTF-8 text that XML and PDF metadata can hold: valid UTF-8 (shortest forms,
/// no surrogates, at most U+10FFFF) and no control character but tab and line feed.
bool is_plain_text(const std::string& s);

/// A number as the messages, --help and the docs show it: shortest of 6 significant digits
/// ("35", "2.5", "0.001").
std::string format_number(double v);

}  // namespace inkline
