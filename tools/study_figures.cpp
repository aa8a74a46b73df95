#include "study_figures.h"

#include <map>
#include <string>

#include "cfear/study/study_report.h"
#include "cli_args.h"
#ifdef CFEAR_WITH_RENDER
#include "cfear/render/plots.h"
#include "cfear/render/x_display.h"
#endif

void drawStudyFigures(const std::vector<cfear::study::JobResult>& jobs, bool timing,
                      const std::filesystem::path& out) {
#ifdef CFEAR_WITH_RENDER
  cfear::render::EnsureXDisplay display;
  for (const auto& f : cfear::study::sweepFigures(jobs)) {
    std::vector<cfear::render::LineSeries> series;
    for (const auto& s : f.series) series.push_back({s.name, s.x, s.y});
    cfear::render::renderLinePlot(series, f.x_labels, f.key,
                                  "translation drift (%), mean over jobs", "drift against " + f.key,
                                  (out / ("drift_vs_" + f.key + ".png")).string());
  }
  if (!timing) return;
  std::map<std::string, std::vector<cfear::render::MethodPoint>> points;
  for (const auto& row : cfear::study::summarise(jobs))
    if (row.with_drift > 0 && row.median_ms > 0)
      points[row.dataset].push_back({row.setting, row.median_ms, row.drift_percent, true});
  for (const auto& [dataset, p] : points)
    cfear::render::renderAccuracyVsTime(p, "translation drift (%)",
                                        dataset + ": accuracy against time per scan",
                                        (out / ("accuracy_vs_time_" + dataset + ".png")).string());
#else
  (void)jobs, (void)timing, (void)out;
  cfear::cli::say("no figures: this build has no VTK rendering");
#endif
}
