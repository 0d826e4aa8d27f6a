#include "campaign/junit_xml.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace handover {
namespace {

std::string escape_xml(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        continue;
      case '<':
        out += "&lt;";
        continue;
      case '>':
        out += "&gt;";
        continue;
      default:
        break;
    }
    if (attribute) {
      switch (c) {
        case '"':
          out += "&quot;";
          continue;
        case '\'':
          out += "&apos;";
          continue;
        case '\t':
          out += "&#9;";
          continue;
        case '\n':
          out += "&#10;";
          continue;
        case '\r':
          out += "&#13;";
          continue;
        default:
          break;
      }
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && c != '\t' && c != '\n' && c != '\r')
      out += "\xEF\xBF\xBD";  // U+FFFD: XML 1.0 has no way to write these
    else
      out += c;
  }
  return out;
}

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

}  // namespace

std::string escape_xml_text(std::string_view text) { return escape_xml(text, false); }

std::string escape_xml_attribute(std::string_view text) { return escape_xml(text, true); }

std::string junit_xml(const JUnitTestSuite& suite) {
  const auto count = [&](JUnitTestCase::Result result) {
    return std::to_string(
        std::count_if(suite.cases.begin(), suite.cases.end(),
                      [&](const JUnitTestCase& c) { return c.result == result; }));
  };
  const std::string counts = " tests=\"" + std::to_string(suite.cases.size()) + "\" failures=\"" +
                             count(JUnitTestCase::Result::failure) + "\" errors=\"" +
                             count(JUnitTestCase::Result::error) + "\"";
  const std::string name = escape_xml_attribute(suite.name);
  const std::string time = format_seconds(suite.time_s);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"" << name << "\"" << counts << " time=\"" << time << "\">\n"
      << "  <testsuite name=\"" << name << "\"" << counts << " skipped=\"0\" time=\"" << time
      << "\">\n";
  if (!suite.properties.empty()) {
    xml << "    <properties>\n";
    for (const auto& [key, value] : suite.properties)
      xml << "      <property name=\"" << escape_xml_attribute(key) << "\" value=\""
          << escape_xml_attribute(value) << "\"/>\n";
    xml << "    </properties>\n";
  }
  for (const JUnitTestCase& c : suite.cases) {
    xml << "    <testcase name=\"" << escape_xml_attribute(c.name) << "\" classname=\""
        << escape_xml_attribute(c.classname) << "\" time=\"" << format_seconds(c.time_s) << "\"";
    if (c.result == JUnitTestCase::Result::passed && c.text.empty()) {
      xml << "/>\n";
      continue;
    }
    xml << ">\n";
    if (c.result == JUnitTestCase::Result::passed) {
      xml << "      <system-out>" << escape_xml_text(c.text) << "</system-out>\n";
    } else {
      const char* element = c.result == JUnitTestCase::Result::failure ? "failure" : "error";
      xml << "      <" << element << " message=\"" << escape_xml_attribute(c.message)
          << "\" type=\"" << escape_xml_attribute(c.type) << "\">" << escape_xml_text(c.text)
          << "</" << element << ">\n";
    }
    xml << "    </testcase>\n";
  }
  xml << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

}  // namespace handover
