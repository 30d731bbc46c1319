# Geometry, the event model, the formats, import and digitisation.
add_library(velobench_events
  ByteReader.cpp
  DigitisationRoundTrip.cpp
  Digitiser.cpp
  EventFile.cpp
  Geometry.cpp
  MdfReader.cpp
  PileupMix.cpp
  RawBanks.cpp
  SimulatedTimes.cpp
  ReferenceClustering.cpp
  SuperPixelMasks.cpp
  TimeResolution.cpp
  TruthLinks.cpp
  VelopixJson.cpp
)
add_library(velobench::events ALIAS velobench_events)
target_include_directories(velobench_events PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench_events PRIVATE nlohmann_json::nlohmann_json)
velobench_layer(velobench_events events)
