#pragma once
// One render window to one PNG file, written atomically (the renderers' common last step).
#include <string>

class vtkRenderWindow;

namespace cfear::render {

// Renders `window` and writes what it shows to `path`; throws cfear::Error naming the file.
void savePng(vtkRenderWindow* window, const std::string& path);

}  // namespace cfear::render
