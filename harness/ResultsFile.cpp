#include "harness/ResultsFile.h"

#include <cmath>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <sstream>

#include "events/Error.h"

namespace velobench {

nlohmann::json newResults(const std::string& kind, const std::vector<std::string>& command) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"schema", kResultsSchema}, {"schema_version", kResultsSchemaVersion}, {"kind", kind}, {"created", stamp}, {"command", command}};
}

namespace {
using nlohmann::json;

// Checks one field of an object; `where` is its path for the message (cells[2].config).
class LayoutCheck {
public:
  explicit LayoutCheck(std::string name) : m_name(std::move(name)) {}

  const json* field(const json& object, const std::string& where, const char* key, bool required) const {
    if (!object.is_object()) fail(where, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) fail(join(where, key), "missing");
      return nullptr;
    }
    return &*it;
  }
  void string(const json& object, const std::string& where, const char* key, bool required) const {
    if (const json* v = field(object, where, key, required); v && !v->is_string()) fail(join(where, key), "expected a string");
  }
  void integer(const json& object, const std::string& where, const char* key, bool required, std::int64_t min) const {
    const json* v = field(object, where, key, required);
    if (!v) return;
    const bool inRange = v->is_number_unsigned() ? (min <= 0 || v->get<std::uint64_t>() >= static_cast<std::uint64_t>(min))
                                                 : v->is_number_integer() && v->get<std::int64_t>() >= min;
    if (!inRange)
      fail(join(where, key), "expected an integer >= " + std::to_string(min));
  }
  void number(const json& object, const std::string& where, const char* key, bool required) const {
    const json* v = field(object, where, key, required);
    if (v && (!v->is_number() || !std::isfinite(v->get<double>()) || v->get<double>() < 0))
      fail(join(where, key), "expected a finite number >= 0");
  }
  void boolean(const json& object, const std::string& where, const char* key) const {
    if (const json* v = field(object, where, key, false); v && !v->is_boolean()) fail(join(where, key), "expected true or false");
  }
  const json* object(const json& parent, const std::string& where, const char* key, bool required) const {
    const json* v = field(parent, where, key, required);
    if (v && !v->is_object()) fail(join(where, key), "expected an object");
    return v;
  }
  const json* array(const json& parent, const std::string& where, const char* key, bool required) const {
    const json* v = field(parent, where, key, required);
    if (v && !v->is_array()) fail(join(where, key), "expected an array");
    return v;
  }
  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throwInputError(m_name, where + ": " + what); }
  static std::string join(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

private:
  std::string m_name;
};

// What harness/cli/MatrixCommand.cpp and summariseCell read of a repetition.
void checkRepetition(const LayoutCheck& c, const json& rep, const std::string& where) {
  c.integer(rep, where, "round", false, -1);
  c.number(rep, where, "events_per_s", false);
  c.number(rep, where, "run_seconds", false);
  c.boolean(rep, where, "binding_verified");
  c.integer(rep, where, "worker_threads_used", false, 0);
  c.integer(rep, where, "worker_threads_planned", false, 0);
  if (const json* f = c.object(rep, where, "frequency", false))
    for (const char* when : {"before", "after"})
      if (const json* probe = c.object(*f, where + ".frequency", when, false))
        if (const json* ghz = c.object(*probe, where + ".frequency." + when, "median_ghz", false))
          for (const auto& [cls, v] : ghz->items())
            if (!v.is_number() || !std::isfinite(v.get<double>())) c.fail(where + ".frequency." + when + ".median_ghz." + cls, "expected a number");
}

void checkLayout(const LayoutCheck& c, const json& j) {
  c.string(j, "", "kind", true);
  c.object(j, "", "input", false);
  c.object(j, "", "parameters", false);
  if (const json* cells = c.array(j, "", "cells", false))
    for (std::size_t i = 0; i < cells->size(); ++i) {
      const json& cell = (*cells)[i];
      const std::string where = "cells[" + std::to_string(i) + "]";
      if (!cell.is_object()) c.fail(where, "expected an object");
      c.string(cell, where, "id", true);
      c.string(cell, where, "status", true);
      c.string(cell, where, "reason", false);
      c.object(cell, where, "physics", false);
      c.integer(cell, where, "tracks", false, 0);
      if (const json* config = c.object(cell, where, "config", false)) {
        c.string(*config, where + ".config", "backend", false);
        c.string(*config, where + ".config", "tracker", false);
        c.integer(*config, where + ".config", "threads", false, 1);
      }
      if (const json* reps = c.array(cell, where, "repetitions", false))
        for (std::size_t r = 0; r < reps->size(); ++r) {
          const std::string at = where + ".repetitions[" + std::to_string(r) + "]";
          if (!(*reps)[r].is_object()) c.fail(at, "expected an object");
          checkRepetition(c, (*reps)[r], at);
        }
    }
  if (j["kind"] == "matrix") {
    const json* m = c.object(j, "", "matrix", true);
    c.object(*m, "matrix", "options", true);
    c.integer(*m, "matrix", "seed", true, 0);
    c.string(*m, "matrix", "binary_checksum", true);
    c.string(*m, "matrix", "input_checksum", true);
  }
}
}  // namespace

nlohmann::json parseResults(const std::string& text, const std::string& name) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throwInputError(name, "not a JSON object");
  const auto schema = j.find("schema");
  if (schema == j.end() || *schema != kResultsSchema)
    throwInputError(name, "not a VeloBench results file (no \"schema\": \"velobench-results\")");
  const auto version = j.find("schema_version");
  if (version == j.end() || *version != kResultsSchemaVersion)
    throwInputError(name, "results schema version " + (version == j.end() ? std::string("missing") : version->dump()) +
                              ", this velobench reads version " + std::to_string(kResultsSchemaVersion));
  checkLayout(LayoutCheck(name), j);
  return j;
}

nlohmann::json readResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throwInputError(path, "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throwInputError(path, "cannot be read");
  return parseResults(text.str(), path);
}

}  // namespace velobench
