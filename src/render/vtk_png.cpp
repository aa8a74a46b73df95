#include "vtk_png.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"

namespace cfear::render {

vtkSmartPointer<vtkRenderWindow> offscreenWindow(vtkRenderer* renderer, int width, int height) {
  renderer->SetBackground(1, 1, 1);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  return window;
}

void savePng(vtkRenderWindow* window, const std::string& path) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  AtomicFile file(path);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.tempPath().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0) throw Error(path, "cannot write PNG");
  file.commit();
}

}  // namespace cfear::render
