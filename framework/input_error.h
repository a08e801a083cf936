#ifndef MPTEB_FRAMEWORK_INPUT_ERROR_H_
#define MPTEB_FRAMEWORK_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace mpteb {

// Thrown for bad input from a user: a YAML or data file, a model file, a CLI
// value.  The message names the file, the key and what was expected, so the
// command-line tool can print it as it is and exit with code 1.  Programmer
// errors are CHECKs, never this.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message)
      : std::runtime_error(message) {}
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_INPUT_ERROR_H_
