# Validation against the Monte-Carlo truth with the paper's definitions.
add_library(velobench_validation
  DigitisationCheck.cpp
  LossBreakdown.cpp
  TruthMatching.cpp
  TruthSelection.cpp
  Validation.cpp
)
add_library(velobench::validation ALIAS velobench_validation)
velobench_layer(velobench_validation validation DEPENDS events)
target_link_libraries(velobench_validation PUBLIC nlohmann_json::nlohmann_json)
