// SPDX-License-Identifier: MIT
// A jet composed in the user's own main(): the paper's AWJ (MODEL.md §7) with the contacts of a
// DEM code, Hertz–Mindlin with velocity Verlet, in place of Signorini–Coulomb with Moreau–Jean:
// the cross-check a LIGGGHTS or YADE user runs. The policies are the only change; the pipeline
// is the library's (jet::run_jet<Config>), and the standard result line compares one to one
// with awj_jet's. E = 70 GPa, ν = 0.3: the values YADE and LIGGGHTS run on the shared jet scene
// (../shared/scenes, scene B); e = 0 as every bead of the paper's model.
//   custom_jet [--h MM] [--column MM] [--seed N] [--seeds N]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <moreau/jet.hpp>
#include <moreau/moreau.hpp>

struct my_jet : moreau::defaults<double> {
  using contact_law = moreau::contact::hertz_mindlin;
  using integrator = moreau::integrators::velocity_verlet;
  using drag = moreau::drag::quadratic;
  // Called by jet::jet_definition after the jet's own numbers (gravity, μ, drag).
  static void configure(moreau::world_definition<my_jet>& d) {
    d.contact_law.young_modulus = 7e10;
    d.contact_law.poisson_ratio = 0.3;
  }
};

namespace {
[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "custom_jet: %s\n", message.c_str());
  std::exit(2);
}
double number(int& i, int argc, char** argv) {
  if (i + 1 >= argc) fail(std::string(argv[i]) + " needs a value");
  char* end = nullptr;
  const double v = std::strtod(argv[++i], &end);
  if (end == argv[i] || *end != '\0' || !(v >= 0)) fail(std::string(argv[i - 1]) + " needs a number >= 0, got '" + argv[i] + "'");
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  moreau::jet::jet_parameters p;  // the reference scene: h = 10 mm, Cv = 0, 4 mm column
  int seeds = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--h") p.standoff = number(i, argc, argv) * 1e-3;
    else if (a == "--column") p.column_height = number(i, argc, argv) * 1e-3;
    else if (a == "--seed") p.seed = std::uint64_t(number(i, argc, argv));
    else if (a == "--seeds") seeds = int(number(i, argc, argv));
    else fail("unknown option '" + a + "' (options: --h MM, --column MM, --seed N, --seeds N)");
  }
  if (seeds < 1) fail("--seeds needs at least 1");
  try {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<moreau::jet::jet_run> runs;
    std::vector<moreau::jet::jet_result> results;
    for (int k = 0; k < seeds; ++k, ++p.seed) {
      runs.push_back(moreau::jet::run_jet<my_jet>(p));
      results.push_back(moreau::jet::analyze(runs.back()));
    }
    const auto ensemble = moreau::jet::summarize_ensemble(results);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s\n", moreau::jet::result_line(runs, ensemble, wall).c_str());
    const auto& r = runs.front();
    std::printf("law=hertz_mindlin integrator=velocity_verlet beads=%zu dt_s=%.3g steps=%llu max_overlap=%.3f\n",
                r.sample.beads, r.time_step, static_cast<unsigned long long>(r.flight.steps),
                r.flight.max_interpenetration);
  } catch (const moreau::error& e) {
    std::fprintf(stderr, "custom_jet: %s\n", e.what());
    return 1;
  }
  return 0;
}
