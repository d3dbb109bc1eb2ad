#pragma once
// A numerical fault of a simulation (non-finite or exploding state, singular
// system). The runner turns it into outcome "diverged" with its reason.

#include <stdexcept>
#include <string>

namespace trike {

class NumericalFault : public std::runtime_error {
 public:
  explicit NumericalFault(const std::string& reason) : std::runtime_error(reason) {}
};

}  // namespace trike
