#pragma once
/// Typed errors. Entry points validate input and throw these; the CLI maps each type to an exit
/// code (apps/partsynth/cli.cpp), the server to an HTTP status, the Python module to an exception.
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

/// A function called against its documented precondition (a matrix of the wrong shape, an index
/// out of range, an empty list where one is required): a bug in the calling code, not something a
/// user typed or a file held — those are checked before and reported as UsageError / InputError.
/// The CLI exits 1 ("internal error"), the server answers 500.
class PreconditionError : public Error {
 public:
  using Error::Error;
};

/// A computation that failed numerically on valid input: a factorization that did not succeed,
/// a non-finite result from finite values. The CLI exits 1, the server answers 500.
class NumericalError : public Error {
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
