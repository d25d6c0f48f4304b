#pragma once
// Error kinds the command line maps to exit codes: bad input (a scene key, a flag, a file) and a case
// outside a model's domain. Both carry a message that names the field and the allowed range.
#include <stdexcept>
#include <string>

namespace wallforce {

/// A scene key, flag or input file is wrong; the message names it and what is allowed.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The inputs are well formed but the model has no (steady) answer for them.
class ModelDomainError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wallforce
