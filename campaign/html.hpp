#pragma once
// HTML for self-contained reports: text taken from files escaped, numbers formatted, and small
// inline SVG charts, so a page needs no network, no external CSS, script, font or image.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handover {

// Text or an attribute value: & < > " ' as entities; control characters other than tab and
// newline (which HTML cannot show) as U+FFFD.
std::string escape_html(std::string_view text);

// A relative URL path: each segment percent-encoded but for unreserved characters, '/' kept.
std::string url_path(std::string_view path);

// `value` with `digits` decimals ("0.9600").
std::string fixed(double value, int digits);

// A probability's interval on a [0, 1] axis (or [0, axis_max]): the interval as a bar, the
// estimate as a dot and, when given, a requirement's threshold as a vertical line.
std::string interval_svg(double estimate, double lower, double upper,
                         std::optional<double> threshold = std::nullopt, double axis_max = 1.0);

// Bars of `counts` (a histogram), as tall as the largest; `title` is each bar's tooltip.
std::string bars_svg(const std::vector<uint64_t>& counts, const std::vector<std::string>& titles);

}  // namespace handover
