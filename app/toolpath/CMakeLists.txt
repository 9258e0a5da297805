# ppfc_toolpath: what to print on a skin, in the skin frame and SI units: the print
# region (a wound found on a mesh, or an outline drawn by a clinician), the infill that
# covers it along the skin (zigzag, contours), its pieces and the travel between them,
# G-code from a slicer placed on the skin, and the geometric metrics of a region
# (coverage, overfill, line spacing). Independent of the scenario and of the run.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
add_library(ppfc_toolpath
  skin_chart.cpp
  polygons.cpp
  region.cpp
  outline_csv.cpp
  grid_contour.cpp
  wound_finder.cpp
  skin_offset.cpp
  toolpath.cpp
  turns.cpp
  zigzag.cpp
  infill.cpp
  gcode.cpp
  gcode_place.cpp
  region_metrics.cpp
)
target_include_directories(ppfc_toolpath PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_toolpath
  PUBLIC ppfc_surface ppfc_yaml ppfc_metrics Eigen3::Eigen
  PRIVATE PkgConfig::POLYCLIPPING nanoflann::nanoflann ppfc_warnings)
