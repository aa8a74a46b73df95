// cfear_convert: a radar dataset folder (Oxford, Boreas, MulRan, RADIATE) to one PCD file per scan,
// plus the ground truth as a trajectory file. Output is staged in a hidden folder and moved
// into place only when every scan converted, so a failure leaves no partial output.
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "bag_flags.h"
#include "cfear/datasets/bag_writer.h"
#include "cfear/error.h"
#include "cfear/io/staged_folder.h"
#include "cfear/odometry/config_text.h"
#include "cfear/run/input_spec.h"
#include "cli_args.h"
#include "progress.h"
#include "scans_to_pcd.h"

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage = R"(usage: cfear_convert <dataset folder> <output folder> [options]
       cfear_convert --simulate SCENE <output folder> [--length-m M] [--seed N] [options]
       cfear_convert <dataset folder | bag> --bag <recording.bag | recording.db3> [options]

Writes <output folder>/<scan stamp>.pcd for every scan (binary PCD, PointRadar fields
x y z intensity time_offset_s), named as the dataset names its scans (RADIATE, whose files
are frame numbers: by the frame's time in microseconds) and, when the dataset has ground truth,
ground_truth.tum (TUM) and ground_truth_kitti.txt (KITTI), one pose per scan.

With --bag, the scans go into a ROS bag instead (ROS 1 .bag or ROS 2 .db3, by the extension):
sensor_msgs/Image on /Navtech/Polar in the Oxford layout and the ground truth as
nav_msgs/Odometry on /gt, the topics the original CFEAR reads, so both can run on one bag.

options:
  --bag FILE           write a ROS bag (written whole and renamed into place)
  --dataset NAME       auto (default), oxford, boreas, mulran, radiate or bag; for a bag, the
                       dataset whose radar recorded it
)" CFEAR_BAG_FLAGS R"(
  --simulate SCENE     convert a simulated Oxford drive instead (urban, suburban, highway,
                       forest, corridor, motorway), rendered in memory
  --length-m M         length of the simulated drive (default 200)
  --seed N             seed of the simulated drive (default 7)
  --dense              save the whole polar scan as an organized cloud (azimuths x bins)
  --ascii              ASCII PCD instead of binary
  --k N                bins kept per azimuth (default 12)
  --z-min Z            minimum intensity, 0..255 (default 60)
  --min-distance M     ignore bins closer than M metres (default 2.5)
  --resolution M       override the dataset's range resolution (m/bin)
  --limit N            convert only the first N scans
  --no-gt              do not read or write ground truth
  --force              write into an output folder that already has files
  --quiet              no progress output
  --help, -h           this text
  --version            the library version
)";

cfear::InputSpec inputOf(const cfear::cli::Args& args) {
  const auto& pos = args.positional();
  if (args.has("--simulate")) {
    if (pos.size() != 1)
      throw cfear::Error("", "--simulate takes exactly one output folder (see --help)");
    cfear::sim::SimulationParams sim;
    sim.scene = cfear::sim::sceneFromName(args.text("--simulate", "urban"));
    sim.length_m = args.number("--length-m", 200.0);
    sim.seed = args.seed();
    return cfear::simulatedInput(sim);
  }
  if (pos.size() != (args.has("--bag") ? 1u : 2u))
    throw cfear::Error("",
                       args.has("--bag")
                           ? "--bag takes the bag's path; expected one dataset folder (see --help)"
                           : "expected a dataset folder and an output folder (see --help)");
  cfear::SequenceOptions options;
  options.load_ground_truth = !args.has("--no-gt");
  options.range_resolution_m = args.number("--resolution", 0.0);
  if (args.has("--resolution") && options.range_resolution_m <= 0)
    throw cfear::Error("", "--resolution must be positive");
  cfear::InputSpec spec = cfear::folderInput(
      pos[0], cfear::datasetKindFromName(args.text("--dataset", "auto")), options);
  cfear::cli::applyBagFlags(args, spec);
  return spec;
}

