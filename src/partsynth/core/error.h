#pragma once
/// Typed errors. Entry points validate input and throw these; the CLI maps each type to an exit code.
#include <stdexcept>
#include <string>

namespace partsynth {

/// Base of all partsynth errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input data: names the file, the element (line, face, vertex, …) and the problem.
/// what() reads "FILE: ELEMENT: PROBLEM" (ELEMENT omitted when empty).
class InputError : public Error {
 public:
  InputError(std::string file, std::string element, std::string problem);
  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, element_, problem_;
};

/// Wrong use of a command or API (unknown option value, missing shape name, …).
class UsageError : public Error {
 public:
  using Error::Error;
};

/// A database or other persisted state that cannot be used (wrong schema version, corruption).
class StoreError : public Error {
 public:
  using Error::Error;
};

/// Work that stopped because its caller asked it to (a cancelled server job, see Progress::
/// request_stop): not a failure of the input or the program.
class Cancelled : public Error {
 public:
  using Error::Error;
};

}  // namespace partsynth
