#include "harness/Counters.h"

#include <linux/perf_event.h>
#include <papi.h>
#include <pthread.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>

namespace velobench {

namespace {

struct KnownCounter {
  const char* name;
  const char* papi;  // PAPI preset
  std::uint32_t type;
  std::uint64_t config;
};

constexpr std::uint64_t kL1dReadMiss =
    PERF_COUNT_HW_CACHE_L1D | (PERF_COUNT_HW_CACHE_OP_READ << 8) | (PERF_COUNT_HW_CACHE_RESULT_MISS << 16);

constexpr KnownCounter kKnown[] = {
    {"cycles", "PAPI_TOT_CYC", PERF_TYPE_HARDWARE, PERF_COUNT_HW_CPU_CYCLES},
    {"instructions", "PAPI_TOT_INS", PERF_TYPE_HARDWARE, PERF_COUNT_HW_INSTRUCTIONS},
    {"ref-cycles", "PAPI_REF_CYC", PERF_TYPE_HARDWARE, PERF_COUNT_HW_REF_CPU_CYCLES},
    {"branch-misses", "PAPI_BR_MSP", PERF_TYPE_HARDWARE, PERF_COUNT_HW_BRANCH_MISSES},
    {"l1d-misses", "PAPI_L1_DCM", PERF_TYPE_HW_CACHE, kL1dReadMiss},
    {"llc-misses", "PAPI_L3_TCM", PERF_TYPE_HARDWARE, PERF_COUNT_HW_CACHE_MISSES},
    {"task-clock", nullptr, PERF_TYPE_SOFTWARE, PERF_COUNT_SW_TASK_CLOCK},
    {"context-switches", nullptr, PERF_TYPE_SOFTWARE, PERF_COUNT_SW_CONTEXT_SWITCHES},
    {"cpu-migrations", nullptr, PERF_TYPE_SOFTWARE, PERF_COUNT_SW_CPU_MIGRATIONS},
    {"page-faults", nullptr, PERF_TYPE_SOFTWARE, PERF_COUNT_SW_PAGE_FAULTS},
};

const KnownCounter* known(const std::string& name) {
  for (const auto& k : kKnown)
    if (name == k.name) return &k;
  return nullptr;
}

unsigned long threadId() { return static_cast<unsigned long>(pthread_self()); }

// PAPI initialised once per process, with thread support; the status says what it found.
const std::string& papiInit(bool* ok) {
  static bool initialised = false;
  static std::string status = [&] {
    const int v = PAPI_library_init(PAPI_VER_CURRENT);
    if (v != PAPI_VER_CURRENT) return std::string("PAPI_library_init failed: ") + (v < 0 ? PAPI_strerror(v) : "version mismatch");
    if (PAPI_thread_init(threadId) != PAPI_OK) return std::string("PAPI_thread_init failed");
    initialised = true;
    std::string s = "PAPI " + std::to_string(PAPI_VERSION_MAJOR(v)) + "." + std::to_string(PAPI_VERSION_MINOR(v)) + ": " +
                    std::to_string(PAPI_num_hwctrs()) + " hardware counter(s)";
    for (int c = 0; c < PAPI_num_components(); ++c) {
      const PAPI_component_info_t* info = PAPI_get_component_info(c);
      if (info && info->disabled) s += "; " + std::string(info->name) + " disabled: " + info->disabled_reason;
    }
    return s;
  }();
  *ok = initialised;
  return status;
}

int openPerfEvent(std::uint32_t type, std::uint64_t config, std::string* why) {
  perf_event_attr attr{};
  attr.size = sizeof(attr);
  attr.type = type;
  attr.config = config;
  attr.disabled = 1;
  attr.exclude_hv = 1;
  int fd = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
  if (fd < 0 && errno == EACCES) {  // perf_event_paranoid: user space only
    attr.exclude_kernel = 1;
    fd = static_cast<int>(syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
  }
  if (fd < 0 && why) *why = std::strerror(errno);
  return fd;
}

std::uint64_t readFd(int fd) {
  std::uint64_t v = 0;
  if (::read(fd, &v, sizeof v) != sizeof v) return 0;
  return v;
}

std::mutex& papiMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

const char* counterSourceName(CounterSource s) {
  switch (s) {
    case CounterSource::Papi: return "papi";
    case CounterSource::PerfEvent: return "perf_event";
    default: return "unavailable";
  }
}

std::string describeCounters(const std::vector<CounterInfo>& counters) {
  if (counters.empty()) return "none";
  std::string out;
  for (const CounterSource source : {CounterSource::Papi, CounterSource::PerfEvent, CounterSource::Unavailable}) {
    std::string names;
    for (const auto& c : counters)
      if (c.source == source) names += (names.empty() ? "" : ", ") + c.name;
    if (names.empty()) continue;
    out += (out.empty() ? "" : "; ") + std::string(counterSourceName(source)) + ": " + names;
    if (source == CounterSource::Unavailable) out += " (velobench probe says why)";
  }
  return out;
}

std::vector<std::string> defaultCounterNames() {
  std::vector<std::string> out;
  for (const auto& k : kKnown) out.push_back(k.name);
  return out;
}

CounterPlan::CounterPlan(const std::vector<std::string>& names) {
  bool papiOk = false;
  m_papiStatus = papiInit(&papiOk);
  int set = PAPI_NULL;
  if (papiOk && PAPI_create_eventset(&set) != PAPI_OK) papiOk = false;
  for (const auto& name : names) {
    CounterInfo info{name, CounterSource::Unavailable, ""};
    const KnownCounter* k = known(name);
    const std::string papiName = k ? (k->papi ? k->papi : "") : name;
    std::string papiWhy = "no PAPI event";
    if (papiOk && !papiName.empty()) {
      const int rc = PAPI_add_named_event(set, papiName.c_str());
      if (rc == PAPI_OK) {
        info.source = CounterSource::Papi;
        info.detail = papiName;
      } else {
        papiWhy = papiName + ": " + PAPI_strerror(rc);
      }
    } else if (!papiOk) {
      papiWhy = "PAPI not initialised";
    }
    if (info.source == CounterSource::Unavailable && k) {
      std::string why;
      const int fd = openPerfEvent(k->type, k->config, &why);
      if (fd >= 0) {
        ::close(fd);
        info.source = CounterSource::PerfEvent;
        info.detail = std::string(k->type == PERF_TYPE_SOFTWARE ? "software" : "hardware") + " event";
      } else {
        info.detail = "PAPI (" + papiWhy + "); perf_event_open (" + why + ")";
      }
    } else if (info.source == CounterSource::Unavailable) {
      info.detail = "PAPI (" + papiWhy + "); not a perf_event name this harness knows";
    }
    m_counters.push_back(info);
  }
  if (set != PAPI_NULL) {
    PAPI_cleanup_eventset(set);
    PAPI_destroy_eventset(&set);
  }
}

nlohmann::json CounterPlan::toJson() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : m_counters) out.push_back({{"name", c.name}, {"source", counterSourceName(c.source)}, {"detail", c.detail}});
  return out;
}

ThreadCounters::ThreadCounters(const CounterPlan& plan)
    : m_fds(plan.counters().size(), -1), m_start(plan.counters().size(), 0), m_values(plan.counters().size(), 0) {
  const auto& list = plan.counters();
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].source == CounterSource::PerfEvent) {
      const KnownCounter* k = known(list[i].name);
      m_fds[i] = openPerfEvent(k->type, k->config, nullptr);
    } else if (list[i].source == CounterSource::Papi) {
      std::lock_guard lock(papiMutex());
      if (m_papiSet == -1) {
        int set = PAPI_NULL;
        PAPI_register_thread();
        if (PAPI_create_eventset(&set) == PAPI_OK) m_papiSet = set;
      }
      if (m_papiSet != -1 && PAPI_add_named_event(m_papiSet, list[i].detail.c_str()) == PAPI_OK) m_papiIndex.push_back(i);
    }
  }
  m_papiValues.assign(m_papiIndex.size(), 0);
}

