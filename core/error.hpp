#pragma once
// Errors in user input: every one names where it is (file, line, field) and what was expected.
#include <stdexcept>
#include <string>

namespace handover {

class InputError : public std::runtime_error {
 public:
  // line 0 means "the file as a whole"; an empty field means "the line as a whole".
  InputError(std::string file, int line, std::string field, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace handover
