#pragma once
// What a bad-input test compares: the message of the flexrail::Error that f() throws, or
// "(no error)" when it throws none (so a missing check fails the comparison, never crashes).
#include <string>

#include "common/error.hpp"

namespace flexrail::test {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const flexrail::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace flexrail::test
