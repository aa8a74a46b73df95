#include "cfear/render/plots.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "cfear/angles.h"
#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/render/plot_scales.h"
#include "vtk_png.h"

namespace cfear::render {

namespace {

vtkSmartPointer<vtkTable> table(
    const std::vector<std::pair<std::string, std::vector<double>>>& columns) {
  auto t = vtkSmartPointer<vtkTable>::New();
  for (const auto& [name, values] : columns) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    t->AddColumn(a);
  }
  const std::size_t rows = columns.empty() ? 0 : columns[0].second.size();
  t->SetNumberOfRows(static_cast<vtkIdType>(rows));
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < rows; ++r) t->SetValue(r, c, columns[c].second[r]);
  return t;
}

struct Chart {
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  Chart(int width, int height, const std::string& title) {
    view->GetRenderWindow()->SetOffScreenRendering(1);
    view->GetRenderWindow()->SetSize(width, height);
    view->GetRenderer()->SetBackground(1, 1, 1);
    view->GetScene()->AddItem(chart);
    chart->SetTitle(title);
    chart->GetTitleProperties()->SetFontSize(18);
    chart->SetShowLegend(true);
  }
  // A line through the table's rows; a single row is a point (VTK prints an error for a line
  // of one point: a drift plot of a path with only 100 m segments has one row).
  vtkPlot* line(vtkTable* t, int x, int y, const unsigned char rgb[3], float width) {
    vtkPlot* p = chart->AddPlot(t->GetNumberOfRows() < 2 ? vtkChart::POINTS : vtkChart::LINE);
    p->SetInputData(t, x, y);
    p->SetColor(rgb[0], rgb[1], rgb[2], 255);
    p->SetWidth(width);
    return p;
  }
};

// Our ticks instead of VTK's. A log axis places them at log10 of the values (VTK's plot
// coordinates when its log scale is active).
void setTicks(vtkAxis* axis, const AxisTicks& ticks, bool log_scale = false) {
  if (ticks.positions.empty()) return;  // an axis we cannot tick: VTK's own
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  for (std::size_t i = 0; i < ticks.positions.size(); ++i) {
    positions->InsertNextValue(log_scale ? std::log10(ticks.positions[i]) : ticks.positions[i]);
    labels->InsertNextValue(ticks.labels[i]);
  }
  axis->SetCustomTickPositions(positions, labels);
}

}  // namespace

void renderTrajectoryPlot(const Trajectory& est, const Trajectory* gt, const std::string& title,
                          const std::string& path, int width, int height) {
  Chart c(width, height, title);
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  auto columns = [&](const Trajectory& t) {
    std::vector<double> x, y;
    for (const auto& p : t) {
      x.push_back(p.pose(0, 3));
      y.push_back(p.pose(1, 3));
      lo_x = std::min(lo_x, x.back()), hi_x = std::max(hi_x, x.back());
      lo_y = std::min(lo_y, y.back()), hi_y = std::max(hi_y, y.back());
    }
    return std::make_pair(x, y);
  };
  std::vector<vtkSmartPointer<vtkTable>> keep;
  if (gt && gt->size() > 1) {  // a line needs two points (VTK warns on one)
    const auto [x, y] = columns(*gt);
    keep.push_back(table({{"x", x}, {"ground truth", y}}));
    // A wide band under the estimate: a perfect estimate still shows the ground truth on
    // both sides of its line.
    c.line(keep.back(), 0, 1, kGroundTruthRgb, 7.0f);
  }
  const auto [ex, ey] = columns(est);
  keep.push_back(table({{"x", ex}, {"estimate", ey}}));
  if (est.size() > 1) c.line(keep.back(), 0, 1, kEstimateRgb, 2.0f);
  if (!est.empty()) {  // start and end of the estimate
    const unsigned char start[3] = {0, 160, 0}, end[3] = {0, 0, 0};
    keep.push_back(table({{"x", {ex.front()}}, {"start", {ey.front()}}}));
    auto* s = vtkPlotPoints::SafeDownCast(c.chart->AddPlot(vtkChart::POINTS));
    s->SetInputData(keep.back(), 0, 1);
    s->SetColor(start[0], start[1], start[2], 255);
    s->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    s->SetMarkerSize(14);
    keep.push_back(table({{"x", {ex.back()}}, {"end", {ey.back()}}}));
    auto* e = vtkPlotPoints::SafeDownCast(c.chart->AddPlot(vtkChart::POINTS));
    e->SetInputData(keep.back(), 0, 1);
    e->SetColor(end[0], end[1], end[2], 255);
    e->SetMarkerStyle(vtkPlotPoints::SQUARE);
    e->SetMarkerSize(14);
  }
  // Equal axes: one metre is as long on both axes (plot area about the window less margins).
  const double plot_w = width - 110.0, plot_h = height - 130.0;
  double span_x = std::max(hi_x - lo_x, 1.0) * 1.08, span_y = std::max(hi_y - lo_y, 1.0) * 1.08;
  if (span_x / plot_w > span_y / plot_h)
    span_y = span_x * plot_h / plot_w;
  else
    span_x = span_y * plot_w / plot_h;
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  vtkAxis* bottom = c.chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = c.chart->GetAxis(vtkAxis::LEFT);
  bottom->SetBehavior(vtkAxis::FIXED);
  left->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(cx - span_x / 2, cx + span_x / 2);
  left->SetRange(cy - span_y / 2, cy + span_y / 2);
  bottom->SetTitle("x [m]");
  left->SetTitle("y [m]");
  savePng(c.view->GetRenderWindow(), path);
}

