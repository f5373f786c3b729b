// odosil-plant: the longitudinal plant. See plant/README.md and docs/interfaces.md.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "odosil/plant/core/simulation.hpp"
#include "odosil/plant/io/input.hpp"
#include "odosil/plant/io/lcm_link.hpp"
#include "odosil/plant/io/stream.hpp"

namespace {
int usage(const char* why) {
  std::fprintf(stderr, "odosil-plant: %s\nusage: odosil-plant --input FILE [--out FILE|-] [--lcm URL [--no-lockstep] [--realtime]\n"
                       "                    [--lockstep-window EVENTS]] [--progress]   (at least one of --out, --lcm)\n"
                       "       odosil-plant --input FILE --check   (validate FILE only: exit 0, or 2 naming the problem)\n"
                       "       odosil-plant --version\n", why);
  return 2;
}

// Reads and validates the input: 0, or 2 with the one-line message (file and place).
int read_input(const std::string& input, odosil::plant::PlantInput& in) {
  try {
    in = odosil::plant::parse_plant_input_file(input);
  } catch (const odosil::plant::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {  // none is expected (fuzz_plant_input checks it)
    std::fprintf(stderr, "odosil-plant: %s: could not be read: %s\n", input.c_str(), e.what());
    return 2;
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::string input, output;
  bool progress = false, check_only = false;
  odosil::plant::LcmLinkOptions lcm_opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--version") {
      std::printf("%s\n", odosil::plant::kProducer);
      return 0;
    } else if (a == "--check") {
      check_only = true;
    } else if (a == "--progress") {
      progress = true;
    } else if (a == "--no-lockstep") {
      lcm_opt.lockstep = false;
    } else if (a == "--realtime") {
      lcm_opt.realtime = true;
    } else if (a == "--lockstep-window" && i + 1 < argc) {
      // events the plant may publish beyond the runner's acknowledgements (lcm_link.hpp)
      char* end = nullptr;
      const long w = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || w < 0 || w > 100000)
        return usage((std::string("--lockstep-window: expected a number of events in [0, 100000], got '") + argv[i] + "'").c_str());
      lcm_opt.lockstep_window = static_cast<int>(w);
    } else if (a == "--lcm" && i + 1 < argc) {
      lcm_opt.url = argv[++i];
    } else if ((a == "--input" || a == "--out") && i + 1 < argc) {
      (a == "--input" ? input : output) = argv[++i];
    } else {
      return usage(("unknown or incomplete argument: " + a).c_str());
    }
  }
  if (check_only && !input.empty() && output.empty() && lcm_opt.url.empty()) {
    odosil::plant::PlantInput in;
    return read_input(input, in);
  }
  if (check_only) return usage("--check takes --input FILE only");
  if (input.empty() || (output.empty() && lcm_opt.url.empty()))
    return usage("--input and one of --out, --lcm are required");
  if (lcm_opt.url.empty() && (lcm_opt.realtime || !lcm_opt.lockstep))
    return usage("--realtime and --no-lockstep apply to --lcm only");

  odosil::plant::PlantInput in;
  if (const int rc = read_input(input, in); rc != 0) return rc;
  try {
    std::unique_ptr<odosil::plant::LcmLink> link;
    if (!lcm_opt.url.empty()) link = std::make_unique<odosil::plant::LcmLink>(lcm_opt);
    odosil::plant::EventStream stream(output);
    stream.attach_lcm(link.get());
    odosil::plant::RunResult r;
    try {
      r = odosil::plant::run_simulation(in, stream, progress);
    } catch (...) {
      if (link) link->finish(1);
      throw;
    }
    if (link) link->finish(r.exit_code);
    if (progress)
      std::fprintf(stderr, "odosil-plant: %.3f s simulated, %lld cycles, %ld solver steps, %llu edges\n",
                   r.simulated_s, static_cast<long long>(r.cycles), r.solver_steps,
                   static_cast<unsigned long long>(r.edges));
    if (r.exit_code == 0 && !r.message.empty())
      std::fprintf(stderr, "odosil-plant: %s (t = %.6f s)\n", r.message.c_str(), r.simulated_s);
    if (r.exit_code != 0) std::fprintf(stderr, "odosil-plant: run did not finish: %s (t = %.6f s)\n",
                                       r.message.c_str(), r.simulated_s);
    return r.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "odosil-plant: run did not finish: %s\n", e.what());
    return 1;
  }
}
