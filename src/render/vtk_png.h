#pragma once
// One render window to one PNG file, written atomically (the renderers' common last step).
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <string>

namespace cfear::render {

// A `width` x `height` offscreen window showing `renderer` on a white background: the 3-D
// figures' (keyframe map, matches) common first step.
vtkSmartPointer<vtkRenderWindow> offscreenWindow(vtkRenderer* renderer, int width, int height);

// Renders `window` and writes what it shows to `path`; throws cfear::Error naming the file.
void savePng(vtkRenderWindow* window, const std::string& path);

}  // namespace cfear::render
