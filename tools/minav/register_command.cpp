// `minav register A.png B.png`: multi-scale MI registration of two images (translation).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/image_file.hpp"
#include "navigation/mi/mutual_information.hpp"
#include "navigation/registration/registration.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/json_output.hpp"

namespace minav::cli {

namespace {

struct RegisterArgs {
  std::string current;
  std::string reference;
  int bins = navigation::kDefaultBins;
  int levels = 3;
  bool coarse = false;
  int repeat = 1;
};

cv::Mat load_gray(const std::string& path) {
  if (const std::string why = unreadable_file_reason(path); !why.empty())
    throw InputError(where_what(path, why));
  const cv::Mat img = io::read_image(path, io::ImageMode::kGray);
  if (img.empty())
    throw InputError(where_what(path, "cannot read the image"));
  return img;
}

int run_register(const RegisterArgs& args) {
  const cv::Mat a = load_gray(args.current);
  const cv::Mat b = load_gray(args.reference);
  if (a.size() != b.size()) {
    throw InputError(where_what(args.reference, "size " + std::to_string(b.cols) + "x" +
                                                    std::to_string(b.rows) + " differs from " +
                                                    args.current + " (" + std::to_string(a.cols) +
                                                    "x" + std::to_string(a.rows) + ")"));
  }
  navigation::RegistrationOptions options = args.coarse ? navigation::RegistrationOptions::coarse()
                                                        : navigation::RegistrationOptions::fine();
  options.bins = args.bins;
  options.levels = args.levels;
  try {
    options.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  // Timed separately: preparing the reference (done once per key image in navigation) and one
  // registration against the prepared reference; medians over --repeat runs.
  std::vector<double> ms;
  std::vector<double> prepare_ms;
  navigation::RegistrationResult result;
  navigation::RegistrationWorkspace workspace;
  for (int i = 0; i < args.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const navigation::ReferenceImage ref(
        b, navigation::ReferenceOptions{options.bins, options.levels});
    const auto t1 = std::chrono::steady_clock::now();
    result = navigation::register_translation(a, ref, options, {}, &workspace);
    const auto t2 = std::chrono::steady_clock::now();
    prepare_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  std::nth_element(prepare_ms.begin(),
                   prepare_ms.begin() + static_cast<ptrdiff_t>(prepare_ms.size() / 2),
                   prepare_ms.end());
  std::nth_element(ms.begin(), ms.begin() + static_cast<ptrdiff_t>(ms.size() / 2), ms.end());
  const double self = navigation::self_mutual_information(a, options.bins);
  nlohmann::ordered_json out;
  out["tx"] = result.tx;
  out["ty"] = result.ty;
  out["mi"] = result.mi;
  out["nmi"] = self > 0.0 ? result.mi / self : 0.0;
  out["iterations"] = result.iterations;
  out["converged"] = result.converged;
  out["ms"] = ms[ms.size() / 2];
  out["prepare_ms"] = prepare_ms[prepare_ms.size() / 2];
  print_json(out);
  return kExitOk;
}

}  // namespace

Command add_register_command(CLI::App& root) {
  auto args = std::make_shared<RegisterArgs>();
  CLI::App* app = root.add_subcommand(
      "register",
      "Register image A (current) to image B (reference) by maximizing mutual information over a "
      "2-D translation. Sign: if B is A with its content moved by (+dx, +dy) pixels (right, down), "
      "the result is tx = +dx, ty = +dy. Prints one JSON object: tx, ty (pixels), mi (nats, the "
      "MI at the result), nmi (mi / MI(A, A)), iterations, converged, ms (median wall time of one "
      "registration against the prepared reference, image loading excluded) and prepare_ms "
      "(median time to prepare the reference: pyramid, bins, derivatives).");
  app->add_option("A", args->current, "Current image (any format OpenCV reads; read as 8-bit gray)")
      ->required();
  app->add_option("B", args->reference, "Reference image, same size as A")->required();
  app->add_option("--bins", args->bins, "Histogram bins N_c")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  app->add_option("--levels", args->levels,
                  "Pyramid levels; the last refinement is at full resolution")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  app->add_flag("--coarse", args->coarse,
                "Coarse mode (switching): 4 iterations per level, no search, from zero");
  app->add_option("--repeat", args->repeat, "Time N registrations and report the median")
      ->capture_default_str()
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  return Command{app, [args]() { return run_register(*args); }};
}

}  // namespace minav::cli
