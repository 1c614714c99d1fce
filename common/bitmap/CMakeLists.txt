# The 2D point robot on an occupancy bitmap: image loading, the exact distance transform behind the
# constant-time signed clearance, and the built-in narrow2d map.
add_library(rmpd_bitmap
  BitmapImage.cpp
  BitmapScene.cpp
  DistanceTransform.cpp
  GridMotionValidator.cpp
  Narrow2dMap.cpp
)
add_library(rmpd::bitmap ALIAS rmpd_bitmap)
target_link_libraries(rmpd_bitmap PUBLIC rmpd::core PRIVATE rmpd_warnings)
