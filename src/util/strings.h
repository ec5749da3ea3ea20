#pragma once
// Text helpers shared by every layer: strict number parsing and near-name suggestions.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace servodem {

/// The whole of `text` as a floating-point number (LAMMPS/LIGGGHTS accept `1e-3`, `.5`,
/// `-2.`, `1.e6`); nullopt if any character is left over or the text is empty.
std::optional<double> parse_double(std::string_view text);

/// The whole of `text` as an integer; rejects `12.5` and `1e3`.
std::optional<long long> parse_integer(std::string_view text);
/// The leading number of a word made only of number characters, as LIGGGHTS 3.8 reads it
/// ("9.-5" gives 9, 4 characters unread); nullopt when the word holds anything else or
/// starts with no number.
struct LeadingNumber {
  double value;
  std::size_t used;  ///< characters that make the number
};
std::optional<LeadingNumber> parse_leading_double(std::string_view text);

/// Edit distance (insert, delete, substitute, transpose adjacent) between two words.
int edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is near enough to be a likely typo, else "".
std::string nearest_name(std::string_view word, const std::vector<std::string>& candidates);

/// ", did you mean 'x'?" or "" — appended to "unknown … 'word'" messages.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// Shortest round-trip text of a double, as `%.15g` would print it for substitutions.
std::string format_g(double value, int precision);

}  // namespace servodem