ThreadCounters::~ThreadCounters() {
  for (int fd : m_fds)
    if (fd >= 0) ::close(fd);
  if (m_papiSet != -1) {
    std::lock_guard lock(papiMutex());
    long long ignored[64];
    PAPI_stop(m_papiSet, ignored);
    PAPI_cleanup_eventset(m_papiSet);
    PAPI_destroy_eventset(&m_papiSet);
  }
}

void ThreadCounters::start() {
  for (std::size_t i = 0; i < m_fds.size(); ++i)
    if (m_fds[i] >= 0) {
      ioctl(m_fds[i], PERF_EVENT_IOC_ENABLE, 0);
      m_start[i] = readFd(m_fds[i]);
    }
  if (!m_papiIndex.empty()) PAPI_start(m_papiSet);
}

void ThreadCounters::stop() {
  for (std::size_t i = 0; i < m_fds.size(); ++i)
    if (m_fds[i] >= 0) {
      m_values[i] += readFd(m_fds[i]) - m_start[i];
      ioctl(m_fds[i], PERF_EVENT_IOC_DISABLE, 0);
    }
  if (!m_papiIndex.empty() && PAPI_stop(m_papiSet, m_papiValues.data()) == PAPI_OK)
    for (std::size_t j = 0; j < m_papiIndex.size(); ++j) m_values[m_papiIndex[j]] += static_cast<std::uint64_t>(m_papiValues[j]);
}

nlohmann::json countersJson(const CounterPlan& plan, const std::vector<std::uint64_t>& sums, std::uint64_t events) {
  nlohmann::json out = nlohmann::json::object();
  const auto& list = plan.counters();
  auto value = [&](const char* name) -> const std::uint64_t* {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name && list[i].source != CounterSource::Unavailable) return &sums[i];
    return nullptr;
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i].source == CounterSource::Unavailable) continue;
    out[list[i].name] = sums[i];
    if (events) out["per_event"][list[i].name] = double(sums[i]) / double(events);
  }
  const auto* cycles = value("cycles");
  const auto* instructions = value("instructions");
  if (cycles && instructions && *cycles) out["ipc"] = double(*instructions) / double(*cycles);
  return out;
}

}  // namespace velobench
