// ExpectError: the bad-input tests' check of a one-line og::Error naming the object and the rule.
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "og/core/error.h"

namespace og::test {

// Runs f, expects og::Error, and checks that its message contains every one of the words.
template <class F>
inline void ExpectError(F f, std::initializer_list<const char*> words) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing " << *words.begin();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const char* w : words) EXPECT_NE(message.find(w), std::string::npos) << "'" << w << "' not in: " << message;
  }
}

}  // namespace og::test
