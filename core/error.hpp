#pragma once
// Error kinds the command line maps to exit codes: bad input (a scene key, a flag, a file), a case
// outside a model's domain, and a run that broke an invariant. Each carries a message that names the
// field and the allowed range, or the state that broke.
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

/// A long run stopped on a broken invariant (e.g. overlaps exploding); the last checkpoint is kept.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wallforce