// The input as a ROS bag: every scan, the ground truth if it has one.
int writeBag(const cfear::cli::Args& args, const cfear::InputSpec& spec) {
  for (const char* flag : {"--dense", "--ascii", "--k", "--z-min", "--min-distance", "--limit"})
    if (args.has(flag)) throw cfear::Error("", std::string(flag) + " is for PCD output, not --bag");
  const std::string bag = args.text("--bag", "");
  const std::string extension = std::filesystem::path(bag).extension().string();
  if (extension != ".bag" && extension != ".db3")
    throw cfear::Error(bag, "--bag: the bag's name must end in .bag (ROS 1) or .db3 (ROS 2)");
  std::error_code ec;
  if (std::filesystem::exists(bag, ec) && !args.has("--force"))
    throw cfear::Error(bag, "exists (--force replaces it)");
  const cfear::OpenedInput input = cfear::openInput(spec);
  if (extension == ".bag")
    cfear::writeRos1Bag(bag, *input.sequence);
  else
    cfear::writeRos2Bag(bag, *input.sequence);
  std::printf("cfear_convert: %zu %s scans -> %s (%s)\n", input.sequence->size(),
              cfear::datasetKindName(input.sequence->kind()).c_str(), bag.c_str(),
              input.sequence->groundTruth() ? "with ground truth on /gt" : "no ground truth");
  return 0;
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(
      argc, argv, kUsage,
      {"--dataset", "--k", "--z-min", "--min-distance", "--resolution", "--limit", "--simulate",
       "--length-m", "--seed", "--bag", "--topic", "--gt-topic"},
      {"--dense", "--ascii", "--no-gt", "--force", "--quiet"});
  if (args.helpShown()) return 0;
  cfear::PcdConversion conversion;
  {  // the odometry's own parameter checks: the same ranges and messages
    cfear::OdometryConfig checked;
    for (const auto& [flag, key] :
         {std::pair{"--k", "k"}, {"--z-min", "z_min"}, {"--min-distance", "min_distance_m"}})
      if (args.has(flag)) {
        try {
          cfear::setConfigValue(checked, key, args.text(flag, ""));
        } catch (const cfear::Error& e) {
          throw cfear::Error("", std::string(flag) + ": " + e.what());
        }
      }
    conversion.filter = checked.filter;
  }
  conversion.dense = args.has("--dense");
  conversion.encoding =
      args.has("--ascii") ? cfear::PcdEncoding::kAscii : cfear::PcdEncoding::kBinary;
  const cfear::InputSpec spec = inputOf(args);
  if (args.has("--bag")) return writeBag(args, spec);
  cfear::StagedFolder output(args.positional().back(), args.has("--force"));
  cfear::cli::noteLeftovers(output);
  const cfear::OpenedInput input = cfear::openInput(spec);
  const int limit = args.integer("--limit", 0);
  if (args.has("--limit") && limit < 1) throw cfear::Error("", "--limit must be at least 1");
  const std::size_t n =
      limit > 0 ? std::min<std::size_t>(limit, input.sequence->size()) : input.sequence->size();

  const auto stage = output.begin();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::cli::Progress progress(n, "converting", args.has("--quiet"));
  const std::size_t points =
      cfear::writeScansAsPcd(*input.sequence, n, stage, conversion, [&](std::size_t i) {
        if (g_interrupted) throw cfear::Error("", "interrupted; no output written");
        progress.update(i + 1);
      });
  progress.finish();
  output.commit();
  const std::string gt_note = !input.sequence->groundTruth()
                                  ? "no ground truth"
                                  : "ground truth from " +
                                        (spec.simulation ? std::string("the simulator")
                                                         : input.sequence->groundTruthPath()) +
                                        " -> ground_truth.tum";
  std::printf("cfear_convert: %zu %s scans -> %s (%s, mean %.0f points/scan) in %.1f s; %s\n", n,
              cfear::datasetKindName(input.sequence->kind()).c_str(),
              output.destination().string().c_str(), conversion.dense ? "dense" : "k-strongest",
              static_cast<double>(points) / n, progress.elapsed_s(), gt_note.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_convert", run, argc, argv); }
