# ppfc_deposit: the deposited bead as part of the world, a height field over
# the skin in the skin's own frame (the deposit of each control step, the
# queries of skin plus bead: top, ray, gap, contact), the fill error of a
# filled wound against the intact skin, a wound sliced into layers and the
# fields whose zero contour outlines their regions, the bead's top as a mesh
add_library(ppfc_deposit
  height_grid.cpp
  deposited_surface.cpp
  deposit_step.cpp
  stroke_tips.cpp
  bead_queries.cpp
  skin_and_bead.cpp
  fill_error.cpp
  layers.cpp
  bead_mesh.cpp
)
target_include_directories(ppfc_deposit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ppfc_deposit PUBLIC ppfc_surface ppfc::controller Eigen3::Eigen
                                   PRIVATE ppfc_warnings)
