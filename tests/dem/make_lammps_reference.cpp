// Stores the LAMMPS side of the cross-code check, for machines without LAMMPS:
//   build/tests/dem/make_lammps_reference data/lammps_reference/small_chute_21deg.h5
// (needs `lmp` on PATH; about 30 s per seed of kCrossSeeds).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/dem/lammps_cross_case.hpp"

int main(int argc, char** argv) {
  using namespace wallforce::dem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.h5\n", argv[0]);
    return 2;
  }
  std::vector<StoredLammpsRun> runs;
  for (std::uint64_t seed : kCrossSeeds) {
    const auto c = make_cross_case(seed);
    if (!c) {
      std::fprintf(stderr, "seed %llu: the chute did not reach steady state\n", static_cast<unsigned long long>(seed));
      return 1;
    }
    std::string why;
    const auto samples = run_lammps(*c, why);
    if (!samples) {
      std::fprintf(stderr, "%s\n", why.c_str());
      return 1;
    }
    runs.push_back({seed, start_checksum(*c), *samples});
    std::printf("seed %llu: %zu samples\n", static_cast<unsigned long long>(seed), samples->u_bar.size());
  }
  std::string version = "unknown";
  if (FILE* p = popen("lmp -h 2>/dev/null | grep -m1 'Large-scale'", "r")) {
    char buf[256] = {0};
    if (std::fgets(buf, sizeof buf, p)) version = buf;
    pclose(p);
    while (!version.empty() && (version.back() == '\n' || version.back() == ' ')) version.pop_back();
  }
  write_lammps_reference(argv[1], runs, version);
  std::printf("wrote %s (%zu seeds, %s)\n", argv[1], runs.size(), version.c_str());
  return 0;
}
