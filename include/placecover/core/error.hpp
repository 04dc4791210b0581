#pragma once
/// @file
/// Error types thrown for bad input. Expected planning outcomes are statuses, never exceptions.

#include <stdexcept>
#include <string>

namespace placecover {

/// Base class of every error placecover throws. The message is one line, fit for a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file (or one element of it) could not be parsed or is inconsistent.
/// The message is "FILE: WHAT" (element or line included in WHAT where known).
class ParseError : public Error {
 public:
  /// @param file the file being read (as the user named it)
  /// @param what what is wrong, naming the element or key
  ParseError(const std::string& file, const std::string& what);

  /// The file the error is about.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// An argument of a function is out of its domain ("expected N, got M").
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

}  // namespace placecover
