// cfear_simulate: writes a simulated spinning-radar drive in the Oxford, Boreas or MulRan
// layout, with exact ground truth, for the dataset readers to read back like a real one.
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cfear/error.h"
#include "cfear/io/staged_folder.h"
#include "cfear/sim/sensor_preset.h"
#include "cfear/sim/sequence_writer.h"
#include "cfear/sim/simulated_sequence.h"
#include "cli_args.h"
#include "progress.h"

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int) { g_interrupted = 1; }

const char* kUsage = R"(usage: cfear_simulate [options] <output folder>

Simulates a drive and writes it as a dataset folder (scans as PNG, ground truth as the
dataset's pose file), readable by every cfear tool.

options:
  --scene NAME         urban (default), suburban, highway (the stress test), forest, corridor,
                       motorway (a realistic one, with its own traffic)
  --length-m M         length of the generated drive (default 2000)
  --trajectory FILE    drive along a real route instead, scan k at the route's pose k: an
                       Oxford radar_odometry.csv, a Boreas applanix/radar_poses.csv, KITTI poses
                       (one per 4 Hz radar frame) or a Boreas benchmark file
  --seed N             world, drive and noise seed (default 7)
  --format NAME        oxford (default), boreas or mulran
  --sensor NAME        oxford (CTS350-X), boreas (CIR304-H), boreas-rt (RAS6), mulran (CIR204-H);
                       default: the format's own sensor
  --max-scans N        stop after N scans
  --moving-vehicles N  vehicles driving in the other lane (default 0; the motorway scene
                       has its own traffic in both carriageways)
  --force              write into an output folder that already has files
  --quiet              no progress output
  --help, -h           this text
  --version            the library version
)";

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage,
                              {"--scene", "--length-m", "--trajectory", "--seed", "--format",
                               "--sensor", "--max-scans", "--moving-vehicles"},
                              {"--force", "--quiet"});
  if (args.helpShown()) return 0;
  if (args.positional().size() != 1)
    throw cfear::Error("", "expected one output folder (see --help)");
  cfear::sim::SimulationParams params;
  params.scene = cfear::sim::sceneFromName(args.text("--scene", "urban"));
  params.length_m = args.number("--length-m", 2000.0);
  if (!(params.length_m > 0)) throw cfear::Error("", "--length-m must be positive");
  params.seed = args.seed();
  const auto format = cfear::datasetKindFromName(args.text("--format", "oxford"));
  if (format == cfear::DatasetKind::kAuto || format == cfear::DatasetKind::kRadiate)
    throw cfear::Error("", "--format must be oxford, boreas or mulran");
  const auto& sensor = args.has("--sensor") ? cfear::sim::sensorPreset(args.text("--sensor", ""))
                                            : cfear::sim::defaultSensorFor(format);
  if (sensor.format != format)
    throw cfear::Error("", "sensor '" + sensor.name + "' is recorded in the " +
                               cfear::datasetKindName(sensor.format) + " layout, not " +
                               cfear::datasetKindName(format));
  params.sensor = sensor.name;
  params.trajectory_file = args.text("--trajectory", "");
  const int max_scans = args.integer("--max-scans", 0);
  if (args.has("--max-scans") && max_scans < 1)
    throw cfear::Error("", "--max-scans must be at least 1");
  params.max_scans = static_cast<std::size_t>(max_scans);
  params.radar.moving_vehicles = args.integer("--moving-vehicles", 0);
  if (params.radar.moving_vehicles < 0)
    throw cfear::Error("", "--moving-vehicles must not be negative");

  cfear::StagedFolder output(args.positional()[0], args.has("--force"));
  cfear::cli::noteLeftovers(output);
  const cfear::sim::SimulatedSequence sequence(params);
  const auto stage = output.begin();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  cfear::cli::Progress progress(sequence.size(), "simulating", args.has("--quiet"));
  cfear::sim::writeSimulatedSequence(sequence, stage.string(), [&](std::size_t done) {
    if (g_interrupted) throw cfear::Error("", "interrupted; no output written");
    progress.update(done);
  });
  progress.finish();
  output.commit();
  std::printf(
      "cfear_simulate: %zu %s scans (%s layout, %s) -> %s: %.1f m in %.0f s of driving, simulated "
      "in %.1f s\n",
      sequence.size(), cfear::sim::sceneName(params.scene).c_str(),
      cfear::datasetKindName(format).c_str(), sensor.model.c_str(),
      output.destination().string().c_str(), cfear::pathLength_m(*sequence.groundTruth()),
      (sequence.size() - 1) * params.radar.sweep_s, progress.elapsed_s());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_simulate", run, argc, argv); }
