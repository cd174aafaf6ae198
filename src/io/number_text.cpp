// SPDX-License-Identifier: BSD-3-Clause
#include "number_text.hpp"

#include <charconv>
#include <cstdio>
#include <limits>

namespace reuleaux::io {

std::optional<double> parse_double(std::string_view text) noexcept {
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  if (text.empty() || text.front() == '+' || text.front() == '-') {
    return std::nullopt;
  }
  if (text == ".inf" || text == ".Inf" || text == ".INF") {
    const double inf = std::numeric_limits<double>::infinity();
    return negative ? -inf : inf;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double value = 0.0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // Out-of-range decimals (1e999) are read as what they round to, infinity or zero, so that
  // the caller's range check reports them with their value.
  if (ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range) {
    const bool tiny = text.find_first_of("eE") != std::string_view::npos &&
                      text[text.find_first_of("eE") + 1] == '-';
    value = tiny ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return negative ? -value : value;
}

std::optional<std::vector<double>> parse_doubles(std::string_view text) {
  std::vector<double> out;
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (i < text.size()) {
    while (i < text.size() && space(text[i])) {
      ++i;
    }
    std::size_t j = i;
    while (j < text.size() && !space(text[j])) {
      ++j;
    }
    if (j > i) {
      const auto v = parse_double(text.substr(i, j - i));
      if (!v) {
        return std::nullopt;
      }
      out.push_back(*v);
    }
    i = j;
  }
  return out;
}

std::string number_text(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

}  // namespace reuleaux::io
