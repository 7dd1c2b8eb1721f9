// Tested by tests/io/hostile_input_test.cpp ("FILE: ELEMENT: PROBLEM" messages of bad files).
#include "partsynth/core/error.h"

namespace partsynth {

static std::string compose(const std::string& file, const std::string& element,
                           const std::string& problem) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (!element.empty()) s += ": " + element;
  return s + ": " + problem;
}

InputError::InputError(std::string file, std::string element, std::string problem)
    : Error(compose(file, element, problem)),
      file_(std::move(file)),
      element_(std::move(element)),
      problem_(std::move(problem)) {}

}  // namespace partsynth
