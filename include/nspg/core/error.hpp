#pragma once
/// \file error.hpp
/// The one exception type nspg throws for bad input: its message names the file, the
/// key or element, and the frame or joint at fault.

#include <stdexcept>
#include <string>

namespace nspg {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nspg
