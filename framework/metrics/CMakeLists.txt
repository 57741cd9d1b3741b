# Image I/O (EXR via OpenEXR, PNG via libpng) and atomic file writes; error metrics come later.
find_package(PNG REQUIRED)

add_library(shadowlab_metrics STATIC
    atomic_file.cpp
    image_io.cpp
    png_raw.cpp
)
target_include_directories(shadowlab_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(shadowlab_metrics PUBLIC cxx_std_20)
# Imported targets: their headers are SYSTEM, so -Wall -Wextra stays about our code. Private:
# no public header includes OpenEXR or libpng.
target_link_libraries(shadowlab_metrics PRIVATE OpenEXR::OpenEXR PNG::PNG)
