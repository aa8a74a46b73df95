#include "comparison.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "cfear/baselines/pcl_baseline_matcher.h"
#include "cfear/eval/statistics.h"
#include "cfear/io/atomic_file.h"
#include "cfear/odometry/odometry_config.h"
#include "cfear/run/lockstep.h"

namespace cfear {

namespace {

// One method with one setting, and its run.
struct Contender {
  std::string method, setting;
  OdometryConfig config;                // the pipeline (for CFEAR's presets, all of it)
  std::optional<PclMatcherParams> pcl;  // the PCL matcher, empty for CFEAR's presets
  std::unique_ptr<RadarOdometry> odometry;
  LockstepRun run;
};

Contender pclContender(const PclMatcherParams& p, const OdometryConfig& pipeline) {
  Contender c;
  c.method = pclMethodName(p.method);
  c.setting = pclSettingText(p);
  c.config = pipeline;
  c.config.preset = c.method;
  c.pcl = p;
  return c;
}

void runAll(const ScanSequence& sequence, std::size_t scans, const std::vector<Contender*>& all,
            const std::string& stage, const ComparisonSettings& settings) {
  std::vector<LockstepRun*> runs;
  for (Contender* c : all) {
    c->odometry = c->pcl ? std::make_unique<RadarOdometry>(c->config, makePclMatcher(*c->pcl))
                         : std::make_unique<RadarOdometry>(c->config);
    c->run.odometry = c->odometry.get();
    runs.push_back(&c->run);
  }
  LockstepHooks hooks;
  if (settings.progress)
    hooks.after_scan = [&](std::size_t i, const PolarScan&) {
      settings.progress(stage, i + 1, scans);
    };
  runLockstep(sequence, scans, runs, hooks);
}

ComparisonRow rowOf(const Contender& c, const Trajectory& gt) {
  ComparisonRow r;
  r.method = c.method;
  r.setting = c.setting;
  r.ours = !c.pcl;
  if (c.run.error.empty()) r.accuracy = accuracyOf(c.odometry->trajectory(), gt);
  r.median_ms = medianOf(c.run.ms_per_scan);
  r.fallbacks = c.run.fallbacks;
  r.scans = c.run.ms_per_scan.size();
  r.error = c.run.error;
  return r;
}

// The sweep's score: translation error, lower is better; a pipeline that stopped is worst.
double score(const ComparisonRow& r) {
  return std::isfinite(r.accuracy.translation) ? r.accuracy.translation : 1e300;
}

// The best setting of each PCL method (indices into `swept`): lowest translation error, ties
// to fewer fallbacks.
std::vector<std::size_t> bestSettings(const std::vector<Contender>& swept,
                                      const std::vector<ComparisonRow>& rows,
                                      const std::vector<std::string>& pcl_methods) {
  std::vector<std::size_t> best;
  for (const auto& name : pcl_methods) {
    std::size_t winner = swept.size();
    for (std::size_t i = 0; i < swept.size(); ++i) {
      if (swept[i].method != name) continue;
      if (winner == swept.size() || score(rows[i]) < score(rows[winner]) ||
          (score(rows[i]) == score(rows[winner]) && rows[i].fallbacks < rows[winner].fallbacks))
        winner = i;
    }
    if (winner < swept.size()) best.push_back(winner);
  }
  return best;
}

std::vector<Contender*> pointersTo(std::vector<Contender>& a, std::vector<Contender>* b = nullptr) {
  std::vector<Contender*> all;
  for (auto& c : a) all.push_back(&c);
  if (b)
    for (auto& c : *b) all.push_back(&c);
  return all;
}

std::string fixed(double v, int decimals) {  // as printf's %.*f, "nan" included
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}
// For the tables: a dash where there is no value.
std::string number(double v, int decimals) { return std::isfinite(v) ? fixed(v, decimals) : "-"; }

}  // namespace

InputComparison compareOnInput(const ScanSequence& sequence, std::size_t n,
                               const std::vector<std::string>& presets,
                               const std::vector<std::string>& pcl_methods,
                               const ComparisonSettings& settings) {
  const Trajectory& gt = *sequence.groundTruth();
  const OdometryConfig pipeline = presetConfig("cfear-ctf-s10", sequence.kind());
  std::vector<Contender> swept;  // every PCL setting
  for (const auto& name : pcl_methods) {
    std::vector<PclMatcherParams> sweep = pclSweep(*pclMethodFromName(name));
    if (!settings.sweep) sweep.resize(1);
    for (const auto& p : sweep) swept.push_back(pclContender(p, pipeline));
  }
  std::vector<Contender> ours;
  for (const auto& name : presets) {
    Contender c;
    c.method = name;
    c.setting = "published";
    c.config = presetConfig(name, sequence.kind());
    ours.push_back(std::move(c));
  }

  // 1. The sweep on the first scans. An input no longer than that is run once, with ours and
  //    every setting together; otherwise the best settings then run the whole input with ours.
  InputComparison out;
  out.scans = n;
  out.tune_scans = std::min(n, settings.tune_scans);
  out.swept_whole = out.tune_scans == n;
  if (out.swept_whole)
    runAll(sequence, n, pointersTo(ours, &swept), "run", settings);
  else if (!swept.empty())
    runAll(sequence, out.tune_scans, pointersTo(swept), "sweep", settings);
  for (const auto& c : swept) out.sweep_rows.push_back(rowOf(c, gt));
  std::vector<Contender> chosen;  // the winners, run again over the whole input
  std::vector<const Contender*> table;
  for (const Contender& c : ours) table.push_back(&c);
  if (out.swept_whole) {
    for (const std::size_t i : bestSettings(swept, out.sweep_rows, pcl_methods))
      table.push_back(&swept[i]);
  } else {
    for (const std::size_t i : bestSettings(swept, out.sweep_rows, pcl_methods))
      chosen.push_back(pclContender(*swept[i].pcl, pipeline));
    runAll(sequence, n, pointersTo(ours, &chosen), "run", settings);
    for (const Contender& c : chosen) table.push_back(&c);
  }

  // 2. Ours, then each PCL method with its best setting.
  for (const Contender* c : table) {
    out.rows.push_back(rowOf(*c, gt));
    if (!c->odometry->trajectory().empty())
      out.trajectories.push_back({c->method, c->odometry->trajectory()});
    if (c->method == "cfear-ctf-s10") out.reference_ms = out.rows.back().median_ms;
  }
  return out;
}

std::string comparisonTable(const std::vector<ComparisonRow>& rows, bool drift,
                            double reference_ms) {
  std::ostringstream o;
  o << (drift ? "| method | setting | drift % | deg/100 m |"
              : "| method | setting | error m/pair | error deg/pair |")
    << " median ms/scan | time vs cfear-ctf-s10 | fallbacks | pairs off >1 m or >2 deg |\n";
  o << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const ComparisonRow& r : rows) {
    const int d = drift ? 2 : 3;
    std::string gross = std::to_string(r.accuracy.gross_pairs);
    if (!r.error.empty()) gross = "(" + r.error + ")";
    o << "| " << r.method << " | " << r.setting << " | " << number(r.accuracy.translation, d)
      << " | " << number(r.accuracy.rotation, d) << " | " << number(r.median_ms, 2) << " | "
      << (reference_ms > 0 ? number(r.median_ms / reference_ms, 1) + "x" : "-") << " | "
      << r.fallbacks << " | " << gross << " |\n";
  }
  return o.str();
}

void writeComparisonCsv(const std::string& path, const std::vector<ComparisonRow>& rows,
                        double reference_ms) {
  writeTextFileAtomically(path, [&](std::ostream& o) {
    o << "method,setting,metric,translation,rotation,median_ms_per_scan,"
         "time_ratio_to_cfear_ctf_s10,fallbacks,gross_pairs,scans,error\n";
    for (const ComparisonRow& r : rows) {
      o << r.method << ",\"" << r.setting << "\","
        << (r.accuracy.drift ? "kitti_drift" : "pair_rpe") << ','
        << fixed(r.accuracy.translation, 6) << ',' << fixed(r.accuracy.rotation, 6) << ','
        << fixed(r.median_ms, 4) << ','
        << fixed(reference_ms > 0 ? r.median_ms / reference_ms : 0.0, 4) << ',' << r.fallbacks
        << ',' << r.accuracy.gross_pairs << ',' << r.scans << ",\"" << r.error << "\"\n";
    }
  });
}

}  // namespace cfear
