// The executors side by side (issue 13): evaluations per second of one batch of the paper
// problem's fitness on 1 and 2 threads and on 1, 2 and 3 MPI ranks (rank 0 is the master and,
// with N > 1 ranks, runs no job itself, so N ranks have N - 1 workers), and rank 0's
// per-job overhead. Each figure comes from firetrack_mpi_probe (bench/mpi_probe.cpp) launched
// by this process, alone or under mpirun, in the order A B C D E E D C B A, so that a drift of
// the machine's speed weighs on every configuration alike; the probe times only the batch
// (not the fires it builds first, nor mpirun's start-up), and the objectives' digest must
// agree across all of them.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

#ifdef FIRETRACK_MPIEXEC
constexpr const char* kMpiexec = FIRETRACK_MPIEXEC;
#else
constexpr const char* kMpiexec = "";
#endif

// Runs `command` and returns its key=value lines.
std::map<std::string, std::string> RunProbe(const std::string& command) {
  std::map<std::string, std::string> values;
  const std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>/dev/null").c_str(), "r"), pclose);
  if (!pipe) return values;
  char line[512];
  while (std::fgets(line, sizeof line, pipe.get()) != nullptr) {
    std::string s(line);
    if (!s.empty() && s.back() == '\n') s.pop_back();
    const std::size_t eq = s.find('=');
    if (eq != std::string::npos) values[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return values;
}

std::string Probe(int ranks, int threads, const std::string& args) {
  const std::string probe = std::string(FIRETRACK_MPI_PROBE) + " --threads " + std::to_string(threads) + " " + args;
  if (ranks == 0) return probe;  // no launcher: a world of one rank on threads
  return std::string(kMpiexec) + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " + probe;
}

void BM_RanksAgainstThreads(benchmark::State& state) {
  if (std::string(kMpiexec).empty()) {
    state.SkipWithError("built without MPI");
    return;
  }
  struct Config {
    std::string name;
    int ranks, threads;
    double evals_per_s = 0.0;
  };
  std::vector<Config> configs{{"threads_1", 0, 1}, {"threads_2", 0, 2}, {"ranks_1", 1, 1}, {"ranks_2", 2, 1},
                              {"ranks_3", 3, 1}};
  std::string digest;
  for (auto _ : state) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < configs.size(); ++i) order.push_back(i);
    for (std::size_t i = configs.size(); i-- > 0;) order.push_back(i);
    for (const std::size_t i : order) {
      std::map<std::string, std::string> v = RunProbe(Probe(configs[i].ranks, configs[i].threads, "--steps 1500"));
      if (v.count("evals_per_s") == 0) {
        state.SkipWithError(("the probe failed: " + configs[i].name).c_str());
        return;
      }
      if (digest.empty()) digest = v["digest"];
      if (v["digest"] != digest) {
        state.SkipWithError(("different objectives from " + configs[i].name).c_str());
        return;
      }
      configs[i].evals_per_s += std::stod(v["evals_per_s"]) / 2.0;
    }
  }
  const double n = static_cast<double>(state.iterations());
  for (const Config& c : configs) state.counters["evals_per_s_" + c.name] = c.evals_per_s / n;
  state.counters["ranks_3_over_threads_2"] = configs[4].evals_per_s / configs[1].evals_per_s;
}

void BM_MpiMasterOverheadPerJob(benchmark::State& state) {
  if (std::string(kMpiexec).empty()) {
    state.SkipWithError("built without MPI");
    return;
  }
  const int ranks = static_cast<int>(state.range(0));
  double us = 0.0, cpu_us = 0.0;
  for (auto _ : state) {
    std::map<std::string, std::string> v = RunProbe(Probe(ranks, 1, "--trivial 5000"));
    if (v.count("us_per_trivial_job") == 0) {
      state.SkipWithError("the probe failed");
      return;
    }
    us += std::stod(v["us_per_trivial_job"]);
    cpu_us += std::stod(v["rank0_cpu_us_per_job"]);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["wall_us_per_job"] = us / n;          // round trip of a job that returns at once
  state.counters["rank0_cpu_us_per_job"] = cpu_us / n;  // the master's own time per job
}

}  // namespace

BENCHMARK(BM_RanksAgainstThreads)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_MpiMasterOverheadPerJob)->Arg(2)->Arg(3)->ArgName("ranks")->Unit(benchmark::kSecond)->Iterations(1);
