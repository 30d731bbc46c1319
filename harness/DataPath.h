#pragma once
// Where the bundled data is: VELOBENCH_DATA, else the data/ folder of the source tree built from.
#include <string>

namespace velobench {
std::string defaultDataPath(const std::string& file);
}
