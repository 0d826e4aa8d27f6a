#pragma once
// JUnit XML, the test report CI systems read (Jenkins, GitLab, GitHub Actions reporters): a
// <testsuites> document of one <testsuite> whose <testcase>s carry a <failure> or an <error>.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handover {

struct JUnitTestCase {
  enum class Result { passed, failure, error };

  std::string name;
  std::string classname;
  double time_s = 0.0;
  Result result = Result::passed;
  std::string message;  // a failure's or error's one-line summary (an attribute)
  std::string type;     // its kind, e.g. "violated"
  std::string text;     // a failure's or error's body; a passed case's <system-out>
};

struct JUnitTestSuite {
  std::string name;
  double time_s = 0.0;
  std::vector<std::pair<std::string, std::string>> properties;  // <property name= value=>
  std::vector<JUnitTestCase> cases;
};

// The document, with tests/failures/errors counted on <testsuites> and <testsuite>.
std::string junit_xml(const JUnitTestSuite& suite);

// Character data: & and < and > as entities; characters XML 1.0 cannot hold (control
// characters other than tab, newline and carriage return) as U+FFFD.
std::string escape_xml_text(std::string_view text);
// An attribute value: as text, and quotes, apostrophes, tabs and line breaks as character
// references, so a parser reads back exactly the value (it would turn a raw newline to a space).
std::string escape_xml_attribute(std::string_view text);

}  // namespace handover
