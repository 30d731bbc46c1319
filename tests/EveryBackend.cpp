#include "tests/EveryBackend.h"

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend, ::testing::ValuesIn(velobench::kAllBackends),
                         [](const auto& info) { return std::string(velobench::backendName(info.param)); });
