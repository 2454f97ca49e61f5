// The one error type of envlight's libraries. Libraries throw it and never print or
// exit; the command line and the viewer turn it into a message and an exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace envlight {

// What went wrong, in terms of who must fix it. The CLI maps each kind to an exit code
// (see docs/cli.md, "Errors and exit codes").
enum class ErrorKind {
  Usage,    // an option or argument out of range: the caller must change the request
  Input,    // a file that cannot be read or is invalid: the data must change
  Runtime,  // the system failed (OpenGL, memory, a write): neither input nor request is wrong
};

class Error : public std::runtime_error {
 public:
  // `subject` names what the message is about: a file path, an option, or empty.
  Error(ErrorKind kind, std::string subject, const std::string& what)
      : std::runtime_error(what), kind_(kind), subject_(std::move(subject)) {}

  ErrorKind kind() const { return kind_; }
  const std::string& subject() const { return subject_; }

 private:
  ErrorKind kind_;
  std::string subject_;
};

[[noreturn]] inline void throwInputError(const std::string& file, const std::string& what) {
  throw Error(ErrorKind::Input, file, what);
}
[[noreturn]] inline void throwUsageError(const std::string& option, const std::string& what) {
  throw Error(ErrorKind::Usage, option, what);
}
[[noreturn]] inline void throwRuntimeError(const std::string& subject, const std::string& what) {
  throw Error(ErrorKind::Runtime, subject, what);
}

}  // namespace envlight
