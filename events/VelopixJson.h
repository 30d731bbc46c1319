#pragma once
// Importer for the velopix_tracking JSON events (Upgrade 1 with a `montecarlo` particle table,
// Upgrade 2 with cluster times and particle cluster lists). Produces clusters and MC particles;
// raw banks are made from them by the digitiser. Malformed input raises an InputError naming
// the file and what is wrong.
#include <string>

#include "events/Event.h"

namespace velobench {

Event importVelopixJson(const std::string& path);
Event parseVelopixJson(const std::string& text, const std::string& nameForErrors);

}  // namespace velobench
