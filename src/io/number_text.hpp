// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading numbers from text the same way for every input format (YAML scalars, XML attributes,
/// CSV cells), so that each file kind accepts the same spellings and reports the same errors.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux::io {

/// The whole of `text` read as a floating-point number: decimal forms with an optional sign
/// (".4", "-.5", "+2", "1e-3"), YAML's ".inf", "-.Inf", ".nan" (any of YAML's three casings)
/// and "inf"/"nan". nullopt for anything else, including leading or trailing characters.
[[nodiscard]] std::optional<double> parse_double(std::string_view text) noexcept;

/// Whitespace-separated numbers (an XML attribute such as xyz="0 0 1"); nullopt when a word is
/// not a number.
[[nodiscard]] std::optional<std::vector<double>> parse_doubles(std::string_view text);

/// A number for messages: %g, so 1e+200 and nan read as such.
[[nodiscard]] std::string number_text(double value);

}  // namespace reuleaux::io
