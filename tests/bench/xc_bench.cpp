// XC solver benchmark: scores IGC files under rule sets and prints one line of figures per
// (flight, rule set): fixes, best type and score, status, nodes, solve time. A program that
// prints figures, never a timed test. Side-by-side runs with the peer use
// tests/bench/xc_peer.sh under the peer's run-all.sh.
//
// usage: bench_xc [--rules xcontest,fai,...] [--repeat N] [--max-time S] FLIGHT.igc...
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace {
/** User + system CPU time of this process, ms (the machine may be shared: wall time lies). */
double cpu_ms() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
         (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace optiline;
  std::vector<std::string> rules = xc::builtin_rule_names();
  std::vector<std::string> files;
  int repeat = 1;
  double max_time_s = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rules" && i + 1 < argc) {
      rules.clear();
      std::string s = argv[++i];
      for (std::size_t p = 0; p <= s.size();) {
        const std::size_t q = std::min(s.find(',', p), s.size());
        if (q > p) rules.push_back(s.substr(p, q - p));
        p = q + 1;
      }
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--max-time" && i + 1 < argc) {
      max_time_s = std::atof(argv[++i]);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr,
                 "usage: bench_xc [--rules a,b] [--repeat N] [--max-time S] FLIGHT.igc...\n");
    return 2;
  }
  std::vector<double> all_ms, all_cpu_ms;
  std::printf("%-36s %-14s %7s %-28s %9s %-8s %9s %9s %9s\n", "file", "rules", "fixes", "best",
              "score", "status", "nodes", "ms", "cpu_ms");
  for (const std::string& f : files) {
    xc::IgcFile igc;
    try {
      igc = xc::read_igc(f);
    } catch (const std::exception& e) {
      std::printf("%s: %s\n", f.c_str(), e.what());
      continue;
    }
    const std::string base = f.substr(f.find_last_of('/') + 1);
    for (const std::string& r : rules) {
      const xc::RuleSet rs = xc::load_rules(r);
      xc::ScoreOptions o;
      o.max_time_s = max_time_s;
      double best_ms = 1e300, best_cpu_ms = 1e300;
      model::XcScore s;
      for (int k = 0; k < repeat; ++k) {
        const double c0 = cpu_ms();
        const auto t0 = std::chrono::steady_clock::now();
        s = xc::score_flight(igc, rs, o);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        best_ms = std::min(best_ms, ms);
        best_cpu_ms = std::min(best_cpu_ms, cpu_ms() - c0);
      }
      all_ms.push_back(best_ms);
      all_cpu_ms.push_back(best_cpu_ms);
      std::printf("%-36s %-14s %7lld %-28s %9.2f %-8s %9lld %9.1f %9.1f\n", base.c_str(), r.c_str(),
                  static_cast<long long>(s.stats.fixes), s.best.type.c_str(), s.best.score,
                  model::json_name(s.status).c_str(), static_cast<long long>(s.nodes), best_ms,
                  best_cpu_ms);
      std::fflush(stdout);
    }
  }
  std::sort(all_ms.begin(), all_ms.end());
  std::sort(all_cpu_ms.begin(), all_cpu_ms.end());
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  if (!all_ms.empty()) {
    std::printf(
        "runs %zu  wall median %.1f ms max %.1f ms  cpu median %.1f ms max %.1f ms  "
        "peak RSS %.1f MB\n",
        all_ms.size(), all_ms[all_ms.size() / 2], all_ms.back(), all_cpu_ms[all_cpu_ms.size() / 2],
        all_cpu_ms.back(), ru.ru_maxrss / 1024.0);
  }
  return 0;
}
