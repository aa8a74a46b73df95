// The keyframe map seen from above (renderKeyframeMap of plots.h), with a scale bar in metres.
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <array>
#include <cstdio>

#include "cfear/render/plot_scales.h"
#include "cfear/render/plots.h"
#include "vtk_png.h"

namespace cfear::render {

namespace {

void addText(vtkRenderer* renderer, const std::string& s, double x, double y) {
  vtkNew<vtkTextActor> caption;
  caption->SetInput(s.c_str());
  caption->GetTextProperty()->SetFontSize(18);
  caption->GetTextProperty()->SetColor(0, 0, 0);
  caption->SetPosition(x, y);
  renderer->AddActor2D(caption);
}

// A bar `length_px` long at the lower left, with end ticks and its length in metres above it.
void addScaleBar(vtkRenderer* renderer, double length_m, double length_px) {
  const double x0 = 40, y0 = 40, tick = 8, x1 = x0 + length_px;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const auto& [xa, ya, xb, yb] : {std::array<double, 4>{x0, y0, x1, y0},
                                       {x0, y0 - tick, x0, y0 + tick},
                                       {x1, y0 - tick, x1, y0 + tick}}) {
    const vtkIdType seg[2] = {points->InsertNextPoint(xa, ya, 0),
                              points->InsertNextPoint(xb, yb, 0)};
    lines->InsertNextCell(2, seg);
  }
  vtkNew<vtkPolyData> bar;
  bar->SetPoints(points);  // viewport pixels: the mapper draws them as they are
  bar->SetLines(lines);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(bar);
  vtkNew<vtkActor2D> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0, 0, 0);
  actor->GetProperty()->SetLineWidth(3);
  renderer->AddActor2D(actor);
  char label[64];
  std::snprintf(label, sizeof label, "%g m", length_m);
  addText(renderer, label, x0, y0 + tick + 4);
}

}  // namespace

void renderKeyframeMap(const std::vector<SurfaceFeature>& features, const Trajectory& trajectory,
                       const std::string& path, int width, int height) {
  vtkNew<vtkRenderer> renderer;
  const auto window = offscreenWindow(renderer, width, height);
  // Surface points as dots, normals as 1.5 m strokes.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines;
  for (const auto& f : features) {
    const vtkIdType a = points->InsertNextPoint(f.mean.x(), f.mean.y(), 0.0);
    const vtkIdType b = points->InsertNextPoint(f.mean.x() + 1.5 * f.normal.x(),
                                                f.mean.y() + 1.5 * f.normal.y(), 0.0);
    verts->InsertNextCell(1, &a);
    const vtkIdType seg[2] = {a, b};
    lines->InsertNextCell(2, seg);
  }
  auto actorOf = [&](vtkPolyData* poly, const unsigned char rgb[3], double width_px) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
    actor->GetProperty()->SetPointSize(static_cast<float>(width_px + 2));
    actor->GetProperty()->SetLineWidth(static_cast<float>(width_px));
    renderer->AddActor(actor);
  };
  vtkNew<vtkPolyData> dots, strokes;
  dots->SetPoints(points);
  dots->SetVerts(verts);
  strokes->SetPoints(points);
  strokes->SetLines(lines);
  const unsigned char dark[3] = {30, 30, 30}, normal[3] = {120, 120, 120};
  actorOf(strokes, normal, 1.0);
  actorOf(dots, dark, 1.0);
  vtkNew<vtkPoints> path_points;
  vtkNew<vtkCellArray> path_line;
  for (const auto& p : trajectory) path_points->InsertNextPoint(p.pose(0, 3), p.pose(1, 3), 0.01);
  std::vector<vtkIdType> ids(trajectory.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<vtkIdType>(i);
  if (!ids.empty()) path_line->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  vtkNew<vtkPolyData> path_poly;
  path_poly->SetPoints(path_points);
  path_poly->SetLines(path_line);
  actorOf(path_poly, kEstimateRgb, 3.0);
  addText(renderer,
          "Keyframe map: " + std::to_string(features.size()) + " surface points with normals", 12,
          height - 32);
  // Seen from above, without perspective.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  // The parallel scale is half the view's height in metres; the window has square pixels.
  const double view_height_m = 2 * camera->GetParallelScale();
  if (view_height_m > 0) {
    const double px_per_m = height / view_height_m;
    const double bar_m = scaleBarLength_m(width / px_per_m);
    addScaleBar(renderer, bar_m, bar_m * px_per_m);
  }
  savePng(window, path);
}

}  // namespace cfear::render
