// rotor study at scale (issue 20), wall time on all cores:
// - BM_Case2Study/N: N samples of cases/studies/case2-bearing-tolerance.toml (thesis test case 2,
//   both bearings' kxx and omega_cxx drawn from normal, truncated normal and log-normal
//   distributions on a Sobol' design; 1001 speeds per sample; peaks, amplitudes and AF at two
//   stations), run as one shard into a fresh folder and merged (samples.csv, summary.json): what
//   `rotor study STUDY --out DIR` does. Target (README "Performance"): 10 000 samples <= 30 s on
//   2 cores.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "rotor/io/toml_reader.hpp"
#include "rotor/study/study_file.hpp"
#include "rotor/study/study_run.hpp"

namespace {

namespace fs = std::filesystem;

void BM_Case2Study(benchmark::State& state) {
  const std::string path = ROTOR_SOURCE_DIR "/cases/studies/case2-bearing-tolerance.toml";
  std::string text = rotor::read_source(path).text;
  text.replace(text.find("samples = 1000"), 14, fmt::format("samples = {}", state.range(0)));
  const rotor::study::Study study = rotor::study::parse_study(text, path);
  const fs::path out = fs::temp_directory_path() / fmt::format("rotor_study_bench_{}", getpid());
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    rotor::study::run_study_shard(study, {}, out);
    rotor::study::merge_study(out);
  }
  fs::remove_all(out);
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(state.range(0)) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Case2Study)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
