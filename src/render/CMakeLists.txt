# cfear::vtk: the result figures, rendered offscreen with VTK. Debian's VTK 9.1 renders
# through X only; cfear::render::EnsureXDisplay provides one. VTK and X11 are private.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel ChartsCore ViewsContext2D
  RenderingCore RenderingOpenGL2 RenderingContextOpenGL2 RenderingFreeType RenderingAnnotation
  IOImage InteractionStyle)
find_package(X11 REQUIRED)
add_library(cfear_vtk x_display.cpp vtk_png.cpp plot_scales.cpp plots.cpp keyframe_map.cpp
  match_figure.cpp figures.cpp)
add_library(cfear::vtk ALIAS cfear_vtk)
set_target_properties(cfear_vtk PROPERTIES EXPORT_NAME vtk POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(cfear_vtk PUBLIC cfear_evaluation PRIVATE ${VTK_LIBRARIES} X11::X11)
target_compile_options(cfear_vtk PRIVATE ${CFEAR_WARNINGS})
cfear_no_undefined(cfear_vtk)
cfear_layer(cfear_vtk render)
vtk_module_autoinit(TARGETS cfear_vtk MODULES ${VTK_LIBRARIES})
install(TARGETS cfear_vtk EXPORT cfearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
cfear_install_headers(${PROJECT_SOURCE_DIR}/include ${CFEAR_VTK_HEADERS})
