#pragma once
// Helpers of the io/ tests.
#include <gtest/gtest.h>

#include <string>

namespace brittle::test {

// The message of the E that `action` throws; a test failure (and "") if it throws nothing.
// Another exception type propagates and fails the test on its own.
template <class E, class F> std::string message_of(F&& action) {
  try {
    action();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing was thrown";
  return "";
}

}  // namespace brittle::test
