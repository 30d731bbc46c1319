# Tests mirror the source folders: tests/<folder>/<Concept>Test.cpp for <folder>/<Concept>.
add_executable(velobench_tests
  EveryBackend.cpp
  events/ByteReaderTest.cpp
  events/DigitiserTest.cpp
  events/EventFileTest.cpp
  events/FlightTimeTest.cpp
  events/GeometryTest.cpp
  events/MdfReaderTest.cpp
  events/PileupMixTest.cpp
  events/SuperPixelTest.cpp
  events/SimulatedTimesTest.cpp
  events/TimeResolutionTest.cpp
  events/VelopixJsonTest.cpp
  harness/CountersTest.cpp
  harness/EventFeedTest.cpp
  harness/FrequencyProbeTest.cpp
  harness/GbenchJsonTest.cpp
  harness/ResultsFileTest.cpp
  harness/StatisticsTest.cpp
  harness/TemporaryFolderTest.cpp
  harness/ThroughputRunTest.cpp
  kernels/DispatchTest.cpp
  kernels/KernelsTest.cpp
  kernels/SpTablesTest.cpp
  reco/BackendAgreementTest.cpp
  reco/ClusteringTest.cpp
  reco/GecTest.cpp
  reco/OverlapSeedingTest.cpp
  reco/PipelineTest.cpp
  reco/FitTest.cpp
  reco/SearchByPairTest.cpp
  reco/SeedAcceptanceTest.cpp
  reco/SelectedHitsTest.cpp
  reco/SharedHitSeedingTest.cpp
  reco/TrackTimeTest.cpp
  reco/TrackingTest.cpp
  reco/TrackingWindowSearchTest.cpp
  reco/ExtensionHitSharingTest.cpp
  reco/TrackMergingTest.cpp
  reco/PhiRangesTest.cpp
  reco/PlaneLoadingTest.cpp
  topology/BindingTest.cpp
  topology/PlacementTest.cpp
  validation/DigitisationCheckTest.cpp
  validation/LossBreakdownTest.cpp
  validation/TruthSelectionTest.cpp
  validation/ValidationTest.cpp
)
target_compile_definitions(velobench_tests PRIVATE VELOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(velobench_tests PRIVATE velobench::harness velobench::topology velobench::reco velobench::validation velobench::events GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(velobench_tests DISCOVERY_TIMEOUT 60)

# The command line: exit codes, one-line errors, JSON keys, the README's parameter table.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/cli_test.sh $<TARGET_FILE:velobench> ${PROJECT_SOURCE_DIR})

# Bad input from the command line, one case per fault class; the README's bad-input table is its list.
add_test(NAME bad_input COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/harness/bad_input_test.py $<TARGET_FILE:velobench> ${PROJECT_SOURCE_DIR})

# No allocation per event once the buffers have grown (its own executable: it replaces operator new).
add_executable(velobench_allocation_test reco/AllocationTest.cpp)
target_compile_definitions(velobench_allocation_test PRIVATE VELOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(velobench_allocation_test PRIVATE velobench::reco velobench::events)
add_test(NAME allocation COMMAND velobench_allocation_test)

# The Python analysis (analysis/), run with Debian's interpreter.
add_test(NAME analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/analysis_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME instructions COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/instructions_test.py ${PROJECT_SOURCE_DIR})

# The harness from the command line: plans, probe, pinned runs, a matrix killed and resumed,
# the results files against the JSON Schema (results/schema/).
add_test(NAME harness COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/harness_test.sh $<TARGET_FILE:velobench> ${PROJECT_SOURCE_DIR})

# The model on synthetic results with a known tau; the report on a committed results file; the
# report rendered by headless Chromium (skipped, exit 77, where chromium is missing).
add_test(NAME model COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/model_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME unlisted_fakes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/unlisted_fakes_test.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analysis/report_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/browser_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(browser PROPERTIES SKIP_RETURN_CODE 77)
