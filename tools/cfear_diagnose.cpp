// cfear_diagnose: why a simulated drive goes wrong. Runs CFEAR on a simulated scene with parts
// of it taken out (its traffic, any of its materials, the standing start), and reports what
// only a simulation knows: the gross pairs (consecutive poses off by more than 1 m or 2
// degrees) and whether the per-scan confidence flagged them, the share of returns and of
// matched surface points on moving traffic, and figures of chosen scans' matches.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cfear/error.h"
#include "cfear/io/config_file.h"
#include "cfear/odometry/config_text.h"
#include "cli_args.h"
#include "drive_diagnosis.h"
#include "progress.h"

namespace {

const char* kUsage = R"(usage: cfear_diagnose --simulate SCENE [options]

options:
  --simulate SCENE    urban, suburban, highway, forest, corridor, motorway
  --length-m M        drive length (default 2000)
  --seed N            simulation seed (default 7)
  --preset NAME       odometry preset (default cfear-ctf-s10)
  --set K=V[,K=V]     odometry parameters, as cfear_odometry takes them
  --no-traffic        the scene's traffic stays at home
  --without LIST      comma-separated materials taken out of the scene (pole, clutter, sign,
                      guard_rail, rail_post, concrete_barrier, vegetation, tree_trunk, fence,
                      tunnel_wall, facade, car)
  --skip-s S          start S seconds into the drive (a moving start)
  --figures LIST      comma-separated scan indices to draw: the scan's matched surface points
                      over the keyframes, static and traffic coloured apart
  --out FOLDER        where the figures go (default diagnose/)
  --header            print the table's header line first
  --quiet             no progress output
  --help, -h          this text

Prints one Markdown table row: the drive, drift (% and deg/100 m), gross pairs (from scan 20
on), fallbacks, weak scans (one direction unconstrained) and those the points placed (slid),
low-confidence scans and how many of the gross pairs they caught, the share of returns on
traffic and of matched surface points on traffic, and estimated / true path length.
)";

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

int run(int argc, char** argv) {
  const cfear::cli::Args args(argc, argv, kUsage,
                              {"--simulate", "--length-m", "--seed", "--preset", "--set",
                               "--without", "--skip-s", "--figures", "--out"},
                              {"--no-traffic", "--header", "--quiet"});
  if (args.helpShown()) return 0;
  if (!args.positional().empty()) throw cfear::Error("", "cfear_diagnose takes no folder");
  if (!args.has("--simulate")) throw cfear::Error("", "--simulate SCENE is required");
  cfear::diagnose::Options options;
  options.sim.scene = cfear::sim::sceneFromName(args.text("--simulate", ""));
  options.sim.length_m = args.number("--length-m", 2000.0);
  if (!(options.sim.length_m > 0 && options.sim.length_m <= 1e5))
    throw cfear::Error("", "--length-m must be within (0, 100000]");
  options.sim.seed = args.seed();
  options.sim.radar.scene_traffic = !args.has("--no-traffic");
  for (const std::string& m : splitList(args.text("--without", "")))
    options.sim.without.push_back(cfear::sim::materialFromName(m));
  options.sim.skip_s = args.number("--skip-s", 0.0);
  if (!(options.sim.skip_s >= 0 && options.sim.skip_s <= 3600))
    throw cfear::Error("", "--skip-s must be within [0, 3600]");
  cfear::ConfigSources sources;
  sources.preset = args.text("--preset", "cfear-ctf-s10");
  sources.overrides = args.text("--set", "");
  options.config = cfear::layeredConfig(sources);
  for (const std::string& s : splitList(args.text("--figures", ""))) {
    int i = 0;
    try {
      std::size_t used = 0;
      i = std::stoi(s, &used);
      if (used != s.size() || i < 0) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      throw cfear::Error("", "--figures: '" + s + "' is not a scan index");
    }
    options.figure_scans.push_back(static_cast<std::size_t>(i));
  }
  if (!options.figure_scans.empty()) {
    options.figure_folder = args.text("--out", "diagnose");
    std::filesystem::create_directories(options.figure_folder);
  }
  cfear::cli::Progress progress(0, "diagnosis", args.has("--quiet"));
  std::unique_ptr<cfear::cli::Progress> live;
  const cfear::diagnose::Result r =
      cfear::diagnose::run(options, [&](std::size_t done, std::size_t total) {
        if (!live)
          live = std::make_unique<cfear::cli::Progress>(total, "diagnosis", args.has("--quiet"));
        live->update(done);
      });
  if (live) live->finish();
  std::string edits;
  if (args.has("--no-traffic")) edits += " no traffic";
  if (args.has("--without")) edits += " without " + args.text("--without", "");
  if (options.sim.skip_s > 0) edits += " from " + args.text("--skip-s", "") + " s in";
  if (args.has("--set")) edits += " " + args.text("--set", "");
  if (args.has("--header"))
    std::printf(
        "| drive | drift | gross pairs | fallbacks | weak / slid | low confidence (gross caught) "
        "| returns on traffic | matches on traffic | path est/true |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  char drift[64];
  if (r.accuracy.drift)
    std::snprintf(drift, sizeof drift, "%.2f %% / %.2f", r.accuracy.translation,
                  r.accuracy.rotation);
  else
    std::snprintf(drift, sizeof drift, "n/a");
  std::printf(
      "| %s %.0f m seed %d, %s%s | %s | %zu | %zu | %zu / %zu | %zu of %zu (%zu of %zu) | %.1f %% "
      "| "
      "%.1f %% | %.4f |\n",
      cfear::sim::sceneName(options.sim.scene).c_str(), options.sim.length_m,
      static_cast<int>(options.sim.seed), options.config.preset.c_str(), edits.c_str(), drift,
      r.gross_after_20, r.fallbacks, r.weak, r.slid, r.confidence.flagged, r.confidence.scans,
      r.confidence.gross_flagged, r.confidence.gross, 100 * r.traffic_points,
      100 * r.traffic_matches, r.path_ratio);
  for (const std::string& f : r.figures) std::printf("cfear_diagnose: wrote %s\n", f.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return cfear::cli::runTool("cfear_diagnose", run, argc, argv); }