void renderDriftPlot(const DriftResult& drift, const std::string& path, int width, int height) {
  std::map<double, std::pair<double, int>> t, r;
  for (const auto& s : drift.segments) {
    t[s.length_m].first += 100.0 * s.translation_error, t[s.length_m].second++;
    r[s.length_m].first += 100.0 * 180.0 / kPi * s.rotation_error, r[s.length_m].second++;
  }
  std::vector<double> lengths, tv, rv;
  for (const auto& [len, v] : t) {
    lengths.push_back(len);
    tv.push_back(v.first / v.second);
    rv.push_back(r[len].first / r[len].second);
  }
  char title[160];
  std::snprintf(title, sizeof title, "Drift against segment length: %.2f %% / %.2f deg/100m",
                drift.translation_percent, drift.rotation_deg_per_100m);
  Chart c(width, height, title);
  auto data = table({{"length", lengths}, {"translation [%]", tv}, {"rotation [deg/100m]", rv}});
  c.line(data, 0, 1, kEstimateRgb, 3.0f);
  vtkPlot* rot = c.line(data, 0, 2, kGroundTruthRgb, 3.0f);
  c.chart->SetPlotCorner(rot, 1);  // right-hand axis
  c.chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("segment length [m]");
  c.chart->GetAxis(vtkAxis::LEFT)->SetTitle("translation error [%]");
  c.chart->GetAxis(vtkAxis::RIGHT)->SetTitle("rotation error [deg/100m]");
  for (int axis : {vtkAxis::LEFT, vtkAxis::RIGHT}) {
    c.chart->GetAxis(axis)->SetBehavior(vtkAxis::FIXED);
    const auto& v = axis == vtkAxis::LEFT ? tv : rv;
    c.chart->GetAxis(axis)->SetRange(
        0, v.empty() ? 1 : 1.2 * *std::max_element(v.begin(), v.end()) + 1e-9);
  }
  savePng(c.view->GetRenderWindow(), path);
}

void renderTimingPlot(const StageTimes& times, const std::string& path, int width, int height) {
  std::vector<double> index, total;
  for (std::size_t i = 0; i < times.filter_ms.size(); ++i) {
    index.push_back(static_cast<double>(i));
    total.push_back(times.filter_ms[i] + times.compensation_ms[i] + times.features_ms[i] +
                    times.registration_ms[i]);
  }
  // A scan the scheduler preempted takes 10-100 times the others: a y range up to it leaves
  // the bulk a flat line at the bottom. The title says how many were cut off.
  const BulkRange range = bulkRange(total);
  Chart c(width, height, timingTitle(range, total.size()));
  auto data = table({{"scan", index},
                     {"k-strongest filter", times.filter_ms},
                     {"motion compensation", times.compensation_ms},
                     {"surface points", times.features_ms},
                     {"registration", times.registration_ms},
                     {"total", total}});
  const unsigned char colours[5][3] = {
      {77, 175, 74}, {152, 78, 163}, {255, 127, 0}, {31, 100, 200}, {40, 40, 40}};
  for (int k = 0; k < 5; ++k) c.line(data, 0, k + 1, colours[k], k == 4 ? 2.0f : 1.5f);
  c.chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("scan");
  vtkAxis* left = c.chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle("ms");
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(0, range.top);
  setTicks(left, linearTicks(0, range.top, false));
  savePng(c.view->GetRenderWindow(), path);
}

}  // namespace cfear::render

