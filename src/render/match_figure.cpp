#include "cfear/render/match_figure.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cstdio>

#include "vtk_png.h"

namespace cfear::render {

namespace {

struct Layer {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  void add(const Eigen::Vector2d& p, double z) {
    const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), z);
    cells->InsertNextCell(1, &id);
  }
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double z) {
    const vtkIdType ids[2] = {points->InsertNextPoint(a.x(), a.y(), z),
                              points->InsertNextPoint(b.x(), b.y(), z)};
    cells->InsertNextCell(2, ids);
  }
  void show(vtkRenderer* renderer, const unsigned char rgb[3], float size, bool lines = false) {
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    if (lines)
      poly->SetLines(cells);
    else
      poly->SetVerts(cells);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
    actor->GetProperty()->SetPointSize(size);
    actor->GetProperty()->SetLineWidth(size);
    renderer->AddActor(actor);
  }
};

void text(vtkRenderer* renderer, const std::string& s, int x, int y, const unsigned char rgb[3],
          int size = 18) {
  vtkNew<vtkTextActor> t;
  t->SetInput(s.c_str());
  t->GetTextProperty()->SetFontSize(size);
  t->GetTextProperty()->SetColor(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
  t->SetPosition(x, y);
  renderer->AddActor2D(t);
}

}  // namespace

void renderMatchFigure(const MatchFigure& f, const std::string& path, int width, int height) {
  vtkNew<vtkRenderer> renderer;
  const auto window = offscreenWindow(renderer, width, height);
  // Back to front: keyframes, the scan's points, its surface points (matched ones large).
  Layer keyframes, static_points, traffic_points, unmatched, matched_static, matched_traffic;
  for (const auto& p : f.keyframe_features) keyframes.add(p, 0.0);
  for (std::size_t i = 0; i < f.scan_points.size(); ++i)
    (i < f.scan_points_traffic.size() && f.scan_points_traffic[i] ? traffic_points : static_points)
        .add(f.scan_points[i], 0.1);
  for (std::size_t i = 0; i < f.scan_features.size(); ++i) {
    const bool matched = i < f.features_matched.size() && f.features_matched[i];
    const bool traffic = i < f.features_traffic.size() && f.features_traffic[i];
    (!matched  ? unmatched
     : traffic ? matched_traffic
               : matched_static)
        .add(f.scan_features[i], 0.2);
  }
  const unsigned char static_light[3] = {120, 150, 230}, traffic_light[3] = {250, 150, 150};
  const unsigned char black[3] = {0, 0, 0};
  keyframes.show(renderer, kKeyframeRgb, 7.0f);
  static_points.show(renderer, static_light, 1.5f);
  traffic_points.show(renderer, traffic_light, 1.5f);
  unmatched.show(renderer, black, 4.0f);
  matched_static.show(renderer, kStaticRgb, 9.0f);
  matched_traffic.show(renderer, kTrafficRgb, 9.0f);
  // A 10 m scale bar in the lower left corner of the view.
  const double aspect = static_cast<double>(height) / width;
  const Eigen::Vector2d corner =
      f.centre + Eigen::Vector2d(-0.9 * f.half_width_m, -0.92 * f.half_width_m * aspect);
  Layer bar;
  bar.line(corner, corner + Eigen::Vector2d(10, 0), 0.3);
  bar.show(renderer, black, 3.0f, true);
  const int bar_px = static_cast<int>(0.05 * width);
  text(renderer, "10 m", bar_px + static_cast<int>(10.0 / (2 * f.half_width_m) * width) + 8,
       static_cast<int>(0.035 * height), black, 16);
  text(renderer, f.title, 12, height - 30, black);
  text(renderer, "grey: keyframes' surface points", 12, height - 56, kKeyframeRgb, 16);
  text(renderer, "green: matched surface points on static structure", 12, height - 78, kStaticRgb,
       16);
  text(renderer, "red: matched surface points on moving traffic", 12, height - 100, kTrafficRgb,
       16);
  text(renderer, "black: unmatched; small: the scan's points (blue static, pink traffic)", 12,
       height - 122, black, 16);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(f.centre.x(), f.centre.y(), 10);
  camera->SetFocalPoint(f.centre.x(), f.centre.y(), 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(f.half_width_m * aspect);  // half the view's height
  camera->SetClippingRange(1, 100);
  savePng(window, path);
}

}  // namespace cfear::render
