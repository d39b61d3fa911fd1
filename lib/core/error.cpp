#include "core/error.hpp"

namespace gsr {
namespace {

// "FILE: KEY: MESSAGE (got VALUE, expected EXPECTED)"; absent parts are left out.
std::string compose(const std::string& message, const ErrorContext& c) {
  std::string text;
  if (!c.file.empty()) text += c.file + ": ";
  if (!c.key.empty()) text += c.key + ": ";
  text += message;
  if (!c.value.empty() || !c.expected.empty()) {
    text += " (";
    if (!c.value.empty()) text += "got " + c.value;
    if (!c.value.empty() && !c.expected.empty()) text += ", ";
    if (!c.expected.empty()) text += "expected " + c.expected;
    text += ")";
  }
  return text;
}

}  // namespace

Error::Error(ErrorKind kind, std::string message, ErrorContext context)
    : std::runtime_error(compose(message, context)),
      kind_(kind),
      message_(std::move(message)),
      context_(std::move(context)) {}

Error Error::input(std::string message, ErrorContext context) {
  return Error(ErrorKind::bad_input, std::move(message), std::move(context));
}

Error Error::internal(std::string message, ErrorContext context) {
  return Error(ErrorKind::internal, std::move(message), std::move(context));
}

}  // namespace gsr
