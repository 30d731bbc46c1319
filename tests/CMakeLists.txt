add_executable(velobench_tests EveryBackend.cpp EventsTests.cpp KernelTests.cpp TrackingTests.cpp)
target_compile_definitions(velobench_tests PRIVATE VELOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(velobench_tests PRIVATE velobench::reco velobench::validation velobench::events GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(velobench_tests DISCOVERY_TIMEOUT 60)

# The command line: exit codes, one-line errors, JSON keys (tests/cli_test.sh).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:velobench> ${PROJECT_SOURCE_DIR})

# No allocation per event once the buffers have grown (its own executable: it replaces operator new).
add_executable(velobench_allocation_test AllocationTest.cpp)
target_compile_definitions(velobench_allocation_test PRIVATE VELOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(velobench_allocation_test PRIVATE velobench::reco velobench::events)
add_test(NAME allocation COMMAND velobench_allocation_test)

# The Python analysis (analysis/), run with Debian's interpreter.
add_test(NAME analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis_test.py ${PROJECT_SOURCE_DIR})
