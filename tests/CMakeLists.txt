include(GoogleTest)
add_executable(rpb_tests
  worlds/agreement_test.cpp)
target_link_libraries(rpb_tests PRIVATE rpb::worlds rpb::physics GTest::gtest_main)
gtest_discover_tests(rpb_tests DISCOVERY_TIMEOUT 60)
