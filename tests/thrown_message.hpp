// The message of the exception a call throws, for tests that check what a bad input is told.
#pragma once

#include <string>

namespace quell::testing {

// what() of the Error (e.g. quell::InvalidArgument) that f() throws; "no exception" when f
// returns normally (so that a test comparing the message fails with a readable value).
template <class Error, class F>
std::string thrown_message(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace quell::testing
