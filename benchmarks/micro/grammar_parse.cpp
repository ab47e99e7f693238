// Parsing speed: every domain and problem of benchmarks/ipc (read into memory first), parsed
// and checked (parse_domain / parse_problem), reporting bytes/s over the whole corpus; and the
// three largest domain files one by one.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lookahead/grammar/parser.hpp"

namespace fs = std::filesystem;
using namespace lookahead::grammar;

namespace {

struct File {
  std::string path;
  std::string text;
  std::string domain_path;  // empty for domains
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return std::move(buffer).str();
}

// Domains first, so that problems find their parsed domain.
const std::vector<File>& corpus() {
  static const std::vector<File> files = [] {
    std::vector<File> domains, problems;
    const fs::path root = fs::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc";
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".pddl") continue;
      const std::string name = entry.path().filename().string();
      File f{entry.path().string(), slurp(entry.path()), {}};
      if (name.find("domain") != std::string::npos) {
        domains.push_back(std::move(f));
        continue;
      }
      const fs::path dir = entry.path().parent_path();
      const std::string stem = entry.path().stem().string();
      const auto dash = stem.find('-');
      for (const fs::path& c :
           {dash == std::string::npos ? fs::path() : dir / (stem.substr(0, dash) + "-domain.pddl"),
            dir / ("domain_" + stem + ".pddl"), dir / "domain.pddl"}) {
        if (!c.empty() && fs::exists(c)) {
          f.domain_path = c.string();
          break;
        }
      }
      problems.push_back(std::move(f));
    }
    std::sort(domains.begin(), domains.end(), [](auto& a, auto& b) { return a.path < b.path; });
    std::sort(problems.begin(), problems.end(), [](auto& a, auto& b) { return a.path < b.path; });
    domains.insert(domains.end(), std::make_move_iterator(problems.begin()),
                   std::make_move_iterator(problems.end()));
    return domains;
  }();
  return files;
}

void BM_ParseAndCheckIpcCorpus(benchmark::State& state) {
  const auto& files = corpus();
  std::size_t bytes = 0;
  for (const auto& f : files) bytes += f.text.size();
  std::size_t problems = 0;
  for (auto _ : state) {
    std::map<std::string, ast::Domain> domains;
    problems = 0;
    for (const auto& f : files) {
      if (f.domain_path.empty()) {
        domains.emplace(f.path, parse_domain(f.text, f.path).domain);
      } else {
        auto parsed = parse_problem(f.text, f.path, domains.at(f.domain_path));
        benchmark::DoNotOptimize(parsed.problem.init.data());
        ++problems;
      }
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["files"] = static_cast<double>(files.size());
  state.counters["problems"] = static_cast<double>(problems);
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ParseAndCheckIpcCorpus)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The three largest domain files alone (psr-small p25, p40, p31: 3.1 MB, 219 KB, 184 KB),
// parsed and checked; these are where parsing speed shows.
void BM_ParseAndCheckLargeDomain(benchmark::State& state) {
  static const char* const kFiles[] = {"p25-domain.pddl", "p40-domain.pddl", "p31-domain.pddl"};
  const fs::path path =
      fs::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc" / "psr-small" / kFiles[state.range(0)];
  const std::string text = slurp(path);
  state.SetLabel(kFiles[state.range(0)]);
  for (auto _ : state) {
    auto parsed = parse_domain(text, path.string());
    benchmark::DoNotOptimize(parsed.domain.actions.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(text.size()) * state.iterations());
}
BENCHMARK(BM_ParseAndCheckLargeDomain)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
