#include "campaign/html.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace handover {

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') || c == 0x7f)
          out += "\xEF\xBF\xBD";  // U+FFFD
        else
          out += c;
    }
  }
  return out;
}

std::string url_path(std::string_view path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char c : path) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += c;
    } else {
      out += '%';
      out += hex[u >> 4];
      out += hex[u & 15];
    }
  }
  return out;
}

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return std::isnan(value) ? "-" : (value > 0 ? "inf" : "-inf");
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string interval_svg(double estimate, double lower, double upper,
                         std::optional<double> threshold, double axis_max) {
  constexpr double width = 200.0, left = 4.0;
  const double span = (width - 2 * left) / axis_max;
  auto x = [&](double p) { return fixed(left + span * std::clamp(p, 0.0, axis_max), 1); };
  std::string svg =
      "<svg class=\"interval\" width=\"200\" height=\"16\" viewBox=\"0 0 200 16\" "
      "role=\"img\" aria-label=\"interval " +
      fixed(lower, 4) + " to " + fixed(upper, 4) + "\">";
  svg += "<line x1=\"" + x(0) + "\" y1=\"8\" x2=\"" + x(axis_max) + "\" y2=\"8\" class=\"axis\"/>";
  svg += "<rect x=\"" + x(lower) + "\" y=\"4\" width=\"" +
         fixed(span * std::max(0.0,
                               std::clamp(upper, 0.0, axis_max) - std::clamp(lower, 0.0, axis_max)),
               1) +
         "\" height=\"8\" class=\"band\"/>";
  if (std::isfinite(estimate))
    svg += "<circle cx=\"" + x(estimate) + "\" cy=\"8\" r=\"3\" class=\"estimate\"/>";
  if (threshold)
    svg += "<line x1=\"" + x(*threshold) + "\" y1=\"1\" x2=\"" + x(*threshold) +
           "\" y2=\"15\" class=\"threshold\"/>";
  return svg + "</svg>";
}

std::string bars_svg(const std::vector<uint64_t>& counts, const std::vector<std::string>& titles) {
  constexpr double height = 40.0;
  const double bar = counts.size() > 12 ? 8.0 : 16.0;
  const uint64_t top =
      counts.empty() ? 1 : std::max<uint64_t>(1, *std::max_element(counts.begin(), counts.end()));
  const std::string width = fixed(bar * static_cast<double>(counts.size()), 0);
  std::string svg = "<svg class=\"bars\" width=\"" + width + "\" height=\"40\" viewBox=\"0 0 " +
                    width + " 40\" role=\"img\">";
  for (size_t i = 0; i < counts.size(); ++i) {
    const double h = height * static_cast<double>(counts[i]) / static_cast<double>(top);
    svg += "<rect x=\"" + fixed(bar * static_cast<double>(i), 1) + "\" y=\"" +
           fixed(height - h, 1) + "\" width=\"" + fixed(bar - 1.0, 1) + "\" height=\"" +
           fixed(h, 1) + "\"><title>" + escape_html(i < titles.size() ? titles[i] : "") +
           "</title></rect>";
  }
  return svg + "</svg>";
}

}  // namespace handover
