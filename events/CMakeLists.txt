add_library(velobench_events
  ByteReader.cpp
  Geometry.cpp
  RawBanks.cpp
  MdfReader.cpp
  VelopixJson.cpp
  EventFile.cpp
  Digitiser.cpp
  ReferenceClustering.cpp
  TruthMatching.cpp
  Validation.cpp
  LossBreakdown.cpp
  DigitisationCheck.cpp
)
target_include_directories(velobench_events PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench_events PUBLIC nlohmann_json::nlohmann_json)
