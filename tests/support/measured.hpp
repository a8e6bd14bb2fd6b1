// A figure a test measured, kept in the test's XML report (RecordProperty) and
// printed to the log, so that docs/accuracy.md can quote it with its test.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "common/errors.hpp"

namespace regoseis::test {

inline void record_measured(const std::string& key, double value) {
  ::testing::Test::RecordProperty(key, format_value(value));
  std::cout << "[measured] " << ::testing::UnitTest::GetInstance()->current_test_info()->name() << ": " << key
            << " = " << format_value(value) << "\n";
}

}  // namespace regoseis::test
