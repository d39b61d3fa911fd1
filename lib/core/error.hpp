// The project's one exception type. Every failure the user can act on carries where it
// happened (file, key path or dataset, the offending value, what was expected); a stage's
// main turns it into an exit code: 2 for bad input, 1 for an internal failure.
#pragma once

#include <stdexcept>
#include <string>

namespace gsr {

enum class ErrorKind { bad_input, internal };

struct ErrorContext {
  std::string file;      // the file concerned, if any
  std::string key;       // key path ("contact.mu"), dataset ("state/x") or option ("--in")
  std::string value;     // the offending value as text, if any
  std::string expected;  // what would have been accepted
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, ErrorContext context = {});

  // Bad input: configuration, arguments, artifacts. Exit code 2.
  static Error input(std::string message, ErrorContext context = {});
  // A failure of the program itself (a broken invariant, a blow-up). Exit code 1.
  static Error internal(std::string message, ErrorContext context = {});

  ErrorKind kind() const { return kind_; }
  int exit_code() const { return kind_ == ErrorKind::bad_input ? 2 : 1; }
  const ErrorContext& context() const { return context_; }
  const std::string& message() const { return message_; }

 private:
  ErrorKind kind_;
  std::string message_;
  ErrorContext context_;
};

}  // namespace gsr
