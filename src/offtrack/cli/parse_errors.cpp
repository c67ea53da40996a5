// Better words for the parser's errors. See parse_errors.hpp.
#include "offtrack/cli/parse_errors.hpp"

#include <fmt/format.h>

#include <cctype>

namespace offtrack::cli {

namespace {

/// Splits "13.75m", "-2 ft", "1e3mm", "45deg" into a decimal number and a unit of letters (or
/// ' " °); nullopt unless the text is exactly that.
std::optional<std::pair<std::string, std::string>> number_and_unit(std::string_view text) {
  std::size_t i = 0;
  const auto digit = [&](std::size_t k) {
    return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]));
  };
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  const std::size_t start_digits = i;
  while (digit(i)) ++i;
  if (i < text.size() && text[i] == '.') ++i;
  while (digit(i)) ++i;
  if (i == start_digits || (i == start_digits + 1 && text[start_digits] == '.'))
    return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t k = i + 1;
    if (k < text.size() && (text[k] == '-' || text[k] == '+')) ++k;
    if (digit(k)) {
      i = k;
      while (digit(i)) ++i;
    }
  }
  const std::string number(text.substr(0, i));
  while (i < text.size() && text[i] == ' ') ++i;
  const std::string_view unit = text.substr(i);
  if (unit.empty() || unit.size() > 4) return std::nullopt;
  for (char c : unit)
    if (!std::isalpha(static_cast<unsigned char>(c)) && c != '\'' && c != '"' &&
        static_cast<unsigned char>(c) < 0x80)
      return std::nullopt;
  return std::pair{number, std::string(unit)};
}

}  // namespace

std::optional<std::string> number_with_unit_message(std::string_view parser_message) {
  std::string_view option, value;
  constexpr std::string_view convert = "Could not convert: ";
  constexpr std::string_view allowed_head = "The value ",
                             allowed_tail = " is not an allowed value for ";
  if (parser_message.starts_with(convert)) {
    const std::string_view rest = parser_message.substr(convert.size());
    const std::size_t eq = rest.find(" = ");
    if (eq == std::string_view::npos) return std::nullopt;
    option = rest.substr(0, eq);
    value = rest.substr(eq + 3);
  } else if (parser_message.starts_with(allowed_head)) {
    const std::string_view rest = parser_message.substr(allowed_head.size());
    const std::size_t at = rest.rfind(allowed_tail);
    if (at == std::string_view::npos) return std::nullopt;
    value = rest.substr(0, at);
    option = rest.substr(at + allowed_tail.size());
  } else {
    return std::nullopt;
  }
  const auto split = number_and_unit(value);
  if (!split) return std::nullopt;
  return fmt::format(
      "option '{}': expects a number without units: use --units or write {} (got '{}')", option,
      split->first, value);
}

}  // namespace offtrack::cli
