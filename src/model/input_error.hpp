#pragma once
// An error in user input (scene, sweep, command file, CLI option, or a
// plant's settings). The CLI prints what() and exits with status 2. The
// message names the file, the line (and column where known) and the key.

#include <stdexcept>
#include <string>

namespace trike {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace trike