namespace cfear::render {

void renderAccuracyVsTime(const std::vector<MethodPoint>& methods, const std::string& error_label,
                          const std::string& title, const std::string& path, int width,
                          int height) {
  // Colour-blind safe palette (Okabe-Ito), in the order the methods come.
  static const unsigned char kPalette[][3] = {
      {0, 114, 178},  {213, 94, 0}, {0, 158, 115},  {204, 121, 167}, {230, 159, 0},
      {86, 180, 233}, {0, 0, 0},    {240, 228, 66}, {120, 120, 120}, {150, 60, 30}};
  Chart c(width, height, title);
  std::vector<vtkSmartPointer<vtkTable>> keep;
  double lo_t = 1e300, hi_t = 0, lo_e = 1e300, hi_e = 0;
  std::size_t shown = 0;
  for (const MethodPoint& m : methods) {
    if (!(std::isfinite(m.error) && m.error > 0) || !(m.ms_per_scan > 0)) continue;
    keep.push_back(table({{"time", {m.ms_per_scan}}, {m.name, {m.error}}}));
    auto* p = vtkPlotPoints::SafeDownCast(c.chart->AddPlot(vtkChart::POINTS));
    p->SetInputData(keep.back(), 0, 1);
    const unsigned char* rgb = kPalette[shown % (sizeof kPalette / sizeof kPalette[0])];
    p->SetColor(rgb[0], rgb[1], rgb[2], 255);
    p->SetMarkerStyle(m.ours ? vtkPlotPoints::CIRCLE : vtkPlotPoints::SQUARE);
    p->SetMarkerSize(16);
    lo_t = std::min(lo_t, m.ms_per_scan), hi_t = std::max(hi_t, m.ms_per_scan);
    lo_e = std::min(lo_e, m.error), hi_e = std::max(hi_e, m.error);
    ++shown;
  }
  if (shown == 0) throw Error(path, "no method with a finite, positive error to plot");
  vtkAxis* bottom = c.chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle("median time per scan (ms, log scale)");
  bottom->SetLogScale(true);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(lo_t / 1.6, hi_t * 1.6);
  setTicks(bottom, logTicks(lo_t / 1.6, hi_t * 1.6), true);
  vtkAxis* left = c.chart->GetAxis(vtkAxis::LEFT);
  // Errors span orders of magnitude (a method that fails drifts 100 times more than one that
  // works): a log axis keeps the good ones apart.
  left->SetTitle(error_label + ", log scale");
  left->SetLogScale(true);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lo_e / 1.4, hi_e * 1.4);
  setTicks(left, logTicks(lo_e / 1.4, hi_e * 1.4), true);
  c.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  c.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  savePng(c.view->GetRenderWindow(), path);
}

void renderLinePlot(const std::vector<LineSeries>& series, const std::vector<std::string>& x_labels,
                    const std::string& x_title, const std::string& y_title,
                    const std::string& title, const std::string& path, int width, int height) {
  static const unsigned char kPalette[][3] = {{0, 114, 178},   {213, 94, 0},   {0, 158, 115},
                                              {204, 121, 167}, {230, 159, 0},  {86, 180, 233},
                                              {0, 0, 0},       {120, 120, 120}};
  Chart c(width, height, title);
  std::vector<vtkSmartPointer<vtkTable>> keep;
  double lo_x = 1e300, hi_x = -1e300, hi_y = 0;
  bool whole_numbers = true;  // an integer parameter (max_keyframes): whole-number ticks
  std::size_t shown = 0;
  for (const LineSeries& s : series) {
    if (s.x.empty() || s.x.size() != s.y.size()) continue;
    keep.push_back(table({{"x", s.x}, {s.name, s.y}}));
    const unsigned char* rgb = kPalette[shown % (sizeof kPalette / sizeof kPalette[0])];
    vtkPlot* line = c.line(keep.back(), 0, 1, rgb, 3.0f);
    if (auto* points = vtkPlotPoints::SafeDownCast(line)) {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(10);
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      lo_x = std::min(lo_x, s.x[i]), hi_x = std::max(hi_x, s.x[i]);
      whole_numbers = whole_numbers && s.x[i] == std::floor(s.x[i]);
      if (std::isfinite(s.y[i])) hi_y = std::max(hi_y, s.y[i]);
    }
    ++shown;
  }
  if (shown == 0) throw Error(path, "no series with points to plot");
  vtkAxis* bottom = c.chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle(x_title);
  bottom->SetBehavior(vtkAxis::FIXED);
  const double pad = std::max(hi_x - lo_x, 1.0) * 0.05;
  bottom->SetRange(lo_x - pad, hi_x + pad);
  AxisTicks ticks;  // names at x = 0, 1, ..., or numbers
  for (std::size_t i = 0; i < x_labels.size(); ++i) {
    ticks.positions.push_back(static_cast<double>(i));
    ticks.labels.push_back(x_labels[i]);
  }
  setTicks(bottom, x_labels.empty() ? linearTicks(lo_x - pad, hi_x + pad, whole_numbers) : ticks);
  vtkAxis* left = c.chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle(y_title);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(0, hi_y > 0 ? 1.15 * hi_y : 1.0);  // drift from zero: differences at scale
  c.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  c.chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  savePng(c.view->GetRenderWindow(), path);
}

}  // namespace cfear::render
