// The error types every module reports through: a file that cannot be written or read, and bad
// input from a user. Code that only reports (or catches) them includes this, not the writer.
#pragma once

#include <stdexcept>

namespace crawlerlab {

// Thrown for any file that cannot be written or read.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from a user: a value, option or file field that fails its check. The message names
// the option or field; the command line turns it into exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace crawlerlab
